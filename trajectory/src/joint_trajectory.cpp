#include "jl2p/trajectory/joint_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p {
namespace {

void check_matrix(const Eigen::MatrixXd& m, const JointTrajectory& t, const std::string& what,
                  const std::string& where, bool may_be_empty) {
  if (may_be_empty && m.size() == 0) return;
  if (m.rows() != t.step_count() || m.cols() != t.joint_count()) {
    throw InputError(where, what + " is " + std::to_string(m.rows()) + " x " +
                                std::to_string(m.cols()) + ", expected " +
                                std::to_string(t.step_count()) + " x " +
                                std::to_string(t.joint_count()));
  }
  for (int k = 0; k < m.rows(); ++k) {
    for (int j = 0; j < m.cols(); ++j) {
      if (!std::isfinite(m(k, j))) {
        throw InputError(where, what + " of joint '" + t.joint_names[static_cast<std::size_t>(j)] +
                                    "' at step " + std::to_string(k) + " is not a finite number");
      }
    }
  }
}

}  // namespace

int JointTrajectory::joint_column(std::string_view name) const {
  for (std::size_t j = 0; j < joint_names.size(); ++j) {
    if (joint_names[j] == name) return static_cast<int>(j);
  }
  return -1;
}

void JointTrajectory::validate(std::string_view source) const {
  const std::string where(source);
  if (joint_names.empty()) throw InputError(where, "trajectory has no joints");
  if (times_s.empty()) throw InputError(where, "trajectory has no time steps");
  std::set<std::string> seen;
  for (const auto& name : joint_names) {
    if (name.empty()) throw InputError(where, "a joint has an empty name");
    if (!seen.insert(name).second) throw InputError(where, "joint '" + name + "' appears twice");
  }
  if (times_s.front() != 0.0) throw InputError(where, "time must start at 0 s");
  for (std::size_t k = 1; k < times_s.size(); ++k) {
    if (!std::isfinite(times_s[k]) || times_s[k] <= times_s[k - 1]) {
      throw InputError(where, "time at step " + std::to_string(k) + " is not after step " +
                                  std::to_string(k - 1));
    }
  }
  if (times_s.back() > kMaxDurationS) {
    throw InputError(where, "lasts " + format_number(times_s.back()) + " s, more than the " +
                                format_number(kMaxDurationS) +
                                " s (one day) a trajectory may last");
  }
  check_matrix(positions, *this, "position", where, false);
  check_matrix(velocities, *this, "velocity", where, true);
  check_matrix(accelerations, *this, "acceleration", where, true);
  if (!joint_kinds.empty()) {
    if (joint_kinds.size() != joint_names.size()) {
      throw InputError(where, std::to_string(joint_kinds.size()) + " joint kinds for " +
                                  std::to_string(joint_names.size()) + " joints");
    }
    for (std::size_t j = 0; j < joint_kinds.size(); ++j) {
      if (joint_kinds[j] == JointKind::kFixed) {
        throw InputError(where, "joint '" + joint_names[j] +
                                    "' is fixed; a trajectory holds only moving joints");
      }
    }
  }
  if (!limits.empty()) {
    if (limits.size() != joint_names.size()) {
      throw InputError(where, std::to_string(limits.size()) + " joint limits for " +
                                  std::to_string(joint_names.size()) + " joints");
    }
    for (std::size_t j = 0; j < limits.size(); ++j) {
      const JointLimits& l = limits[j];
      if (std::isnan(l.lower) || std::isnan(l.upper) || !(l.lower <= l.upper)) {
        throw InputError(where, "joint '" + joint_names[j] + "': lower limit " +
                                    format_number(l.lower) + " is above upper limit " +
                                    format_number(l.upper));
      }
      if (!(l.velocity > 0.0) || !(l.acceleration > 0.0)) {
        throw InputError(where, "joint '" + joint_names[j] +
                                    "': velocity and acceleration limits must be positive");
      }
    }
  }
}

JointTrajectory JointTrajectory::select_joints(const std::vector<std::string>& names,
                                               const std::string& where) const {
  JointTrajectory out;
  out.times_s = times_s;
  std::vector<int> columns;
  for (const std::string& name : names) {
    const int column = joint_column(name);
    if (column < 0) {
      throw InputError(where, "joint '" + name + "' is not in the trajectory (it has " +
                                  join(joint_names) + ")");
    }
    if (std::find(columns.begin(), columns.end(), column) != columns.end())
      throw InputError(where, "joint '" + name + "' is named twice");
    columns.push_back(column);
  }
  const auto pick = [&](const Eigen::MatrixXd& m) {
    if (m.size() == 0) return Eigen::MatrixXd();
    Eigen::MatrixXd picked(m.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c)
      picked.col(static_cast<Eigen::Index>(c)) = m.col(columns[c]);
    return picked;
  };
  out.positions = pick(positions);
  out.velocities = pick(velocities);
  out.accelerations = pick(accelerations);
  for (const int column : columns) {
    const auto j = static_cast<std::size_t>(column);
    out.joint_names.push_back(joint_names[j]);
    if (!joint_kinds.empty()) out.joint_kinds.push_back(joint_kinds[j]);
    if (!limits.empty()) out.limits.push_back(limits[j]);
  }
  return out;
}

}  // namespace jl2p
