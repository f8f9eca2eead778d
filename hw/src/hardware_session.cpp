#include "jl2p/hw/hardware_session.hpp"

#include <memory>

namespace jl2p::hw {

HardwareCheck check_hardware(const HardwareConfig& config, bool dry_run) {
  ManualClock clock;  // nothing here waits
  const auto hardware = make_hardware(config, clock, dry_run);
  HardwareCheck check;
  check.backend = hardware->describe();
  if (HardwareResult r = hardware->configure(); !r) {
    check.message = r.message;
    return check;
  }
  JointState state;
  if (HardwareResult r = hardware->read(state); !r) {
    check.message = r.message;
    return check;
  }
  check.ok = true;
  for (std::size_t j = 0; j < hardware->joint_count(); ++j) {
    JointReading reading;
    reading.name = hardware->joint_names()[j];
    reading.position = state.positions[j];
    if (!state.velocities.empty()) reading.velocity = state.velocities[j];
    reading.limits = config.limits[j];
    reading.within_limits = reading.limits.contains(reading.position);
    if (!reading.within_limits && check.ok) {
      check.ok = false;
      check.message = check.backend + ": joint '" + reading.name +
                      "' is outside its limits: nothing would move";
    }
    check.joints.push_back(reading);
  }
  return check;
}

SessionReport play_trajectory(const HardwareConfig& config, const JointTrajectory& trajectory,
                              bool dry_run, const std::atomic<bool>* stop_request,
                              ExecutionLogSink* log) {
  std::unique_ptr<Clock> clock;
  if (dry_run) {
    clock = std::make_unique<ManualClock>();
  } else {
    clock = std::make_unique<SteadyClock>();
  }
  const auto hardware = make_hardware(config, *clock, dry_run);
  // A trajectory that does not fit is an InputError before the bus or the GPIO lines open.
  TrajectoryExecutor(*hardware, config.limits, config.executor, *clock).check_fits(trajectory);
  const auto safety = make_safety_io(config, dry_run);
  TrajectoryExecutor executor(*hardware, config.limits, config.executor, *clock, safety.get());
  SessionReport report;
  report.backend = hardware->describe();
  if (HardwareResult r = hardware->configure(); !r) {
    report.execution.outcome = ExecutionOutcome::kRefused;
    report.execution.message = "could not configure: " + r.message;
    report.execution.log.joint_names = hardware->joint_names();
    report.execution.final_state = hardware->state();
    return report;
  }
  report.execution = executor.run(trajectory, stop_request, log);
  return report;
}

}  // namespace jl2p::hw
