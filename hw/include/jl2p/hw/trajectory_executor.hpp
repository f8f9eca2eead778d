// The control loop and the last safety gate between a trajectory and the servos.
//
// Every control period T = 1 / rate_hz, cycle k (trajectory time t = k T):
//   1. read the joints (a failure is retried, at most max_attempts times within
//      fault_deadline_s);
//   2. read the e-stop line (a line that cannot be read counts as pressed); compare each
//      measured position with the command in force (tracking tolerance);
//   3. target = the trajectory at t (jl2p/trajectory/sampler.hpp: a cubic Hermite spline,
//   continuous in
//      velocity), clamped to [lower, upper]; command = track_step() towards it (limit_bounds.hpp):
//      the target itself when one step within the limits reaches it, else the nearest
//      position within the velocity and acceleration limits that can still brake before the
//      position limits. The first command starts at rest from the position measured after
//      the drives were enabled, which must be within limits (else nothing moves), or, on
//      hardware still holding the previous run's end, from that run's last command. Hence by
//      construction every command
//      written is within the position limits, and its finite-difference velocity
//      (q_k - q_{k-1}) / T and acceleration are within the joint's limits;
//   4. write (retried like the read);
//   5. log commanded and measured positions.
// Before anything moves, a trajectory that could not be followed exactly (sampled at the
// control rate from its first point at rest to its last at rest, some velocity, acceleration
// or position is beyond the limits) is an InputError naming the first joint, time and figure,
// and a trajectory whose first point is farther from the measured position than the tracking
// tolerance is refused, unless ExecutorConfig::allow_limiting: then the limiter slows it
// within the limits and the report counts every limited command.
// An e-stop or a tracking error stops motion in the same cycle: per ExecutorConfig::stop_mode,
// hold (every joint brakes to rest at its acceleration limit, then holds: a controlled stop,
// IEC 60204-1 category 2; a joint that falls more than twice the tolerance behind its braking
// commands ends it with torque off) or torque off (release the enable line, then deactivate,
// at once: category 0); the stop mode also applies at the end of a completed trajectory. A
// read/write failure that outlives its retries deactivates the hardware, and so does anything
// thrown while the drives are on. A late cycle is not caught up: the trajectory's time waits,
// so the commands never move faster in real time than the limits allow.
//
// A stop request (run()'s `stop_request`, set from another thread or a signal handler) ends a
// run early and safely: from the next cycle on every joint brakes to rest at its acceleration
// limit, and then the robot holds (or torque off, per stop_mode); outcome kStopRequested. A run
// may start on hardware that is still active (holding the end of the previous run): it
// continues from the command the servos hold, without toggling the torque.
//
// Joints of the hardware that the trajectory does not name hold their start position. Limits
// a trajectory carries (JointTrajectory::limits) tighten the hardware's, never loosen them.
// Units: radians (or metres), seconds.
#pragma once

#include <atomic>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "jl2p/hw/clock.hpp"
#include "jl2p/hw/hardware_interface.hpp"
#include "jl2p/hw/safety_io.hpp"
#include "jl2p/trajectory/joint_limits.hpp"
#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p::hw {

enum class StopMode { kHold, kTorqueOff };
const char* to_string(StopMode mode);

struct ExecutorConfig {
  static constexpr double kMinRateHz = 10.0;
  static constexpr double kMaxRateHz = 2000.0;
  double rate_hz = 200.0;           // control rate, [kMinRateHz, kMaxRateHz]
  double tracking_tolerance = 0.2;  // rad: |measured - command in force| beyond this stops
  StopMode stop_mode = StopMode::kHold;
  double fault_deadline_s = 0.02;  // a failing read/write is retried for at most this long
  int max_attempts = 3;  // ... and at most this many bus attempts in all (>= 1), the backend's
                         // own retries included (HardwareInterface::attempts_per_call)
  // Play a trajectory the limits cannot follow (or one starting away from the robot), slowed
  // within the limits, instead of refusing it.
  bool allow_limiting = false;

