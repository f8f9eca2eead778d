// A robot joint-angle trajectory: what retarget produces and hw executes.
//
// Units: seconds; radians for revolute joints, metres for prismatic ones (and per second,
// per second squared for the derivatives). Row k of each matrix is time step k; column j is
// joint_names[j].
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/trajectory/joint_kind.hpp"
#include "jl2p/trajectory/joint_limits.hpp"

namespace jl2p {

struct JointTrajectory {
  static constexpr double kMaxDurationS = 86400.0;  // one day: longer is a unit or file error

  std::vector<std::string> joint_names;
  std::vector<double> times_s;    // starts at 0, strictly increasing
  Eigen::MatrixXd positions;      // times x joints
  Eigen::MatrixXd velocities;     // times x joints, or empty when not given
  Eigen::MatrixXd accelerations;  // times x joints, or empty when not given
  // Optional, each empty or one entry per joint: the kind of each joint (revolute or
  // prismatic; empty means all revolute) and the limits the trajectory was made under.
  std::vector<JointKind> joint_kinds;
  std::vector<JointLimits> limits;

  int step_count() const { return static_cast<int>(times_s.size()); }
  int joint_count() const { return static_cast<int>(joint_names.size()); }
  double duration_s() const { return times_s.empty() ? 0.0 : times_s.back(); }
  // Column of a joint by name, or -1.
  int joint_column(std::string_view name) const;
  // Kind of joint j (kRevolute when joint_kinds is empty).
  JointKind joint_kind(int joint) const {
    return joint_kinds.empty() ? JointKind::kRevolute
                               : joint_kinds[static_cast<std::size_t>(joint)];
  }

  // InputError naming `source` unless: at least one step and one joint, unique non-empty
  // names, times starting at 0, strictly increasing and at most kMaxDurationS, matrices of matching
  // shape (the derivatives may be empty), every number finite, joint_kinds and limits empty or one
  // per joint (kinds revolute or prismatic; limits with lower <= upper and positive velocity and
  // acceleration limits).
  void validate(std::string_view source) const;

  // The trajectory of the named joints only, in that order (kinds, limits and derivatives
  // kept). InputError naming `where` for a joint the trajectory does not have (listing those it
  // has) or a name given twice.
  JointTrajectory select_joints(const std::vector<std::string>& names,
                                const std::string& where) const;
};

}  // namespace jl2p
