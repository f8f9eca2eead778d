// One run of the trajectory executor (TrajectoryExecutor::run): the state of its control loop
// and the loop's steps (start-up checks, a cycle of read, checks, command and write, braking,
// the stop sequence). Private to jl2p_hw; execution.cpp holds the definitions.
#pragma once

#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "execution_recorder.hpp"
#include "jl2p/hw/clock.hpp"
#include "jl2p/hw/hardware_interface.hpp"
#include "jl2p/hw/safety_io.hpp"
#include "jl2p/hw/trajectory_executor.hpp"
#include "jl2p/trajectory/joint_limits.hpp"
#include "jl2p/trajectory/joint_trajectory.hpp"
#include "jl2p/trajectory/sampler.hpp"

namespace jl2p::hw {

inline constexpr long kMaxDeadlineMissEvents = 10;
// A command within this of its target counts as on it (rad): far below any encoder's resolution
// (4096 counts a turn: 1.5e-3 rad), far above the rounding of the spline and the limiter's
// keeping 1e-7 below the limits (what a trajectory made at exactly the limits meets).
inline constexpr double kOnTarget = 1e-6;

// A figure in a message (radians, seconds, hertz): 4 significant digits ("0.5236", "1.2e+03").
std::string format_short(double value);

// Trajectory positions per hardware joint at the times of the control cycles: the sampled
// spline clamped to the position limits (the start position for joints the trajectory does not
// name), with the speed at which that target moves from one cycle to the next.
class TargetSampler {
 public:
  TargetSampler(const JointTrajectory& trajectory, const std::vector<int>& columns,
                const std::vector<JointLimits>& limits, std::vector<double> start)
      : sampler_(trajectory),
        columns_(columns),
        limits_(limits),
        unclamped_(columns.size()),
        target_(std::move(start)),
        previous_(target_),
        velocity_(columns.size(), 0.0) {}

  // Targets at cycle time `t_s`, `period_s` after the previous call (the first call: at rest).
  void advance(double t_s, double period_s) {
    sampler_.seek(t_s);
    for (std::size_t j = 0; j < columns_.size(); ++j) {
      previous_[j] = target_[j];
      if (columns_[j] >= 0) {
        unclamped_[j] = sampler_.position(columns_[j]);
        target_[j] = limits_[j].clamp(unclamped_[j]);
      } else {
        unclamped_[j] = target_[j];
      }
      velocity_[j] = first_ ? 0.0 : (target_[j] - previous_[j]) / period_s;
      if (first_) previous_[j] = target_[j];
    }
    first_ = false;
  }
  double target(std::size_t j) const { return target_[j]; }
  double velocity(std::size_t j) const { return velocity_[j]; }
  double unclamped(std::size_t j) const { return unclamped_[j]; }  // before the position limits
  bool clamped(std::size_t j) const { return unclamped_[j] != target_[j]; }

 private:
  TrajectorySampler sampler_;
  const std::vector<int>& columns_;
  const std::vector<JointLimits>& limits_;
  std::vector<double> unclamped_;
  std::vector<double> target_;
  std::vector<double> previous_;
  std::vector<double> velocity_;  // (target - previous target) / T
  bool first_ = true;
};

// One execution: the state of the loop, so that run() reads as the sequence of steps.
class Execution {
 public:
  Execution(HardwareInterface& hardware, const std::vector<JointLimits>& limits,
            const ExecutorConfig& config, Clock& clock, SafetyIo* safety,
            const JointTrajectory& trajectory, std::vector<int> columns,
            const std::atomic<bool>* stop_request, ExecutionLogSink* sink,
            const std::vector<double>* held_command);
  ExecutionReport run();

 private:
  // What the loop is doing: following the trajectory, or braking to rest (after a stop
  // request or, in hold mode, an e-stop or tracking error) with the outcome to report then.
  // kApproaching: from where the joints are to the trajectory's first point, within the limits,
  // before the trajectory's clock starts (its timing is then played as planned, not limited).
  enum class Phase { kApproaching, kPlaying, kBraking };

  // Calls `call` until it succeeds, max_attempts bus attempts were made (a backend that
  // retries by itself counts each of its own), or the deadline passed; each failure is an event.
  template <typename Call>
  HardwareResult with_retries(const char* what, Call&& call);

  // What the backend recovered from by itself (a reconnect, a flushed stale reply).
  void log_notices();
  bool estop_pressed();
  void release_enable();
  bool stop_requested() const;
  bool refuse(const std::string& message);

  // The read of the start: false with the outcome set (bus fault, torque off where active).
  bool read_start(const std::string& what);

  // Every measured joint within its limits, else refused (nothing may move).
  bool start_within_limits();

  // The hardware configured, no stop request, the e-stop released; else refused.
  bool may_start();

  // Without allow_limiting, `start` must be near the trajectory's first point; else refused.
  bool start_near_trajectory(const std::vector<double>& start);

  // Asserts the enable line, if any; false with a bus fault (torque off where it was active).
  bool assert_enable(bool was_active);

  // Activates inactive hardware, then reads and checks the position again; false with the
  // outcome set (the enable line released, or torque off).
  bool activate_for_start();

  // Commands and targets start at `start`; approaching when the trajectory starts elsewhere.
  void begin_from(const std::vector<double>& start);

  // Start-up checks; false (with the outcome set) when nothing may move.
  bool start();

  // command_ = one limited step towards the trajectory at time_s_. Returns whether every joint
  // is on its (clamped) target, slow enough to stand still at the next step.
  bool follow_command();

  // command_ = one step of braking at the acceleration limits. Returns whether every joint is
  // at rest.
  bool brake_command();

  // Category 0: the enable line drops first (it needs no bus), then the drives are told.
  HardwareResult torque_off();

  // A fault (e-stop, tracking error) while playing: torque off at once, or brake to rest and
  // hold, per stop_mode. Returns whether the run is over.
  bool stop_for(ExecutionOutcome outcome, EventKind kind, const std::string& message);

  // A read or write that failed through its retries: the hardware is deactivated.
  void bus_fault(const std::string& message, bool measured);

  // The checks of a cycle after the read; true when the run is over.
  bool check_faults();

  // One control cycle; true when the run is over.
  bool cycle();

  HardwareInterface& hw_;
  const std::vector<JointLimits>& limits_;
  const ExecutorConfig& config_;
  Clock& clock_;
  SafetyIo* safety_;
  const JointTrajectory& trajectory_;
  std::vector<int> columns_;  // trajectory column of each hardware joint, or -1
  const std::atomic<bool>* stop_request_;
  const std::vector<double>* held_command_;  // the previous run's last command, or null
  std::size_t n_;
  double period_s_;
  ExecutionRecorder recorder_;
  ExecutionReport& report_;  // recorder_'s, filled as the run goes
  JointState measured_;
  std::optional<TargetSampler> targets_;  // from start() on
  std::vector<double> command_;
  std::vector<double> last_command_;      // the command in force: within limits at all times
  std::vector<double> command_velocity_;  // (last command - the one before) / T; 0 at start
  Phase phase_ = Phase::kPlaying;
  std::vector<bool> limited_;  // per joint: a kMotionLimited event was given
  std::vector<bool> clamped_;  // per joint: a kPositionClamped event was given
  long cycle_ = 0;
  double time_s_ = 0.0;
  double approach_s_ = 0.0;  // cycle time at which the trajectory's clock started
  // Where in the trajectory the cycle at time_s_ is (0 while approaching its start).
  double trajectory_time_s() const;
  std::string estop_message_;
};

}  // namespace jl2p::hw
