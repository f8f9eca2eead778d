#include "execution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "jl2p/trajectory/limit_bounds.hpp"
#include "tolerances.hpp"

namespace jl2p::hw {

std::string format_short(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value;
  return text.str();
}

Execution::Execution(HardwareInterface& hardware, const std::vector<JointLimits>& limits,
                     const ExecutorConfig& config, Clock& clock, SafetyIo* safety,
                     const JointTrajectory& trajectory, std::vector<int> columns,
                     const std::atomic<bool>* stop_request, ExecutionLogSink* sink,
                     const std::vector<double>* held_command)
    : hw_(hardware),
      limits_(limits),
      config_(config),
      clock_(clock),
      safety_(safety),
      trajectory_(trajectory),
      columns_(std::move(columns)),
      stop_request_(stop_request),
      held_command_(held_command),
      n_(hardware.joint_count()),
      period_s_(1.0 / config.rate_hz),
      recorder_(hardware, limits, sink, trajectory.duration_s() * config.rate_hz + 16.0),
      report_(recorder_.report()) {
  command_.assign(n_, 0.0);
  last_command_.assign(n_, 0.0);
  command_velocity_.assign(n_, 0.0);
  limited_.assign(n_, false);
  clamped_.assign(n_, false);
}

ExecutionReport Execution::run() {
  recorder_.begin_log(hw_, config_.rate_hz);  // nothing moved yet
  if (!start()) return recorder_.finish(hw_.state(), last_command_);
  const double start_s = clock_.now_s();
  // Wall time lost to late cycles: a late cycle is not caught up by running the next ones
  // back to back (which would move the joints faster than their limits in real time); the
  // trajectory's clock waits instead.
  double lost_s = 0.0;
  for (long k = 0;; ++k) {
    cycle_ = k;
    time_s_ = static_cast<double>(k) / config_.rate_hz;  // k * period_s_ prints 1.6300000000000001
    if (k > 0) {
      // After a cycle that overran its period, the next one comes a full period after it
      // ended (its write may have reached the servos only at the end).
      const double due_s = start_s + lost_s + time_s_;
      const double now_s = clock_.now_s();
      if (now_s > due_s) lost_s += now_s + period_s_ - due_s;
      clock_.sleep_until_s(start_s + lost_s + time_s_);
    }
    const double cycle_begin_s = clock_.now_s();
    recorder_.begin_cycle(cycle_, time_s_);
    if (k == 0)
      recorder_.event(EventKind::kStart, "playing " + std::to_string(trajectory_.step_count()) +
                                             " steps over " +
                                             format_short(trajectory_.duration_s()) + " s at " +
                                             format_short(config_.rate_hz) + " Hz");
    const bool done = cycle();
    ++report_.cycles;
    const double work_s = clock_.now_s() - cycle_begin_s;
    report_.max_cycle_work_s = std::max(report_.max_cycle_work_s, work_s);
    const double late_s = clock_.now_s() - (start_s + lost_s + time_s_ + period_s_);
    if (late_s > 0.0) {
      ++report_.deadline_misses;
      if (report_.deadline_misses <= kMaxDeadlineMissEvents) {
        recorder_.event(EventKind::kDeadlineMiss, "cycle ended " + format_short(late_s * 1e3) +
                                                      " ms after its deadline (work " +
                                                      format_short(work_s * 1e3) + " ms, period " +
                                                      format_short(period_s_ * 1e3) + " ms)");
      }
    }
    if (done) break;
  }
  // The last cycle's period counts: N cycles at rate R take N / R seconds. Both terms are taken
  // relative to the start: a steady clock's absolute seconds (days of uptime) would round the
  // difference below N / R.
  report_.elapsed_s =
      std::max(clock_.now_s() - start_s, lost_s + static_cast<double>(report_.cycles) * period_s_);
  return recorder_.finish(hw_.state(), last_command_);
}

template <typename Call>
HardwareResult Execution::with_retries(const char* what, Call&& call) {
  const double deadline_s = clock_.now_s() + config_.fault_deadline_s;
  HardwareResult result;
  int attempts_made = 0;
  for (int attempt = 1;; ++attempt) {
    result = call();
    log_notices();
    if (result) return result;
    attempts_made += std::max(1, hw_.attempts_per_call());
    if (attempts_made >= config_.max_attempts || clock_.now_s() >= deadline_s) break;
    recorder_.event(EventKind::kRetry, std::string(what) + " failed (attempt " +
                                           std::to_string(attempt) +
                                           "), retrying: " + result.message);
  }
  return result;
}

void Execution::log_notices() {
  for (std::string& notice : hw_.take_notices())
    recorder_.event(EventKind::kRetry, std::move(notice));
}

bool Execution::estop_pressed() {
  if (safety_ == nullptr) return false;
  bool pressed = false;
  const HardwareResult result = safety_->read_estop(pressed);
  if (!result) {
    estop_message_ = "e-stop line could not be read (treated as pressed): " + result.message;
    return true;
  }
  if (pressed) estop_message_ = "e-stop pressed (" + safety_->describe() + ")";
  return pressed;
}

void Execution::release_enable() {
  if (safety_ == nullptr) return;
  const HardwareResult result = safety_->set_enable(false);
  if (!result)
    recorder_.event(EventKind::kBusFault, "could not release the enable line: " + result.message);
}

bool Execution::stop_requested() const {
  return stop_request_ != nullptr && stop_request_->load(std::memory_order_relaxed);
}

bool Execution::refuse(const std::string& message) {
  report_.message = message;
  recorder_.event(EventKind::kRefused, report_.message);
  return false;
}

bool Execution::read_start(const std::string& what) {
  const HardwareResult r = with_retries("read", [&] { return hw_.read(measured_); });
  if (r) return true;
  report_.outcome = ExecutionOutcome::kBusFault;
  report_.message = what + r.message;
  recorder_.event(EventKind::kBusFault, report_.message);
  if (hw_.state() == LifecycleState::kActive) torque_off();
  return false;
}

bool Execution::start_within_limits() {
  if (const auto outside = outside_limits(hw_.joint_names(), limits_, measured_.positions))
    return refuse("refused to start: " + *outside);
  return true;
}

bool Execution::may_start() {
  if (hw_.state() == LifecycleState::kUnconfigured) {
    return refuse(hw_.describe() +
                  ": hardware must be configured and inactive (or active, holding) to start, "
                  "but it is " +
                  to_string(hw_.state()));
  }
  if (stop_requested()) {
    report_.outcome = ExecutionOutcome::kStopRequested;
    return refuse("stop requested before the start: nothing moved");
  }
  if (estop_pressed()) return refuse("refused to start: " + estop_message_);
  return true;
}

bool Execution::start_near_trajectory(const std::vector<double>& start) {
  if (!config_.allow_limiting) {
    if (const auto far = start_too_far(hw_.joint_names(), trajectory_, columns_, start,
                                       config_.tracking_tolerance)) {
      return refuse("refused to start: " + *far +
                    "; start it from the robot's pose, or allow limiting to move there within "
                    "the limits");
    }
  }
  return true;
}

bool Execution::assert_enable(bool was_active) {
  if (safety_ != nullptr) {
    if (const HardwareResult r = safety_->set_enable(true); !r) {
      report_.outcome = ExecutionOutcome::kBusFault;
      report_.message = "could not assert the enable line: " + r.message;
      recorder_.event(EventKind::kBusFault, report_.message);
      if (was_active) torque_off();
      return false;
    }
  }
  return true;
}

bool Execution::activate_for_start() {
  if (const HardwareResult r = hw_.activate(); !r) {
    report_.outcome = ExecutionOutcome::kBusFault;
    report_.message = "could not activate the hardware: " + r.message;
    recorder_.event(EventKind::kBusFault, report_.message);
    release_enable();
    return false;
  }
  // Enabling may have moved a joint (a brake released, a loaded joint settling): the first
  // command starts from where the joints are now, not from before.
  if (!read_start("could not read the position after enabling: ")) return false;
  if (!start_within_limits()) {
    torque_off();
    return false;
  }
  return true;
}

void Execution::begin_from(const std::vector<double>& start) {
  report_.start_positions = start;
  last_command_ = start;
  targets_.emplace(trajectory_, columns_, limits_, start);
  for (std::size_t j = 0; j < n_; ++j) {
    if (columns_[j] >= 0 &&
        std::abs(limits_[j].clamp(trajectory_.positions(0, columns_[j])) - start[j]) > kOnTarget)
      phase_ = Phase::kApproaching;
  }
}

bool Execution::start() {
  report_.outcome = ExecutionOutcome::kRefused;
  if (!may_start()) return false;
  const bool was_active = hw_.state() == LifecycleState::kActive;
  if (!read_start("could not read the start position: ")) return false;
  if (!start_within_limits()) return false;
  // On hardware still active from the previous run the servos hold its last command (the
  // measured position may sag below it): the commands go on from there, without a step.
  std::vector<double> start = measured_.positions;
  if (was_active && held_command_ != nullptr && held_command_->size() == n_) start = *held_command_;
  if (!start_near_trajectory(start)) return false;
  if (!assert_enable(was_active)) return false;
  if (!was_active) {
    if (!activate_for_start()) return false;
    start = measured_.positions;
  }
  begin_from(start);
  report_.outcome = ExecutionOutcome::kCompleted;
  return true;
}

bool Execution::follow_command() {
  targets_->advance(trajectory_time_s(), period_s_);
  bool reached = true;
  for (std::size_t j = 0; j < n_; ++j) {
    const JointLimits& lim = limits_[j];
    const double target = targets_->target(j);
    const double next = track_step(lim, last_command_[j], command_velocity_[j], target,
                                   targets_->velocity(j), period_s_);
    JointPeaks& peaks = report_.joints[j];
    if (std::abs(next - target) > kOnTarget) {
      reached = false;
      if (phase_ == Phase::kApproaching) {  // on its way to the start: not the trajectory
        command_[j] = next;
        continue;
      }
      ++peaks.limited_commands;
      ++report_.limited_commands;
      if (!limited_[j]) {
        limited_[j] = true;
        recorder_.event(EventKind::kMotionLimited,
                        "joint '" + peaks.name + "': the trajectory is beyond its velocity limit " +
                            format_short(lim.velocity) + " or acceleration limit " +
                            format_short(lim.acceleration) + "; commands slowed within them");
      }
    } else if (std::abs(next - last_command_[j]) > lim.acceleration * period_s_ * period_s_) {
      reached = false;  // on target, but too fast to stand still at the next step
    }
    if (targets_->clamped(j)) {
      ++peaks.position_clamped_commands;
      ++report_.position_clamped_commands;
      if (!clamped_[j]) {
        clamped_[j] = true;
        recorder_.event(EventKind::kPositionClamped,
                        "joint '" + peaks.name + "': the trajectory asks " +
                            format_short(targets_->unclamped(j)) + ", outside its limits [" +
                            format_short(lim.lower) + ", " + format_short(lim.upper) +
                            "]; commands clamped");
      }
    }
    command_[j] = next;
  }
  return reached;
}

bool Execution::brake_command() {
  bool at_rest = true;
  for (std::size_t j = 0; j < n_; ++j) {
    command_[j] = braking_step(limits_[j], last_command_[j], command_velocity_[j], period_s_);
    if (command_[j] != last_command_[j]) at_rest = false;
  }
  return at_rest;
}

HardwareResult Execution::torque_off() {
  release_enable();
  const HardwareResult r = hw_.deactivate();
  log_notices();
  report_.deactivation_failure = r ? std::string() : r.message;
  recorder_.event(EventKind::kStopped, r ? std::string("hardware deactivated (torque off)")
                                         : "deactivation reported a failure: " + r.message);
  return r;
}

bool Execution::stop_for(ExecutionOutcome outcome, EventKind kind, const std::string& message) {
  report_.outcome = outcome;
  report_.message = message;
  recorder_.event(kind, message);
  if (config_.stop_mode == StopMode::kTorqueOff) {
    torque_off();
    recorder_.row(last_command_, measured_.positions);
    return true;
  }
  phase_ = Phase::kBraking;
  recorder_.event(EventKind::kStopped, "braking to rest at the acceleration limits, then holding");
  return false;
}

void Execution::bus_fault(const std::string& message, bool measured) {
  report_.outcome = ExecutionOutcome::kBusFault;
  report_.message = message;
  recorder_.event(EventKind::kBusFault, message);
  torque_off();
  if (measured) recorder_.row(last_command_, measured_.positions);
}

bool Execution::check_faults() {
  if (estop_pressed()) {
    if (phase_ == Phase::kBraking && config_.stop_mode == StopMode::kHold) {
      // Already braking to a hold: the e-stop is that stop; it is reported as the cause.
      if (report_.outcome != ExecutionOutcome::kEstop) {
        report_.outcome = ExecutionOutcome::kEstop;
        report_.message = estop_message_;
        recorder_.event(EventKind::kEstop, estop_message_ + " while braking: braking on to a hold");
      }
      return false;
    }
    return stop_for(ExecutionOutcome::kEstop, EventKind::kEstop, estop_message_);
  }
  if (phase_ == Phase::kBraking) {
    // Still watched while braking: a joint that falls far behind its braking commands
    // (stalled, or against an obstacle) ends the stop at once, torque off.
    const auto behind = braking_tracking_error(hw_.joint_names(), measured_.positions,
                                               last_command_, config_.tracking_tolerance);
    if (!behind) return false;
    if (report_.outcome != ExecutionOutcome::kEstop)
      report_.outcome = ExecutionOutcome::kTrackingError;
    report_.message = *behind + ": torque off";
    recorder_.event(EventKind::kTrackingError, report_.message);
    torque_off();
    recorder_.row(last_command_, measured_.positions);
    return true;
  }
  if (const auto error = tracking_error(hw_.joint_names(), measured_.positions, last_command_,
                                        config_.tracking_tolerance))
    return stop_for(ExecutionOutcome::kTrackingError, EventKind::kTrackingError, *error);
  if (stop_requested()) {
    phase_ = Phase::kBraking;
    report_.outcome = ExecutionOutcome::kStopRequested;
    report_.message = "stopped on request at t=" + format_short(time_s_) + " s of " +
                      format_short(trajectory_.duration_s()) + " s, braked within limits";
    recorder_.event(EventKind::kStopped, "stop requested: braking at the acceleration limits");
  }
  return false;
}

bool Execution::cycle() {
  if (const HardwareResult r = with_retries("read", [&] { return hw_.read(measured_); }); !r) {
    bus_fault("read failed: " + r.message, false);
    return true;
  }
  recorder_.tracking(measured_.positions, last_command_);
  if (check_faults()) return true;
  bool reached = false;
  bool at_rest = false;
  if (phase_ == Phase::kBraking) {
    at_rest = brake_command();
  } else {
    reached = follow_command();
  }
  if (const HardwareResult r = with_retries("write", [&] { return hw_.write(command_); }); !r) {
    bus_fault("write failed: " + r.message, true);
    return true;
  }
  recorder_.peaks(command_, last_command_, command_velocity_, period_s_);
  last_command_ = command_;
  if (phase_ == Phase::kBraking) {
    if (at_rest) {
      recorder_.event(EventKind::kStopped, report_.outcome == ExecutionOutcome::kStopRequested
                                               ? report_.message
                                               : std::string("at rest, holding"));
      if (config_.stop_mode == StopMode::kTorqueOff) torque_off();
    }
    recorder_.row(last_command_, measured_.positions);
    return at_rest;
  }
  if (phase_ == Phase::kApproaching) {
    if (reached) {  // at the first point, at rest: the trajectory's clock starts next cycle
      phase_ = Phase::kPlaying;
      approach_s_ = time_s_ + period_s_;
      recorder_.event(EventKind::kStart, "reached the trajectory's start in " +
                                             format_short(approach_s_) +
                                             " s; playing it from there");
    }
    recorder_.row(last_command_, measured_.positions);
    return false;
  }
  const bool done = reached && trajectory_time_s() >= trajectory_.duration_s();
  if (done) {
    report_.message = "completed " + format_short(trajectory_.duration_s()) + " s in " +
                      std::to_string(cycle_ + 1) + " cycles";
    recorder_.event(EventKind::kCompleted, report_.message);
    if (config_.stop_mode == StopMode::kTorqueOff) {
      if (const HardwareResult r = torque_off(); !r) {
        report_.outcome = ExecutionOutcome::kBusFault;
        report_.message += ", but the hardware could not be deactivated: " + r.message;
      }
    }
  }
  recorder_.row(last_command_, measured_.positions);
  return done;
}

double Execution::trajectory_time_s() const {
  return phase_ == Phase::kApproaching ? 0.0 : time_s_ - approach_s_;
}

}  // namespace jl2p::hw
