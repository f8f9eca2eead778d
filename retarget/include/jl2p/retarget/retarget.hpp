// Human motion -> robot joint trajectory:
//   1. the motion's bones are made rigid (motion/rigid_bones.hpp): stretching bones in the
//      input would otherwise move the robot's joints where the person is still;
//   2. the motion is mapped to IK targets (mapping.hpp);
//   3. where the person is faster than the robot can be, the IK path under position limits is
//      fitted to the velocity and acceleration limits (FitMode): timed along the same path
//      (time_scaling.hpp: the robot slows down) or, in the spans that must keep their timing,
//      made to swing less about its own centre (amplitude_fit.hpp: the robot keeps the beat), and
//      the targets follow the fitted path, so the robot does not lag;
//   4. the targets are solved frame by frame within every limit (ik_trajectory.hpp), and the
//      trajectory is resampled to the controller's rate if asked.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/motion/motion.hpp"
#include "jl2p/retarget/ik_trajectory.hpp"
#include "jl2p/retarget/mapping.hpp"

namespace jl2p {

// How a motion faster than the robot's limits is fitted into them.
enum class FitMode {
  kTime,       // slow it down along the same path where it must (the timing stretches)
  kAmplitude,  // keep the timing everywhere; make the motion smaller where it must
  kAuto,       // amplitude in RetargetOptions::keep_timing spans, time everywhere else
  kNone,       // neither: the human's timing and size; the robot lags where it is slower
};

// "time", "amplitude", "auto" or "none"; InputError naming `where` for anything else.
FitMode parse_fit_mode(const std::string& text, const std::string& where);
std::string_view fit_mode_name(FitMode mode);
// The fit meant by the old time-scaling setting (--time-scaling, time_scaling): "auto" is kTime,
// "none" is kNone; InputError naming `where` for anything else.
FitMode parse_time_scaling_mode(const std::string& text, const std::string& where);

// A span of the motion, seconds from its first frame.
struct TimeSpan {
  double begin_s = 0.0, end_s = 0.0;
};

struct RetargetOptions {
  FitMode fit = FitMode::kAuto;
  // Where kAuto keeps the person's timing (what a sentence says about speed or rhythm: a jog,
  // a stated pace or duration, counted waves); without spans kAuto fits by time alone.
  std::vector<TimeSpan> keep_timing;
  bool rigid_bones = true;     // fit the motion to constant bone lengths first
  double rate_hz = 0.0;        // output rate; 0 keeps the motion's frame rate
  Eigen::VectorXd start_pose;  // the robot's current pose (model joints incl. base); empty: rest
  // After each solved frame: (frames done, frames in all, over both solves with time scaling;
  // the total grows once the second solve's length is known); may throw to stop (see
  // IkTrajectoryOptions::on_frame).
  std::function<void(std::size_t, std::size_t)> on_frame;
};

// What an amplitude fit did: the frames whose timing it kept and how small it made each joint's
// motion there.
struct AmplitudeSummary {
  int kept_frames = 0;                // frames asked to keep their timing
  std::vector<double> min_amplitude;  // per robot joint (IK model order), 1 = unchanged
  int limiting_joint = -1;            // the joint that needed the smallest amplitude
  double smallest() const;            // over the joints; 1 when unchanged
  int smallest_joint() const;         // limiting_joint; -1 when unchanged
};

struct RetargetResult {
  // At rate_hz (or the motion's rate): samples of the cubic B-spline through ik.trajectory's
  // steps (jl2p/trajectory/resample.hpp), within limits as a curve, not only as differences.
  JointTrajectory trajectory;
  IkTrajectoryResult ik;  // the solve at the motion's rate, with the per-frame report
  MappedMotion mapped;    // the targets and the scales used (at the motion's timing)
  Motion human;           // the motion as retargeted (bones rigid unless asked otherwise)
  double human_duration_s = 0.0;
  // Per solved frame (ik.frames): the frame of the human motion it follows, fractional where
  // time scaling resampled the motion (k for frame k without it).
  std::vector<double> human_frames;
  // Per frame of `human`: the time (s) in `trajectory` at which the robot shows it (time scaling
  // and the resampler's delay included), for a viewer or a topic that plays the person beside
  // the robot.
  std::vector<double> human_frame_times_s;
  // The robot's motion (the frames after the ramp, before braking) over the human's: 1 when the
  // motion is within the limits or no time fit was asked.
  double time_scale = 1.0;
  FitMode fit = FitMode::kAuto;        // as asked
  AmplitudeSummary amplitude;          // what the amplitude fit changed (nothing with kTime, kNone)
  double rigid_bones_change_mm = 0.0;  // how far fitting the bones moved a joint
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
  FitMode fit = FitMode::kAuto;
  int kept_frames = 0;                   // of the amplitude fit
  double smallest_amplitude = 1.0;       // over the joints
  std::string smallest_amplitude_joint;  // empty when the amplitude was kept
  // At most 5% of the frames out of reach and a p95 keypoint error within 30 mm.
  bool follows() const;
};
RetargetFidelity summarise_fidelity(const Mapping& mapping, const RetargetResult& result);
// Three lines: keypoint errors, unreachable frames, the timing, then the verdict.
void print_fidelity(std::ostream& out, const RetargetFidelity& fidelity);

// The q-th quantile (0..1) of sorted values, by linear interpolation; 0 when empty.
double quantile(const std::vector<double>& sorted, double q);

}  // namespace jl2p
