// The tolerances the executor holds a run to, apart from the loop that acts on them (as
// joint_trajectory_controller keeps its tolerances.hpp): each check returns the message of the
// first joint beyond its tolerance, or nothing. Positions per hardware joint (rad, or m for
// prismatic joints). Private to jl2p_hw.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "jl2p/trajectory/joint_limits.hpp"
#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p::hw {

// A joint outside its position limits: "joint 'x' is at 1.7, outside its limits [-1.5, 1.5]".
std::optional<std::string> outside_limits(const std::vector<std::string>& names,
                                          const std::vector<JointLimits>& limits,
                                          const std::vector<double>& positions);
// A trajectory whose first point is more than `tolerance` from where its joint is (`start`;
// `columns`: the trajectory column of each hardware joint, or -1).
std::optional<std::string> start_too_far(const std::vector<std::string>& names,
                                         const JointTrajectory& trajectory,
                                         const std::vector<int>& columns,
                                         const std::vector<double>& start, double tolerance);
// While playing: a joint measured more than `tolerance` from its command.
std::optional<std::string> tracking_error(const std::vector<std::string>& names,
                                          const std::vector<double>& measured,
                                          const std::vector<double>& commanded, double tolerance);
// While braking: more than twice `tolerance` (a stalled joint, or one against an obstacle).
std::optional<std::string> braking_tracking_error(const std::vector<std::string>& names,
                                                  const std::vector<double>& measured,
                                                  const std::vector<double>& commanded,
                                                  double tolerance);

}  // namespace jl2p::hw