  // InputError naming `where` unless every field is in range.
  void validate(const std::string& where) const;
};

enum class ExecutionOutcome {
  kCompleted,      // the whole trajectory was played
  kRefused,        // nothing moved: e-stop pressed or a joint outside its limits at start
  kEstop,          // stopped by the e-stop
  kTrackingError,  // stopped: a joint strayed from its command by more than the tolerance
  kBusFault,       // stopped: a read/write kept failing; the hardware was deactivated
  kStopRequested,  // stopped early on request (Ctrl-C, a new command), braking within limits
};
const char* to_string(ExecutionOutcome outcome);

// Ordered by severity: the log's event column holds the most severe event of each cycle.
enum class EventKind {
  kNone = 0,
  kStart = 1,
  kMotionLimited = 2,    // first time a joint's command was held back by its velocity or
                         // acceleration limit
  kPositionClamped = 3,  // first time a joint's trajectory position was outside its limits
  kRetry = 4,            // a read or write failed and was retried
  kDeadlineMiss = 5,     // a cycle's work ended after its period (first ones only)
  kCompleted = 6,
  kStopped = 7,  // how motion was stopped (hold / torque off) after a fault
  kRefused = 8,
  kEstop = 9,
  kTrackingError = 10,
  kBusFault = 11,
};
const char* to_string(EventKind kind);

struct ExecutionEvent {
  long cycle = 0;
  double time_s = 0.0;  // trajectory time of the cycle
  EventKind kind = EventKind::kNone;
  std::string message;
};

// Per hardware joint: what the commands that reached it did, against its limits.
struct JointPeaks {
  std::string name;
  JointLimits limits;                  // enforced: the hardware's, tightened by the trajectory's
  double max_velocity = 0.0;           // max |q_k - q_{k-1}| / T over the commands written
  double max_acceleration = 0.0;       // max |v_k - v_{k-1}| / T (from rest at the start)
  double max_tracking_error = 0.0;     // max |measured - command in force|
  long limited_commands = 0;           // commands the velocity/acceleration limits held back
  long position_clamped_commands = 0;  // commands whose trajectory position was out of limits

  // Peaks within the limits, up to the rounding of the finite differences (1e-9 relative).
  bool within_limits() const {
    return max_velocity <= limits.velocity * (1.0 + 1e-9) &&
           max_acceleration <= limits.acceleration * (1.0 + 1e-9);
  }
};

// One row per cycle in which the joints were read. Kept in memory only without a log sink,
// and then only the first kMaxRows rows (bounded memory on long runs; `dropped_rows` more).
struct ExecutionLog {
  static constexpr std::size_t kMaxRows = 1 << 16;  // 5.5 min at 200 Hz
  std::vector<std::string> joint_names;             // hardware order
  std::vector<double> times_s;
  std::vector<int> events;        // EventKind of the row
  std::vector<double> commanded;  // rows x joints, row-major: the command written
  std::vector<double> measured;   // rows x joints, row-major
  long dropped_rows = 0;
  std::size_t rows() const { return times_s.size(); }
  // Adds a row, or counts it in dropped_rows once kMaxRows are kept.
  void append(double time_s, EventKind event, const std::vector<double>& commanded_row,
              const std::vector<double>& measured_row);
};

