#include "jl2p/hw/trajectory_executor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::hw {
namespace {

constexpr long kMaxDeadlineMissEvents = 10;

std::string format_rad(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value;
  return text.str();
}

// One execution: the state of the loop, so that run() reads as the sequence of steps.
class Execution {
 public:
  Execution(HardwareInterface& hardware, const std::vector<JointLimits>& limits,
            const ExecutorConfig& config, Clock& clock, SafetyIo* safety,
            const JointTrajectory& trajectory, std::vector<int> columns,
            const std::atomic<bool>* stop_request)
      : hw_(hardware), limits_(limits), config_(config), clock_(clock), safety_(safety),
        trajectory_(trajectory), columns_(std::move(columns)), stop_request_(stop_request),
        n_(hardware.joint_count()), period_s_(1.0 / config.rate_hz) {
    report_.log.joint_names = hardware.joint_names();
    command_.assign(n_, 0.0);
    last_command_.assign(n_, 0.0);
    command_velocity_.assign(n_, 0.0);
    start_position_.assign(n_, 0.0);
    velocity_limited_.assign(n_, false);
    position_limited_.assign(n_, false);
    // Room for the whole run up front (up to 2^20 cycles), so the loop does not allocate.
    const double expected_cycles = trajectory.duration_s() * config.rate_hz + 16.0;
    const auto rows = static_cast<std::size_t>(std::min(expected_cycles, 1048576.0));
    report_.log.times_s.reserve(rows);
    report_.log.events.reserve(rows);
    report_.log.commanded.reserve(rows * n_);
    report_.log.measured.reserve(rows * n_);
  }

  ExecutionReport run() {
    if (!start()) return finish();
    const double start_s = clock_.now_s();
    for (long k = 0;; ++k) {
      cycle_ = k;
      time_s_ = static_cast<double>(k) * period_s_;
      if (k > 0) clock_.sleep_until_s(start_s + time_s_);
      const double cycle_begin_s = clock_.now_s();
      row_event_ = EventKind::kNone;
      if (k == 0) add_event(EventKind::kStart, "playing " + std::to_string(trajectory_.step_count()) +
                                                   " steps over " + format_rad(trajectory_.duration_s()) +
                                                   " s at " + format_rad(config_.rate_hz) + " Hz");
      const bool done = cycle();
      ++report_.cycles;
      const double work_s = clock_.now_s() - cycle_begin_s;
      report_.max_cycle_work_s = std::max(report_.max_cycle_work_s, work_s);
      const double late_s = clock_.now_s() - (start_s + time_s_ + period_s_);
      if (late_s > 0.0) {
        ++report_.deadline_misses;
        if (report_.deadline_misses <= kMaxDeadlineMissEvents) {
          add_event(EventKind::kDeadlineMiss,
                    "cycle ended " + format_rad(late_s * 1e3) + " ms after its deadline (work " +
                        format_rad(work_s * 1e3) + " ms, period " + format_rad(period_s_ * 1e3) + " ms)");
        }
      }
      if (done) break;
    }
    // The last cycle's period counts: N cycles at rate R take N / R seconds.
    report_.elapsed_s = std::max(clock_.now_s(), start_s + static_cast<double>(report_.cycles) * period_s_) - start_s;
    return finish();
  }

 private:
  ExecutionReport finish() {
    report_.final_state = hw_.state();
    return std::move(report_);
  }

  void add_event(EventKind kind, std::string message) {
    report_.events.push_back({cycle_, time_s_, kind, std::move(message)});
    if (static_cast<int>(kind) > static_cast<int>(row_event_)) row_event_ = kind;
  }

  void log_row() {
    report_.log.times_s.push_back(time_s_);
    report_.log.events.push_back(static_cast<int>(row_event_));
    report_.log.commanded.insert(report_.log.commanded.end(), last_command_.begin(),
                                 last_command_.end());
    report_.log.measured.insert(report_.log.measured.end(), measured_.positions.begin(),
                                measured_.positions.end());
  }

