#include "jl2p/hw/trajectory_executor.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "jl2p/hw/trajectory_sampler.hpp"
#include "jl2p/trajectory/limit_bounds.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p::hw {
namespace {

constexpr long kMaxDeadlineMissEvents = 10;
// A command within this of its target counts as on it (rad): far below any encoder's resolution
// (4096 counts a turn: 1.5e-3 rad), far above the rounding of the spline and the limiter's
// keeping 1e-7 below the limits (what a trajectory made at exactly the limits meets).
constexpr double kOnTarget = 1e-6;

// A figure in a message (radians, seconds, hertz): 4 significant digits ("0.5236", "1.2e+03").
std::string format_short(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value;
  return text.str();
}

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

// Where playing the trajectory exactly (from its first point at rest, to its last at rest,
// sampled every period) would break a limit first: the joint, the time and the figure.
// The first velocity of the file's velocity column that its positions contradict: the spline
// through the points takes the file's velocities as its slopes, so a column that lies (scaled,
// wrong sign, copied from another joint) would play another motion than the positions say.
// Between two steps a velocity can change by at most acceleration * dt, so the velocity at a
// point and the mean velocity of the positions around it differ by at most that.
std::optional<std::string> first_contradicted_velocity(const JointTrajectory& trajectory,
                                                       const std::vector<int>& columns,
                                                       const std::vector<JointLimits>& limits,
                                                       const std::vector<std::string>& names) {
  const int steps = trajectory.step_count();
  if (trajectory.velocities.size() == 0 || steps < 2) return std::nullopt;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    const int c = columns[j];
    if (c < 0) continue;
    for (int k = 0; k < steps; ++k) {
      const int before = std::max(k - 1, 0), after = std::min(k + 1, steps - 1);
      const double span = trajectory.times_s[static_cast<std::size_t>(after)] -
                          trajectory.times_s[static_cast<std::size_t>(before)];
      const double mean = (trajectory.positions(after, c) - trajectory.positions(before, c)) / span;
      const double given = trajectory.velocities(k, c);
      const double allowed = limits[j].acceleration * span * 1.01 + 1e-6 * (1.0 + std::abs(mean));
      if (trajectory.accelerations.size() != 0 &&
          !(std::abs(trajectory.accelerations(k, c)) <= limits[j].acceleration * 1.01 + 1e-9)) {
        return "joint '" + names[j] +
               "' at t=" + format_number(trajectory.times_s[static_cast<std::size_t>(k)]) +
               " s: the file's acceleration " + format_short(trajectory.accelerations(k, c)) +
               " is beyond its limit " + format_short(limits[j].acceleration);
      }
      if (std::abs(given - mean) > allowed) {
        return "joint '" + names[j] +
               "' at t=" + format_number(trajectory.times_s[static_cast<std::size_t>(k)]) +
               " s: the file's velocity " + format_short(given) +
               " disagrees with its positions, which move at " + format_short(mean) +
               " there (more than its acceleration limit allows)";
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> first_limit_violation(const JointTrajectory& trajectory,
                                                 const std::vector<int>& columns,
                                                 const std::vector<JointLimits>& limits,
                                                 const std::vector<std::string>& names,
                                                 double rate_hz) {
  const double period_s = 1.0 / rate_hz;
  // 1e-6 relative: far above the rounding of finite differences, far below any real excess.
  constexpr double kSlack = 1.0 + 1e-6;
  TrajectorySampler sampler(trajectory);
  const std::size_t n = columns.size();
  std::vector<double> position(n, 0.0);
  std::vector<double> velocity(n, 0.0);
  const double duration = trajectory.duration_s();
  // One cycle past the end, where the joint stands at the last point.
  const long cycles = static_cast<long>(std::ceil(duration / period_s - 1e-9)) + 2;
  for (long k = 0; k < cycles; ++k) {
    const double cycle_s = static_cast<double>(k) / rate_hz;  // 163 / 100 Hz prints as 1.63
    const double t = std::min(cycle_s, duration);
    sampler.seek(t);
    for (std::size_t j = 0; j < n; ++j) {
      if (columns[j] < 0) continue;
      const JointLimits& lim = limits[j];
      const double q = sampler.position(columns[j]);
      const double v = k == 0 ? 0.0 : (q - position[j]) / period_s;
      const double a = (v - velocity[j]) / period_s;
      position[j] = q;
      velocity[j] = v;
      const auto at = [&] {  // built only for the message: the check runs every sample
        return "joint '" + names[j] + "' at t=" + format_number(cycle_s) + " s ";
      };
      if (!lim.contains(q)) {
        return at() + "is at " + format_short(q) + ", outside its limits [" +
               format_short(lim.lower) + ", " + format_short(lim.upper) + "]";
      }
      // Plus the rounding of the finite differences themselves (a few ulps of the position per
      // period), which a relative slack alone misses for tiny limits (1e-6 rad/s^2).
      const double rounding_v =
          8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(q)) / period_s;
      if (std::abs(v) > lim.velocity * kSlack + rounding_v) {
        return at() + "needs a velocity of " + format_short(std::abs(v)) + ", its limit is " +
               format_short(lim.velocity);
      }
      if (std::abs(a) > lim.acceleration * kSlack + 2.0 * rounding_v / period_s) {
        return at() + "needs an acceleration of " + format_short(std::abs(a)) + ", its limit is " +
               format_short(lim.acceleration);
      }
    }
  }
  return std::nullopt;
}

// One execution: the state of the loop, so that run() reads as the sequence of steps.
class Execution {
 public:
  Execution(HardwareInterface& hardware, const std::vector<JointLimits>& limits,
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
        sink_(sink),
        held_command_(held_command),
        n_(hardware.joint_count()),
        period_s_(1.0 / config.rate_hz) {
    report_.log.joint_names = hardware.joint_names();
    for (std::size_t j = 0; j < n_; ++j) {
      report_.joints.push_back({hardware.joint_names()[j], limits[j]});
    }
    command_.assign(n_, 0.0);
    last_command_.assign(n_, 0.0);
    command_velocity_.assign(n_, 0.0);
    limited_.assign(n_, false);
    clamped_.assign(n_, false);
    // Room for the in-memory log up front, so the loop does not allocate.
    if (sink_ == nullptr) {
      const double expected_cycles = trajectory.duration_s() * config.rate_hz + 16.0;
      const auto rows = static_cast<std::size_t>(
          std::min(expected_cycles, static_cast<double>(ExecutionLog::kMaxRows)));
      report_.log.times_s.reserve(rows);
      report_.log.events.reserve(rows);
      report_.log.commanded.reserve(rows * n_);
      report_.log.measured.reserve(rows * n_);
    }
  }

  ExecutionReport run() {
    if (sink_ != nullptr)
      sink_->begin(hw_.describe(), hw_.joint_names(), config_.rate_hz);  // nothing moved yet
    if (!start()) return finish();
    const double start_s = clock_.now_s();
    // Wall time lost to late cycles: a late cycle is not caught up by running the next ones
    // back to back (which would move the joints faster than their limits in real time); the
    // trajectory's clock waits instead.
    double lost_s = 0.0;
    for (long k = 0;; ++k) {
      cycle_ = k;
      time_s_ =
          static_cast<double>(k) / config_.rate_hz;  // k * period_s_ prints 1.6300000000000001
      if (k > 0) {
        // After a cycle that overran its period, the next one comes a full period after it
        // ended (its write may have reached the servos only at the end).
        const double due_s = start_s + lost_s + time_s_;
        const double now_s = clock_.now_s();
        if (now_s > due_s) lost_s += now_s + period_s_ - due_s;
        clock_.sleep_until_s(start_s + lost_s + time_s_);
      }
      const double cycle_begin_s = clock_.now_s();
      row_event_ = EventKind::kNone;
      if (k == 0)
        add_event(EventKind::kStart, "playing " + std::to_string(trajectory_.step_count()) +
                                         " steps over " + format_short(trajectory_.duration_s()) +
                                         " s at " + format_short(config_.rate_hz) + " Hz");
      const bool done = cycle();
      ++report_.cycles;
      const double work_s = clock_.now_s() - cycle_begin_s;
      report_.max_cycle_work_s = std::max(report_.max_cycle_work_s, work_s);
      const double late_s = clock_.now_s() - (start_s + lost_s + time_s_ + period_s_);
      if (late_s > 0.0) {
        ++report_.deadline_misses;
        if (report_.deadline_misses <= kMaxDeadlineMissEvents) {
          add_event(EventKind::kDeadlineMiss, "cycle ended " + format_short(late_s * 1e3) +
                                                  " ms after its deadline (work " +
                                                  format_short(work_s * 1e3) + " ms, period " +
                                                  format_short(period_s_ * 1e3) + " ms)");
        }
      }
      if (done) break;
    }
    // The last cycle's period counts: N cycles at rate R take N / R seconds.
    report_.elapsed_s =
        std::max(clock_.now_s(),
                 start_s + lost_s + static_cast<double>(report_.cycles) * period_s_) -
        start_s;
    return finish();
  }

 private:
  // What the loop is doing: following the trajectory, or braking to rest (after a stop
  // request or, in hold mode, an e-stop or tracking error) with the outcome to report then.
  // kApproaching: from where the joints are to the trajectory's first point, within the limits,
  // before the trajectory's clock starts (its timing is then played as planned, not limited).
  enum class Phase { kApproaching, kPlaying, kBraking };

  ExecutionReport finish() {
    report_.final_state = hw_.state();
    report_.last_command = last_command_;
    return std::move(report_);
  }

  void add_event(EventKind kind, std::string message) {
    ExecutionEvent event{cycle_, time_s_, kind, std::move(message)};
    if (sink_ != nullptr) sink_->event(event);
    if (report_.events.size() < ExecutionReport::kMaxEvents) {
      report_.events.push_back(std::move(event));
    } else {
      ++report_.dropped_events;
    }
    if (static_cast<int>(kind) > static_cast<int>(row_event_)) row_event_ = kind;
  }

  void log_row() {
    ++report_.log_rows;
    report_.last_time_s = time_s_;
    if (sink_ != nullptr) {
      sink_->row(time_s_, row_event_, last_command_, measured_.positions);
      return;
    }
    report_.log.append(time_s_, row_event_, last_command_, measured_.positions);
  }

  // Calls `call` until it succeeds, max_attempts bus attempts were made (a backend that
  // retries by itself counts each of its own), or the deadline passed; each failure is an event.
  template <typename Call>
  HardwareResult with_retries(const char* what, Call&& call) {
    const double deadline_s = clock_.now_s() + config_.fault_deadline_s;
    HardwareResult result;
    int attempts_made = 0;
    for (int attempt = 1;; ++attempt) {
      result = call();
      log_notices();
      if (result) return result;
      attempts_made += std::max(1, hw_.attempts_per_call());
      if (attempts_made >= config_.max_attempts || clock_.now_s() >= deadline_s) break;
      add_event(EventKind::kRetry, std::string(what) + " failed (attempt " +
                                       std::to_string(attempt) + "), retrying: " + result.message);
    }
    return result;
  }

  // What the backend recovered from by itself (a reconnect, a flushed stale reply).
  void log_notices() {
    for (std::string& notice : hw_.take_notices()) add_event(EventKind::kRetry, std::move(notice));
  }

  bool estop_pressed() {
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

  void release_enable() {
    if (safety_ == nullptr) return;
    const HardwareResult result = safety_->set_enable(false);
    if (!result)
      add_event(EventKind::kBusFault, "could not release the enable line: " + result.message);
  }

  bool stop_requested() const {
    return stop_request_ != nullptr && stop_request_->load(std::memory_order_relaxed);
  }

  bool refuse(const std::string& message) {
    report_.message = message;
    add_event(EventKind::kRefused, report_.message);
    return false;
  }

  // The read of the start: false with the outcome set (bus fault, torque off where active).
  bool read_start(const std::string& what) {
    const HardwareResult r = with_retries("read", [&] { return hw_.read(measured_); });
    if (r) return true;
    report_.outcome = ExecutionOutcome::kBusFault;
    report_.message = what + r.message;
    add_event(EventKind::kBusFault, report_.message);
    if (hw_.state() == LifecycleState::kActive) torque_off();
    return false;
  }

  // Every measured joint within its limits, else refused (nothing may move).
  bool start_within_limits() {
    for (std::size_t j = 0; j < n_; ++j) {
      const double p = measured_.positions[j];
      if (!limits_[j].contains(p)) {
        refuse("refused to start: joint '" + hw_.joint_names()[j] + "' is at " + format_short(p) +
               ", outside its limits [" + format_short(limits_[j].lower) + ", " +
               format_short(limits_[j].upper) + "]");
        return false;
      }
    }
    return true;
  }

  // Start-up checks; false (with the outcome set) when nothing may move.
  bool start() {
    report_.outcome = ExecutionOutcome::kRefused;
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
    const bool was_active = hw_.state() == LifecycleState::kActive;
    if (!read_start("could not read the start position: ")) return false;
    if (!start_within_limits()) return false;
    // On hardware still active from the previous run the servos hold its last command (the
    // measured position may sag below it): the commands go on from there, without a step.
    std::vector<double> start = measured_.positions;
    if (was_active && held_command_ != nullptr && held_command_->size() == n_)
      start = *held_command_;
    for (std::size_t j = 0; j < n_ && !config_.allow_limiting; ++j) {
      if (columns_[j] < 0) continue;
      const double gap = std::abs(trajectory_.positions(0, columns_[j]) - start[j]);
      if (gap > config_.tracking_tolerance) {
        return refuse(
            "refused to start: the trajectory starts joint '" + hw_.joint_names()[j] + "' at " +
            format_short(trajectory_.positions(0, columns_[j])) + ", " + format_short(gap) +
            " from where it is (" + format_short(start[j]) +
            "), more than the tracking tolerance " + format_short(config_.tracking_tolerance) +
            "; start it from the robot's pose, or allow limiting to move there within the limits");
      }
    }
    if (safety_ != nullptr) {
      if (const HardwareResult r = safety_->set_enable(true); !r) {
        report_.outcome = ExecutionOutcome::kBusFault;
        report_.message = "could not assert the enable line: " + r.message;
        add_event(EventKind::kBusFault, report_.message);
        if (was_active) torque_off();
        return false;
      }
    }
    if (!was_active) {
      if (const HardwareResult r = hw_.activate(); !r) {
        report_.outcome = ExecutionOutcome::kBusFault;
        report_.message = "could not activate the hardware: " + r.message;
        add_event(EventKind::kBusFault, report_.message);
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
      start = measured_.positions;
    }
    report_.start_positions = start;
    last_command_ = start;
    targets_.emplace(trajectory_, columns_, limits_, start);
    for (std::size_t j = 0; j < n_; ++j) {
      if (columns_[j] >= 0 &&
          std::abs(limits_[j].clamp(trajectory_.positions(0, columns_[j])) - start[j]) > kOnTarget)
        phase_ = Phase::kApproaching;
    }
    report_.outcome = ExecutionOutcome::kCompleted;
    return true;
  }

  // command_ = one limited step towards the trajectory at time_s_. Returns whether every joint
  // is on its (clamped) target, slow enough to stand still at the next step.
  bool follow_command() {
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
          add_event(EventKind::kMotionLimited,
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
          add_event(EventKind::kPositionClamped,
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

  // command_ = one step of braking at the acceleration limits. Returns whether every joint is
  // at rest.
  bool brake_command() {
    bool at_rest = true;
    for (std::size_t j = 0; j < n_; ++j) {
      command_[j] = braking_step(limits_[j], last_command_[j], command_velocity_[j], period_s_);
      if (command_[j] != last_command_[j]) at_rest = false;
    }
    return at_rest;
  }

  // Category 0: the enable line drops first (it needs no bus), then the drives are told.
  HardwareResult torque_off() {
    release_enable();
    const HardwareResult r = hw_.deactivate();
    log_notices();
    report_.deactivation_failure = r ? std::string() : r.message;
    add_event(EventKind::kStopped, r ? std::string("hardware deactivated (torque off)")
                                     : "deactivation reported a failure: " + r.message);
    return r;
  }

  // A fault (e-stop, tracking error) while playing: torque off at once, or brake to rest and
  // hold, per stop_mode. Returns whether the run is over.
  bool stop_for(ExecutionOutcome outcome, EventKind kind, const std::string& message) {
    report_.outcome = outcome;
    report_.message = message;
    add_event(kind, message);
    if (config_.stop_mode == StopMode::kTorqueOff) {
      torque_off();
      log_row();
      return true;
    }
    phase_ = Phase::kBraking;
    add_event(EventKind::kStopped, "braking to rest at the acceleration limits, then holding");
    return false;
  }

  // A read or write that failed through its retries: the hardware is deactivated.
  void bus_fault(const std::string& message, bool measured) {
    report_.outcome = ExecutionOutcome::kBusFault;
    report_.message = message;
    add_event(EventKind::kBusFault, message);
    torque_off();
    if (measured) log_row();
  }

  // The checks of a cycle after the read; true when the run is over.
  bool check_faults() {
    if (estop_pressed()) {
      if (phase_ == Phase::kBraking && config_.stop_mode == StopMode::kHold) {
        // Already braking to a hold: the e-stop is that stop; it is reported as the cause.
        if (report_.outcome != ExecutionOutcome::kEstop) {
          report_.outcome = ExecutionOutcome::kEstop;
          report_.message = estop_message_;
          add_event(EventKind::kEstop, estop_message_ + " while braking: braking on to a hold");
        }
        return false;
      }
      return stop_for(ExecutionOutcome::kEstop, EventKind::kEstop, estop_message_);
    }
    if (phase_ == Phase::kBraking) {
      // Still watched while braking: a joint that falls far behind its braking commands
      // (stalled, or against an obstacle) ends the stop at once, torque off.
      for (std::size_t j = 0; j < n_; ++j) {
        const double error = std::abs(measured_.positions[j] - last_command_[j]);
        if (error > 2.0 * config_.tracking_tolerance) {
          const std::string message = "tracking error while braking: joint '" +
                                      hw_.joint_names()[j] + "' is " + format_short(error) +
                                      " from its command (more than twice the tolerance " +
                                      format_short(config_.tracking_tolerance) + "): torque off";
          if (report_.outcome != ExecutionOutcome::kEstop)
            report_.outcome = ExecutionOutcome::kTrackingError;
          report_.message = message;
          add_event(EventKind::kTrackingError, message);
          torque_off();
          log_row();
          return true;
        }
      }
      return false;
    }
    for (std::size_t j = 0; j < n_; ++j) {
      const double error = std::abs(measured_.positions[j] - last_command_[j]);
      if (error > config_.tracking_tolerance) {
        return stop_for(ExecutionOutcome::kTrackingError, EventKind::kTrackingError,
                        "tracking error: joint '" + hw_.joint_names()[j] + "' measured " +
                            format_short(measured_.positions[j]) + ", commanded " +
                            format_short(last_command_[j]) + " (error " + format_short(error) +
                            " > tolerance " + format_short(config_.tracking_tolerance) + ")");
      }
    }
    if (stop_requested()) {
      phase_ = Phase::kBraking;
      report_.outcome = ExecutionOutcome::kStopRequested;
      report_.message = "stopped on request at t=" + format_short(time_s_) + " s of " +
                        format_short(trajectory_.duration_s()) + " s, braked within limits";
      add_event(EventKind::kStopped, "stop requested: braking at the acceleration limits");
    }
    return false;
  }

  // Peaks of the command just written (command_ against last_command_ and its velocity).
  void record_peaks() {
    for (std::size_t j = 0; j < n_; ++j) {
      JointPeaks& peaks = report_.joints[j];
      const double velocity = (command_[j] - last_command_[j]) / period_s_;
      peaks.max_velocity = std::max(peaks.max_velocity, std::abs(velocity));
      peaks.max_acceleration =
          std::max(peaks.max_acceleration, std::abs(velocity - command_velocity_[j]) / period_s_);
      command_velocity_[j] = velocity;
    }
  }

  // One control cycle; true when the run is over.
  bool cycle() {
    if (const HardwareResult r = with_retries("read", [&] { return hw_.read(measured_); }); !r) {
      bus_fault("read failed: " + r.message, false);
      return true;
    }
    for (std::size_t j = 0; j < n_; ++j) {
      const double error = std::abs(measured_.positions[j] - last_command_[j]);
      report_.joints[j].max_tracking_error = std::max(report_.joints[j].max_tracking_error, error);
      report_.max_tracking_error = std::max(report_.max_tracking_error, error);
    }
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
    record_peaks();
    last_command_ = command_;
    if (phase_ == Phase::kBraking) {
      if (at_rest) {
        add_event(EventKind::kStopped, report_.outcome == ExecutionOutcome::kStopRequested
                                           ? report_.message
                                           : std::string("at rest, holding"));
        if (config_.stop_mode == StopMode::kTorqueOff) torque_off();
      }
      log_row();
      return at_rest;
    }
    if (phase_ == Phase::kApproaching) {
      if (reached) {  // at the first point, at rest: the trajectory's clock starts next cycle
        phase_ = Phase::kPlaying;
        approach_s_ = time_s_ + period_s_;
        add_event(EventKind::kStart, "reached the trajectory's start in " +
                                         format_short(approach_s_) + " s; playing it from there");
      }
      log_row();
      return false;
    }
    const bool done = reached && trajectory_time_s() >= trajectory_.duration_s();
    if (done) {
      report_.message = "completed " + format_short(trajectory_.duration_s()) + " s in " +
                        std::to_string(cycle_ + 1) + " cycles";
      add_event(EventKind::kCompleted, report_.message);
      if (config_.stop_mode == StopMode::kTorqueOff) {
        if (const HardwareResult r = torque_off(); !r) {
          report_.outcome = ExecutionOutcome::kBusFault;
          report_.message += ", but the hardware could not be deactivated: " + r.message;
        }
      }
    }
    log_row();
    return done;
  }

  HardwareInterface& hw_;
  const std::vector<JointLimits>& limits_;
  const ExecutorConfig& config_;
  Clock& clock_;
  SafetyIo* safety_;
  const JointTrajectory& trajectory_;
  std::vector<int> columns_;  // trajectory column of each hardware joint, or -1
  const std::atomic<bool>* stop_request_;
  ExecutionLogSink* sink_;                   // may be null: the log stays in memory
  const std::vector<double>* held_command_;  // the previous run's last command, or null
  std::size_t n_;
  double period_s_;

  ExecutionReport report_;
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
  double trajectory_time_s() const {
    return phase_ == Phase::kApproaching ? 0.0 : time_s_ - approach_s_;
  }
  EventKind row_event_ = EventKind::kNone;
  std::string estop_message_;
};

}  // namespace

const char* to_string(StopMode mode) {
  return mode == StopMode::kHold ? "hold" : "torque_off";
}

const char* to_string(ExecutionOutcome outcome) {
  switch (outcome) {
    case ExecutionOutcome::kCompleted: return "completed";
    case ExecutionOutcome::kRefused: return "refused";
    case ExecutionOutcome::kEstop: return "estop";
    case ExecutionOutcome::kTrackingError: return "tracking_error";
    case ExecutionOutcome::kBusFault: return "bus_fault";
    case ExecutionOutcome::kStopRequested: return "stop_requested";
  }
  return "unknown";
}

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::kNone: return "none";
    case EventKind::kStart: return "start";
    case EventKind::kMotionLimited: return "motion_limited";
    case EventKind::kPositionClamped: return "position_clamped";
    case EventKind::kRetry: return "retry";
    case EventKind::kDeadlineMiss: return "deadline_miss";
    case EventKind::kCompleted: return "completed";
    case EventKind::kStopped: return "stopped";
    case EventKind::kRefused: return "refused";
    case EventKind::kEstop: return "estop";
    case EventKind::kTrackingError: return "tracking_error";
    case EventKind::kBusFault: return "bus_fault";
  }
  return "unknown";
}

void ExecutorConfig::validate(const std::string& where) const {
  if (!(rate_hz >= kMinRateHz && rate_hz <= kMaxRateHz)) {
    throw InputError(where, "rate_hz must be in [" + format_number(kMinRateHz) + ", " +
                                format_number(kMaxRateHz) + "] Hz, got " + format_number(rate_hz));
  }
  if (!(tracking_tolerance > 0.0) || !std::isfinite(tracking_tolerance)) {
    throw InputError(where, "tracking_tolerance must be a finite number > 0");
  }
  if (!(fault_deadline_s >= 0.0) || !std::isfinite(fault_deadline_s)) {
    throw InputError(where, "fault_deadline_s must be a finite number >= 0");
  }
  if (max_attempts < 1) throw InputError(where, "max_attempts must be at least 1");
}

TrajectoryExecutor::TrajectoryExecutor(HardwareInterface& hardware, std::vector<JointLimits> limits,
                                       ExecutorConfig config, Clock& clock, SafetyIo* safety)
    : hardware_(hardware),
      limits_(std::move(limits)),
      config_(config),
      clock_(clock),
      safety_(safety) {
  config_.validate("executor");
  if (limits_.size() != hardware_.joint_count()) {
    throw InputError("executor", "got limits for " + std::to_string(limits_.size()) +
                                     " joints, the hardware has " +
                                     std::to_string(hardware_.joint_count()));
  }
  for (std::size_t j = 0; j < limits_.size(); ++j) {
    const JointLimits& l = limits_[j];
    const std::string where = "executor: joint '" + hardware_.joint_names()[j] + "'";
    if (!std::isfinite(l.lower) || !std::isfinite(l.upper) || l.lower > l.upper) {
      throw InputError(where, "needs finite position limits with lower <= upper");
    }
    if (!std::isfinite(l.velocity) || !(l.velocity > 0.0)) {
      throw InputError(where, "needs a finite velocity limit > 0");
    }
    if (!std::isfinite(l.acceleration) || !(l.acceleration > 0.0)) {
      throw InputError(where, "needs a finite acceleration limit > 0");
    }
  }
}

TrajectoryExecutor::TrajectoryFit TrajectoryExecutor::fit(const JointTrajectory& trajectory) const {
  trajectory.validate("trajectory");
  TrajectoryFit fitted{std::vector<int>(hardware_.joint_count(), -1), limits_};
  const auto& names = hardware_.joint_names();
  for (int c = 0; c < trajectory.joint_count(); ++c) {
    const std::string& name = trajectory.joint_names[static_cast<std::size_t>(c)];
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      throw InputError("trajectory",
                       "joint '" + name + "' is not a joint of the hardware (" + join(names) + ")");
    }
    fitted.columns[static_cast<std::size_t>(it - names.begin())] = c;
  }
  // Limits the trajectory was made under tighten the hardware's (never loosen them).
  for (std::size_t j = 0; j < fitted.limits.size() && !trajectory.limits.empty(); ++j) {
    if (fitted.columns[j] < 0) continue;
    const JointLimits& t = trajectory.limits[static_cast<std::size_t>(fitted.columns[j])];
    JointLimits& l = fitted.limits[j];
    l.lower = std::max(l.lower, t.lower);
    l.upper = std::min(l.upper, t.upper);
    l.velocity = std::min(l.velocity, t.velocity);
    l.acceleration = std::min(l.acceleration, t.acceleration);
    if (l.lower > l.upper) {
      throw InputError("trajectory",
                       "joint '" + names[j] + "': its limits do not overlap the hardware's");
    }
  }
  if (const auto lie =
          first_contradicted_velocity(trajectory, fitted.columns, fitted.limits, names))
    throw InputError("trajectory", *lie);
  if (!config_.allow_limiting) {
    if (const auto violation = first_limit_violation(trajectory, fitted.columns, fitted.limits,
                                                     names, config_.rate_hz)) {
      throw InputError("trajectory", "cannot be followed within the limits at " +
                                         format_number(config_.rate_hz) + " Hz: " + *violation +
                                         " (allow limiting to play it slowed within the limits)");
    }
  }
  return fitted;
}

void TrajectoryExecutor::check_fits(const JointTrajectory& trajectory) const {
  fit(trajectory);
}

ExecutionReport TrajectoryExecutor::run(const JointTrajectory& trajectory,
                                        const std::atomic<bool>* stop_request,
                                        ExecutionLogSink* log) {
  static_assert(std::atomic<bool>::is_always_lock_free, "stop requests are set by signal handlers");
  TrajectoryFit fitted = fit(trajectory);
  Execution execution(hardware_, fitted.limits, config_, clock_, safety_, trajectory,
                      std::move(fitted.columns), stop_request, log,
                      held_command_.empty() ? nullptr : &held_command_);
  try {
    ExecutionReport report = execution.run();
    // What the servos hold until the next run (nothing when the torque is off).
    held_command_ =
        report.final_state == LifecycleState::kActive ? report.last_command : std::vector<double>{};
    return report;
  } catch (...) {
    // Nothing may leave the loop with the drives on: torque off (enable line first), then on.
    held_command_.clear();
    if (safety_ != nullptr) safety_->set_enable(false);
    if (hardware_.state() == LifecycleState::kActive) hardware_.deactivate();
    throw;
  }
}

bool ExecutionReport::within_limits() const {
  return std::all_of(joints.begin(), joints.end(),
                     [](const JointPeaks& j) { return j.within_limits(); });
}

void print_joint_peaks(std::ostream& out, const std::vector<JointPeaks>& joints) {
  const auto fixed = [](double value, int digits) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(digits) << value;
    return text.str();
  };
  out << std::left << std::setw(20) << "joint" << std::right << std::setw(14) << "max |v| rad/s"
      << std::setw(8) << "limit" << std::setw(6) << "used" << std::setw(16) << "max |a| rad/s2"
      << std::setw(8) << "limit" << std::setw(6) << "used" << std::setw(14) << "tracking rad"
      << std::setw(9) << "limited" << std::setw(9) << "clamped"
      << "\n";
  for (const JointPeaks& j : joints) {
    out << std::left << std::setw(20) << j.name << std::right << std::setw(14)
        << fixed(j.max_velocity, 3) << std::setw(8) << fixed(j.limits.velocity, 2) << std::setw(5)
        << fixed(100.0 * j.max_velocity / j.limits.velocity, 0) << "%" << std::setw(16)
        << fixed(j.max_acceleration, 2) << std::setw(8) << fixed(j.limits.acceleration, 1)
        << std::setw(5) << fixed(100.0 * j.max_acceleration / j.limits.acceleration, 0) << "%"
        << std::setw(14) << fixed(j.max_tracking_error, 4) << std::setw(9) << j.limited_commands
        << std::setw(9) << j.position_clamped_commands << "\n";
  }
}

void ExecutionLog::append(double time_s, EventKind event, const std::vector<double>& commanded_row,
                          const std::vector<double>& measured_row) {
  if (rows() >= kMaxRows) {
    ++dropped_rows;
    return;
  }
  times_s.push_back(time_s);
  events.push_back(static_cast<int>(event));
  commanded.insert(commanded.end(), commanded_row.begin(), commanded_row.end());
  measured.insert(measured.end(), measured_row.begin(), measured_row.end());
}

}  // namespace jl2p::hw
