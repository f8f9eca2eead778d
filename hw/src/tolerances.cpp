#include "tolerances.hpp"

#include <cmath>

#include "execution.hpp"

namespace jl2p::hw {

std::optional<std::string> outside_limits(const std::vector<std::string>& names,
                                          const std::vector<JointLimits>& limits,
                                          const std::vector<double>& positions) {
  for (std::size_t j = 0; j < positions.size(); ++j) {
    const double p = positions[j];
    if (!limits[j].contains(p)) {
      return "joint '" + names[j] + "' is at " + format_short(p) + ", outside its limits [" +
             format_short(limits[j].lower) + ", " + format_short(limits[j].upper) + "]";
    }
  }
  return std::nullopt;
}

std::optional<std::string> start_too_far(const std::vector<std::string>& names,
                                         const JointTrajectory& trajectory,
                                         const std::vector<int>& columns,
                                         const std::vector<double>& start, double tolerance) {
  for (std::size_t j = 0; j < start.size(); ++j) {
    if (columns[j] < 0) continue;
    const double first = trajectory.positions(0, columns[j]);
    const double gap = std::abs(first - start[j]);
    if (gap > tolerance) {
      return "the trajectory starts joint '" + names[j] + "' at " + format_short(first) + ", " +
             format_short(gap) + " from where it is (" + format_short(start[j]) +
             "), more than the tracking tolerance " + format_short(tolerance);
    }
  }
  return std::nullopt;
}

std::optional<std::string> tracking_error(const std::vector<std::string>& names,
                                          const std::vector<double>& measured,
                                          const std::vector<double>& commanded, double tolerance) {
  for (std::size_t j = 0; j < measured.size(); ++j) {
    const double error = std::abs(measured[j] - commanded[j]);
    if (error > tolerance) {
      return "tracking error: joint '" + names[j] + "' measured " + format_short(measured[j]) +
             ", commanded " + format_short(commanded[j]) + " (error " + format_short(error) +
             " > tolerance " + format_short(tolerance) + ")";
    }
  }
  return std::nullopt;
}

std::optional<std::string> braking_tracking_error(const std::vector<std::string>& names,
                                                  const std::vector<double>& measured,
                                                  const std::vector<double>& commanded,
                                                  double tolerance) {
  for (std::size_t j = 0; j < measured.size(); ++j) {
    const double error = std::abs(measured[j] - commanded[j]);
    if (error > 2.0 * tolerance) {
      return "tracking error while braking: joint '" + names[j] + "' is " + format_short(error) +
             " from its command (more than twice the tolerance " + format_short(tolerance) + ")";
    }
  }
  return std::nullopt;
}

}  // namespace jl2p::hw