  // Calls `call` until it succeeds, it has been tried max_attempts times, or the deadline
  // passed; each failure is an event.
  template <typename Call>
  HardwareResult with_retries(const char* what, Call&& call) {
    const double deadline_s = clock_.now_s() + config_.fault_deadline_s;
    HardwareResult result;
    for (int attempt = 1;; ++attempt) {
      result = call();
      if (result) return result;
      if (attempt >= config_.max_attempts || clock_.now_s() >= deadline_s) break;
      add_event(EventKind::kRetry, std::string(what) + " failed (attempt " +
                                       std::to_string(attempt) + "), retrying: " + result.message);
    }
    return result;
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
    if (!result) add_event(EventKind::kBusFault, "could not release the enable line: " + result.message);
  }

  bool stop_requested() const {
    return stop_request_ != nullptr && stop_request_->load(std::memory_order_relaxed);
  }

  // Start-up checks; false (with the outcome set) when nothing may move.
  bool start() {
    report_.outcome = ExecutionOutcome::kRefused;
    if (hw_.state() == LifecycleState::kUnconfigured) {
      report_.message = hw_.describe() +
                        ": hardware must be configured and inactive (or active, holding) to "
                        "start, but it is " + to_string(hw_.state());
      add_event(EventKind::kRefused, report_.message);
      return false;
    }
    if (stop_requested()) {
      report_.outcome = ExecutionOutcome::kStopRequested;
      report_.message = "stop requested before the start: nothing moved";
      add_event(EventKind::kRefused, report_.message);
      return false;
    }
    if (estop_pressed()) {
      report_.message = "refused to start: " + estop_message_;
      add_event(EventKind::kRefused, report_.message);
      return false;
    }
    if (const HardwareResult r = with_retries("read", [&] { return hw_.read(measured_); }); !r) {
      report_.outcome = ExecutionOutcome::kBusFault;
      report_.message = "could not read the start position: " + r.message;
      add_event(EventKind::kBusFault, report_.message);
      return false;
    }
    for (std::size_t j = 0; j < n_; ++j) {
      const double p = measured_.positions[j];
      if (!limits_[j].contains(p)) {
        report_.message = "refused to start: joint '" + hw_.joint_names()[j] + "' is at " +
                          format_rad(p) + ", outside its limits [" + format_rad(limits_[j].lower) +
                          ", " + format_rad(limits_[j].upper) + "]";
        add_event(EventKind::kRefused, report_.message);
        return false;
      }
    }
    start_position_ = measured_.positions;
    report_.start_positions = start_position_;
    last_command_ = start_position_;
    if (safety_ != nullptr) {
      if (const HardwareResult r = safety_->set_enable(true); !r) {
        report_.outcome = ExecutionOutcome::kBusFault;
        report_.message = "could not assert the enable line: " + r.message;
        add_event(EventKind::kBusFault, report_.message);
        return false;
      }
    }
    if (hw_.state() == LifecycleState::kActive) {
      // Holding the end of a previous run: carry on from here, the torque stays on.
    } else if (const HardwareResult r = hw_.activate(); !r) {
      report_.outcome = ExecutionOutcome::kBusFault;
      report_.message = "could not activate the hardware: " + r.message;
      add_event(EventKind::kBusFault, report_.message);
      release_enable();
      return false;
    }
    report_.outcome = ExecutionOutcome::kCompleted;
    return true;
  }

