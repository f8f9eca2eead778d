#include "jl2p/hw/trajectory_executor.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "execution.hpp"
#include "jl2p/trajectory/limit_bounds.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p::hw {
namespace {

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