struct ExecutionReport {
  ExecutionOutcome outcome = ExecutionOutcome::kCompleted;
  std::string message;  // one line: what happened, naming the joint or bus at fault
  long cycles = 0;
  long log_rows = 0;         // rows logged (to the sink, or in memory)
  double last_time_s = 0.0;  // trajectory time of the last cycle
  long deadline_misses = 0;
  double max_tracking_error = 0.0;  // rad, over all joints and cycles
  double max_cycle_work_s = 0.0;    // longest time from a cycle's start to the end of its work
  double elapsed_s = 0.0;           // clock time from the first cycle to the end of the last
  // Cycles per second actually achieved (cycles / elapsed_s; the rate when under one cycle).
  double achieved_rate_hz() const {
    return elapsed_s > 0.0 ? static_cast<double>(cycles) / elapsed_s : 0.0;
  }
  long limited_commands = 0;           // held back by velocity/acceleration limits, all joints
  long position_clamped_commands = 0;  // trajectory position outside the limits, all joints
  std::vector<JointPeaks> joints;      // hardware order
  LifecycleState final_state = LifecycleState::kInactive;
  // Set when a torque-off of this run was not confirmed by the backend (the disable sequence
  // or torque-off write failed): the drives may still be enabled whatever final_state says.
  std::string deactivation_failure;
  std::vector<double> start_positions;  // where the first command starts from (hardware order)
  std::vector<double> last_command;     // the last command in force (hardware order)
  static constexpr std::size_t kMaxEvents = 1000;
  std::vector<ExecutionEvent> events;  // the first kMaxEvents (a log sink gets every one)
  long dropped_events = 0;
  ExecutionLog log;

  bool completed() const { return outcome == ExecutionOutcome::kCompleted; }
  bool within_limits() const;  // every joint's peaks within its limits
};

// A table, one row per joint: peak velocity and acceleration against the limits (and the share
// of the velocity limit used), tracking error, limited and position-clamped commands.
void print_joint_peaks(std::ostream& out, const std::vector<JointPeaks>& joints);

// Where the execution log goes as the run goes (execution_log.hpp writes it to a file). The
// executor calls begin() before anything moves (it may throw: then nothing moves), then row()
// and event() from the control loop, which must not throw (a sink remembers a failure and
// reports it when the caller finishes it, after the run).
class ExecutionLogSink {
 public:
  virtual ~ExecutionLogSink() = default;
  virtual void begin(const std::string& backend, const std::vector<std::string>& joint_names,
                     double rate_hz) = 0;
  virtual void row(double time_s, EventKind event, const std::vector<double>& commanded,
                   const std::vector<double>& measured) = 0;
  virtual void event(const ExecutionEvent& event) = 0;
};

class TrajectoryExecutor {
 public:
  // `limits` are per hardware joint; every one needs finite lower <= upper and finite velocity
  // and acceleration limits > 0 (InputError otherwise). `safety` may be null (no enable/e-stop
  // lines).
  TrajectoryExecutor(HardwareInterface& hardware, std::vector<JointLimits> limits,
                     ExecutorConfig config, Clock& clock, SafetyIo* safety = nullptr);

  // Plays `trajectory` on hardware that is configured (inactive, or active from a previous
  // run), and reports how it went. A trajectory that does not fit the hardware (invalid, or
  // naming an unknown joint) is an InputError thrown before anything moves; hardware faults are
  // reported, never thrown. `stop_request` (may be null) is polled once per cycle; when it is
  // true the run brakes to a stop (see above), and when it is true at start nothing moves.
  // Rows and events go to `log` (may be null) as the run goes, instead of report.log.
  ExecutionReport run(const JointTrajectory& trajectory,
                      const std::atomic<bool>* stop_request = nullptr,
                      ExecutionLogSink* log = nullptr);
  // The InputError run() would throw for `trajectory` (it does not fit the hardware, or,
  // unless allow_limiting, it cannot be followed within the limits), without touching the
  // hardware.
  void check_fits(const JointTrajectory& trajectory) const;

 private:
  // How a trajectory fits the hardware: its columns and the limits enforced.
  struct TrajectoryFit {
    std::vector<int> columns;         // trajectory column of each hardware joint, or -1
    std::vector<JointLimits> limits;  // the hardware's, tightened by the trajectory's
  };
  TrajectoryFit fit(const JointTrajectory& trajectory) const;

  HardwareInterface& hardware_;
  std::vector<JointLimits> limits_;
  ExecutorConfig config_;
  Clock& clock_;
  SafetyIo* safety_;
  // The last command of the previous run while the hardware still holds it (empty when the
  // torque went off): the next run starts from it.
  std::vector<double> held_command_;
};

}  // namespace jl2p::hw