  // Position the trajectory asks of hardware joint j at time_s_ (linear interpolation; the
  // last point after the end; the start position for joints the trajectory does not name).
  void desired_positions() {
    const auto& times = trajectory_.times_s;
    while (segment_ + 1 < times.size() && times[segment_ + 1] <= time_s_) ++segment_;
    const int k = static_cast<int>(segment_);
    const bool past_end = segment_ + 1 >= times.size();
    const double alpha =
        past_end ? 0.0 : (time_s_ - times[segment_]) / (times[segment_ + 1] - times[segment_]);
    for (std::size_t j = 0; j < n_; ++j) {
      const int c = columns_[j];
      if (c < 0) {
        command_[j] = start_position_[j];
      } else if (past_end) {
        command_[j] = trajectory_.positions(k, c);
      } else {
        const double a = trajectory_.positions(k, c);
        const double b = trajectory_.positions(k + 1, c);
        command_[j] = a + alpha * (b - a);
      }
    }
  }

  // Limits command_ in place: one velocity-limited step from last_command_, then the position
  // limits. Both hold afterwards because last_command_ itself is within the position limits.
  // Returns whether the command now equals the (clamped) desired position of every joint.
  bool limit_command() {
    bool reached = true;
    for (std::size_t j = 0; j < n_; ++j) {
      const JointLimits& lim = limits_[j];
      const double desired = command_[j];
      const double step = lim.velocity * period_s_;
      double limited = std::clamp(desired, last_command_[j] - step, last_command_[j] + step);
      if (limited != desired) {
        ++report_.velocity_limited_commands;
        if (!velocity_limited_[j]) {
          velocity_limited_[j] = true;
          add_event(EventKind::kVelocityLimited,
                    "joint '" + hw_.joint_names()[j] + "': trajectory faster than its velocity limit " +
                        format_rad(lim.velocity) + "; commands limited to one step per period");
        }
      }
      const double clamped = lim.clamp(limited);
      if (clamped != limited || lim.clamp(desired) != desired) {
        if (lim.clamp(desired) != desired) ++report_.position_limited_commands;
        if (!position_limited_[j] && lim.clamp(desired) != desired) {
          position_limited_[j] = true;
          add_event(EventKind::kPositionLimited,
                    "joint '" + hw_.joint_names()[j] + "': trajectory asks " + format_rad(desired) +
                        ", outside its limits [" + format_rad(lim.lower) + ", " +
                        format_rad(lim.upper) + "]; commands clamped");
        }
      }
      command_[j] = clamped;
      if (clamped != lim.clamp(desired)) reached = false;
    }
    return reached;
  }

  // Braking after a stop request: each joint's command velocity shrinks by at most its
  // acceleration limit x T per cycle (to zero at once where it has no finite one), the command
  // stays within the position limits. Returns whether every joint has come to rest.
  bool brake_command() {
    bool at_rest = true;
    for (std::size_t j = 0; j < n_; ++j) {
      const JointLimits& lim = limits_[j];
      const double v = command_velocity_[j];
      const double dv = std::isfinite(lim.acceleration) ? lim.acceleration * period_s_ : std::abs(v);
      const double speed = std::max(std::abs(v) - dv, 0.0);
      const double next = lim.clamp(last_command_[j] + std::copysign(speed, v) * period_s_);
      command_[j] = next;
      if (next != last_command_[j]) at_rest = false;
    }
    return at_rest;
  }

  void torque_off() {
    const HardwareResult r = hw_.deactivate();
    release_enable();
    add_event(EventKind::kStopped, r ? std::string("hardware deactivated (torque off)")
                                     : "deactivation reported a failure: " + r.message);
  }

  // The stop of a fault: hold or torque off per config (a bus fault always deactivates).
  void stop(ExecutionOutcome outcome, EventKind kind, const std::string& message, bool measured) {
    report_.outcome = outcome;
    report_.message = message;
    add_event(kind, message);
    if (outcome != ExecutionOutcome::kBusFault && config_.stop_mode == StopMode::kHold && measured) {
      // Hold where the joints are, within limits and one step from the last command.
      for (std::size_t j = 0; j < n_; ++j) {
        const double step = limits_[j].velocity * period_s_;
        command_[j] = limits_[j].clamp(std::clamp(measured_.positions[j], last_command_[j] - step,
                                                  last_command_[j] + step));
      }
      const HardwareResult r = with_retries("write", [&] { return hw_.write(command_); });
      if (r) {
        last_command_ = command_;
        add_event(EventKind::kStopped, "holding the measured position");
        log_row();
        return;
      }
      add_event(EventKind::kBusFault, "hold command failed, deactivating: " + r.message);
    }
    torque_off();
    if (measured) log_row();
  }

