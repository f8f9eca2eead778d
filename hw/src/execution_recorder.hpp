// What one execution leaves, recorded as its loop goes: the ExecutionReport's events, log rows,
// per-joint command peaks and tracking errors. Events and rows also go to a sink where there is
// one (the in-memory log then stays empty, so a long run holds no rows). Private to jl2p_hw.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "jl2p/hw/hardware_interface.hpp"
#include "jl2p/hw/trajectory_executor.hpp"
#include "jl2p/trajectory/joint_limits.hpp"

namespace jl2p::hw {

class ExecutionRecorder {
 public:
  // `expected_cycles`: room made for the in-memory log up front, so the loop does not allocate.
  ExecutionRecorder(const HardwareInterface& hardware, const std::vector<JointLimits>& limits,
                    ExecutionLogSink* sink, double expected_cycles);

  ExecutionReport& report() { return report_; }
  // The sink's header (the hardware and its joints, the control rate), before anything moves.
  void begin_log(const HardwareInterface& hardware, double rate_hz);
  // What follows belongs to control cycle `cycle` at `time_s` (s from the start); its log row
  // carries the weightiest of its events.
  void begin_cycle(long cycle, double time_s);
  void event(EventKind kind, std::string message);
  // The cycle's row: the command in force and the positions measured (per hardware joint).
  void row(const std::vector<double>& command, const std::vector<double>& measured);
  // The peaks of `command`, written `period_s` after `last_command`, whose velocity was
  // `command_velocity` (then set to this command's, rad/s).
  void peaks(const std::vector<double>& command, const std::vector<double>& last_command,
             std::vector<double>& command_velocity, double period_s);
  // The largest |measured - commanded| so far, per joint and overall.
  void tracking(const std::vector<double>& measured, const std::vector<double>& commanded);
  // The report, with the state the hardware was left in and the last command in force.
  ExecutionReport finish(LifecycleState final_state, const std::vector<double>& last_command);

 private:
  ExecutionReport report_;
  ExecutionLogSink* sink_;  // may be null: the log stays in memory
  long cycle_ = 0;
  double time_s_ = 0.0;
  EventKind row_event_ = EventKind::kNone;
};

}  // namespace jl2p::hw
