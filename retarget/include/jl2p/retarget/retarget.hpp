// Human motion -> robot joint trajectory:
//   1. the motion's bones are made rigid (motion/rigid_bones.hpp): stretching bones in the
//      input would otherwise move the robot's joints where the person is still;
//   2. the motion is mapped to IK targets (mapping.hpp);
//   3. with time scaling (the default) the IK path under position limits is timed within the
//      velocity and acceleration limits (time_scaling.hpp) and the targets are resampled along
//      it, so the robot slows down where the person is faster than it can be instead of lagging;
//   4. the targets are solved frame by frame within every limit (ik_trajectory.hpp), and the
//      trajectory is resampled to the controller's rate if asked.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "jl2p/motion/motion.hpp"
#include "jl2p/retarget/ik_trajectory.hpp"
#include "jl2p/retarget/mapping.hpp"

namespace jl2p {

enum class TimeScalingMode { kAuto, kNone };

// "auto" or "none"; InputError naming `where` for anything else.
TimeScalingMode parse_time_scaling_mode(const std::string& text, const std::string& where);

struct RetargetOptions {
  TimeScalingMode time_scaling = TimeScalingMode::kAuto;
  bool rigid_bones = true;     // fit the motion to constant bone lengths first
  double rate_hz = 0.0;        // output rate; 0 keeps the motion's frame rate
  Eigen::VectorXd start_pose;  // the robot's current pose (model joints incl. base); empty: rest
  // After each solved frame: (frames done, frames in all, over both solves with time scaling;
  // the total grows once the second solve's length is known); may throw to stop (see
  // IkTrajectoryOptions::on_frame).
  std::function<void(std::size_t, std::size_t)> on_frame;
};

struct RetargetResult {
  JointTrajectory trajectory;  // at rate_hz (or the motion's rate), within limits
  IkTrajectoryResult ik;       // the solve at the motion's rate, with the per-frame report
  MappedMotion mapped;         // the targets and the scales used (at the motion's timing)
  Motion human;                // the motion as retargeted (bones rigid unless asked otherwise)
  double human_duration_s = 0.0;
  // Per solved frame (ik.frames): the frame of the human motion it follows, fractional where
  // time scaling resampled the motion (k for frame k without it).
  std::vector<double> human_frames;
  // Per frame of `human`: the time (s) in `trajectory` at which the robot shows it (time scaling
  // and the resampler's delay included), for a viewer or a topic that plays the person beside
  // the robot.
  std::vector<double> human_frame_times_s;
  // The robot's motion (the frames after the ramp, before braking) over the human's: 1 when the
  // motion is within the limits or time scaling is off.
  double time_scale = 1.0;
  TimeScalingMode time_scaling = TimeScalingMode::kAuto;  // as asked
  double rigid_bones_change_mm = 0.0;                     // how far fitting the bones moved a joint
};

// Throws InputError naming `source` for a bad motion or start pose.
RetargetResult retarget_motion(const Mapping& mapping, const Motion& motion,
                               const std::string& source, const RetargetOptions& options = {});

// Keypoint errors of the solved frames (mm, position targets only), sorted ascending.
std::vector<double> sorted_position_errors_mm(const Mapping& mapping, const IkTrajectoryResult& ik);
// How closely the robot follows the human motion, for reports.
struct RetargetFidelity {
  double median_error_mm = 0.0, p95_error_mm = 0.0, max_error_mm = 0.0;  // position targets
  double worst_direction_error_deg = 0.0;
  int frames = 0;  // solved frames (resampled along the path when time-scaled)
  std::vector<int> unreachable_frames;
  double time_scale = 1.0;
  TimeScalingMode time_scaling = TimeScalingMode::kAuto;
  // At most 5% of the frames out of reach and a p95 keypoint error within 30 mm.
  bool follows() const;
};
RetargetFidelity summarise_fidelity(const Mapping& mapping, const RetargetResult& result);
// Three lines: keypoint errors, unreachable frames, the timing, then the verdict.
void print_fidelity(std::ostream& out, const RetargetFidelity& fidelity);

// The q-th quantile (0..1) of sorted values, by linear interpolation; 0 when empty.
double quantile(const std::vector<double>& sorted, double q);

}  // namespace jl2p
