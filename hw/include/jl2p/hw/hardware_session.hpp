// What the `jl2p hw` commands do, as library calls: check a hardware config against the real
// bus (open, configure, read every joint) and play a trajectory on it, or on the sim in a
// dry run (faster than real time, deterministic).
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/hw/trajectory_executor.hpp"
#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p::hw {

struct JointReading {
  std::string name;
  double position = 0.0;           // rad (m)
  std::optional<double> velocity;  // rad/s, where the hardware reports it
  JointLimits limits;
  bool within_limits = false;
};

struct HardwareCheck {
  std::string backend;  // HardwareInterface::describe()
  bool ok = false;      // configured, read, and every joint within its limits
  std::string message;  // why not, when !ok: one line naming the backend and the joint or servo
  std::vector<JointReading> joints;
};

// Configures the backend (nothing is enabled, nothing moves) and reads every joint once.
HardwareCheck check_hardware(const HardwareConfig& config, bool dry_run);

struct SessionReport {
  std::string backend;
  ExecutionReport execution;
};

// Configures the backend (and the GPIO lines of the config) and plays `trajectory` under the
// config's executor settings. A backend that cannot be configured gives outcome kRefused.
// InputError if the trajectory does not fit the hardware; RuntimeError if GPIO lines are
// configured but cannot be opened. `stop_request` (may be null) is the executor's: when it
// turns true the motion brakes to a stop within the limits (outcome kStopRequested).
// `log` (may be null) receives the execution log as the run goes.
SessionReport play_trajectory(const HardwareConfig& config, const JointTrajectory& trajectory,
                              bool dry_run, const std::atomic<bool>* stop_request = nullptr,
                              ExecutionLogSink* log = nullptr);

}  // namespace jl2p::hw
