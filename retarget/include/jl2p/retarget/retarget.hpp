// Human motion -> robot joint trajectory: map the motion to IK targets, solve them frame by
// frame under the limits, and resample to the controller's rate if asked.
#pragma once

#include <functional>
#include <string>

#include "jl2p/motion/motion.hpp"
#include "jl2p/retarget/ik_trajectory.hpp"
#include "jl2p/retarget/mapping.hpp"

namespace jl2p {

struct RetargetOptions {
  double rate_hz = 0.0;        // output rate; 0 keeps the motion's frame rate
  Eigen::VectorXd start_pose;  // the robot's current pose (model joints incl. base); empty: rest
  // After each solved frame: (frames done, frames in all); may throw to stop (see
  // IkTrajectoryOptions::on_frame).
  std::function<void(std::size_t, std::size_t)> on_frame;
};

struct RetargetResult {
  JointTrajectory trajectory;  // at rate_hz (or the motion's rate), within limits
  IkTrajectoryResult ik;       // the solve at the motion's rate, with the per-frame report
  MappedMotion mapped;         // the targets and the scales used
};

// Throws InputError naming `source` for a bad motion or start pose.
RetargetResult retarget_motion(const Mapping& mapping, const Motion& motion,
                               const std::string& source, const RetargetOptions& options = {});

// Keypoint errors of the solved frames (mm, position targets only), sorted ascending.
std::vector<double> sorted_position_errors_mm(const Mapping& mapping, const IkTrajectoryResult& ik);
// The q-th quantile (0..1) of sorted values, by linear interpolation; 0 when empty.
double quantile(const std::vector<double>& sorted, double q);

}  // namespace jl2p
