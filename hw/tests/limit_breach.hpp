// A test helper: whether a sequence of commands kept the limits, as the executor guarantees.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "jl2p/trajectory/joint_limits.hpp"

namespace jl2p::hw::testing {

// Every command of `writes` within `limits` (per joint), its velocity and acceleration from
// rest at `start` included; "" when so, else where it is not.
inline std::string limit_breach(const std::vector<std::vector<double>>& writes,
                                const std::vector<double>& start,
                                const std::vector<JointLimits>& limits, double period) {
  std::vector<double> previous = start;
  std::vector<double> velocity(start.size(), 0.0);
  for (std::size_t k = 0; k < writes.size(); ++k) {
    for (std::size_t j = 0; j < start.size(); ++j) {
      const JointLimits& l = limits[j];
      const double q = writes[k][j];
      const double v = (q - previous[j]) / period;
      const double a = (v - velocity[j]) / period;
      const std::string at = "write " + std::to_string(k) + " joint " + std::to_string(j) + ": ";
      if (!l.contains(q)) return at + "position " + std::to_string(q);
      if (std::abs(v) > l.velocity * (1 + 1e-9)) return at + "velocity " + std::to_string(v);
      if (std::abs(a) > l.acceleration * (1 + 1e-9))
        return at + "acceleration " + std::to_string(a);
      previous[j] = q;
      velocity[j] = v;
    }
  }
  return "";
}

}  // namespace jl2p::hw::testing