  // One control cycle; true when the run is over.
  bool cycle() {
    if (const HardwareResult r = with_retries("read", [&] { return hw_.read(measured_); }); !r) {
      stop(ExecutionOutcome::kBusFault, EventKind::kBusFault, "read failed: " + r.message, false);
      return true;
    }
    if (estop_pressed()) {
      stop(ExecutionOutcome::kEstop, EventKind::kEstop, estop_message_, true);
      return true;
    }
    for (std::size_t j = 0; j < n_; ++j) {
      const double error = std::abs(measured_.positions[j] - last_command_[j]);
      report_.max_tracking_error = std::max(report_.max_tracking_error, error);
      if (error > config_.tracking_tolerance) {
        stop(ExecutionOutcome::kTrackingError, EventKind::kTrackingError,
             "tracking error: joint '" + hw_.joint_names()[j] + "' measured " +
                 format_rad(measured_.positions[j]) + ", commanded " + format_rad(last_command_[j]) +
                 " (error " + format_rad(error) + " > tolerance " +
                 format_rad(config_.tracking_tolerance) + ")",
             true);
        return true;
      }
    }
    if (!braking_ && stop_requested()) {
      braking_ = true;
      add_event(EventKind::kStopped, "stop requested: braking at the acceleration limits");
    }
    bool reached = false;
    bool at_rest = false;
    if (braking_) {
      at_rest = brake_command();
    } else {
      desired_positions();
      reached = limit_command();
    }
    if (const HardwareResult r = with_retries("write", [&] { return hw_.write(command_); }); !r) {
      stop(ExecutionOutcome::kBusFault, EventKind::kBusFault, "write failed: " + r.message, true);
      return true;
    }
    for (std::size_t j = 0; j < n_; ++j) command_velocity_[j] = (command_[j] - last_command_[j]) / period_s_;
    last_command_ = command_;
    if (braking_) {
      if (at_rest) {
        report_.outcome = ExecutionOutcome::kStopRequested;
        report_.message = "stopped on request at t=" + format_rad(time_s_) + " s of " +
                          format_rad(trajectory_.duration_s()) + " s, braked within limits";
        add_event(EventKind::kStopped, report_.message);
        if (config_.stop_mode == StopMode::kTorqueOff) torque_off();
      }
      log_row();
      return at_rest;
    }
    const bool done = reached && time_s_ >= trajectory_.duration_s();
    if (done) {
      report_.message = "completed " + format_rad(trajectory_.duration_s()) + " s in " +
                        std::to_string(cycle_ + 1) + " cycles";
      add_event(EventKind::kCompleted, report_.message);
      if (config_.stop_mode == StopMode::kTorqueOff) torque_off();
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
  std::size_t n_;
  double period_s_;

  ExecutionReport report_;
  JointState measured_;
  std::vector<double> command_;
  std::vector<double> last_command_;  // the command in force: within limits at all times
  std::vector<double> command_velocity_;  // (last command - the one before) / T
  bool braking_ = false;                  // a stop was requested: bringing every joint to rest
  std::vector<double> start_position_;
  std::vector<bool> velocity_limited_;
  std::vector<bool> position_limited_;
  std::size_t segment_ = 0;
  long cycle_ = 0;
  double time_s_ = 0.0;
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
    case EventKind::kVelocityLimited: return "velocity_limited";
    case EventKind::kPositionLimited: return "position_limited";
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
  if (!(rate_hz > 0.0 && rate_hz <= 10000.0)) throw InputError(where, "rate_hz must be in (0, 10000]");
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
    : hardware_(hardware), limits_(std::move(limits)), config_(config), clock_(clock),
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
  }
}

TrajectoryExecutor::Plan TrajectoryExecutor::plan(const JointTrajectory& trajectory) const {
  trajectory.validate("trajectory");
  Plan plan{std::vector<int>(hardware_.joint_count(), -1), limits_};
  const auto& names = hardware_.joint_names();
  for (int c = 0; c < trajectory.joint_count(); ++c) {
    const std::string& name = trajectory.joint_names[static_cast<std::size_t>(c)];
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError("trajectory", "joint '" + name + "' is not a joint of the hardware (" +
                                         known + ")");
    }
    plan.columns[static_cast<std::size_t>(it - names.begin())] = c;
  }
  // Limits the trajectory was made under tighten the hardware's (never loosen them).
  for (std::size_t j = 0; j < plan.limits.size() && !trajectory.limits.empty(); ++j) {
    if (plan.columns[j] < 0) continue;
    const JointLimits& t = trajectory.limits[static_cast<std::size_t>(plan.columns[j])];
    JointLimits& l = plan.limits[j];
    l.lower = std::max(l.lower, t.lower);
    l.upper = std::min(l.upper, t.upper);
    l.velocity = std::min(l.velocity, t.velocity);
    l.acceleration = std::min(l.acceleration, t.acceleration);
    if (l.lower > l.upper) {
      throw InputError("trajectory", "joint '" + names[j] + "': its limits do not overlap the hardware's");
    }
  }
  return plan;
}

void TrajectoryExecutor::check_fits(const JointTrajectory& trajectory) const { plan(trajectory); }

ExecutionReport TrajectoryExecutor::run(const JointTrajectory& trajectory,
                                        const std::atomic<bool>* stop_request) {
  static_assert(std::atomic<bool>::is_always_lock_free, "stop requests are set by signal handlers");
  Plan p = plan(trajectory);
  Execution execution(hardware_, p.limits, config_, clock_, safety_, trajectory, std::move(p.columns),
                      stop_request);
  return execution.run();
}

void write_execution_log(const ExecutionReport& report, const std::string& backend,
                         const std::filesystem::path& path, Overwrite overwrite) {
  const ExecutionLog& log = report.log;
  std::vector<std::string> columns = {"time_s", "event"};
  for (const auto& name : log.joint_names) columns.push_back("cmd_" + name);
  for (const auto& name : log.joint_names) columns.push_back("meas_" + name);
  std::vector<std::string> comments = {
      "jl2p execution log v1; units: time_s seconds, cmd_*/meas_* radians (metres for prismatic)",
      "backend: " + backend + "; outcome: " + to_string(report.outcome) + "; cycles: " +
          std::to_string(report.cycles) + "; deadline_misses: " + std::to_string(report.deadline_misses),
      "result: " + report.message,
      "event codes: 0 none, 1 start, 2 velocity_limited, 3 position_limited, 4 retry, "
      "5 deadline_miss, 6 completed, 7 stopped, 8 refused, 9 estop, 10 tracking_error, 11 bus_fault"};
  for (const ExecutionEvent& e : report.events) {
    comments.push_back("event: cycle " + std::to_string(e.cycle) + " t=" + format_number(e.time_s) +
                       " s " + to_string(e.kind) + ": " + e.message);
  }
  const std::size_t n = log.joint_names.size();
  write_file_atomically(path, overwrite, [&](std::ostream& out) {
    CsvWriter csv(out, columns, comments);
    std::vector<double> row(columns.size());
    for (std::size_t r = 0; r < log.rows(); ++r) {
      row[0] = log.times_s[r];
      row[1] = log.events[r];
      for (std::size_t j = 0; j < n; ++j) {
        row[2 + j] = log.commanded[r * n + j];
        row[2 + n + j] = log.measured[r * n + j];
      }
      csv.row(row);
    }
  });
}

}  // namespace jl2p::hw
