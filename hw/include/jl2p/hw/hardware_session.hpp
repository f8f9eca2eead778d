// The hardware of a session, and what the `jl2p hw` commands do as library calls: check a
// hardware config against the real bus (open, configure, read every joint) and play a
// trajectory on it, or on the sim in a dry run (faster than real time, deterministic).
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/hw/trajectory_executor.hpp"
#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p::hw {

class SharedHardware;  // hw/src/shared_hardware.hpp: the backend behind a lock

// Everything that moves a robot, assembled in one place for `jl2p hw run`, `jl2p run` and the
// ROS node: the clock (a manual one in a dry run), the backend (always the sim in a dry run)
// behind a lock shared with joint-state readers, the GPIO enable/e-stop lines and the
// trajectory executor. One policy for every failure:
//   - a config the executor cannot run is an InputError when the session is built, before
//     anything opens; a trajectory that does not fit is an InputError (check_fits) before it
//     moves anything (`jl2p hw run` checks it before the bus or the GPIO lines open);
//   - hardware that cannot be opened or configured is a RuntimeError naming the backend
//     (open), before anything is enabled;
//   - a fault while moving (e-stop, tracking error, a bus that stops answering) is the
//     ExecutionReport's outcome, after the stop sequence of the config's stop_mode.
// When the session ends (close, or the destructor) the enable line is released and the drives
// are deactivated (torque off).
class HardwareSession {
 public:
  // Builds the backend and checks the executor settings and limits of `config` (InputError);
  // opens nothing.
  HardwareSession(HardwareConfig config, bool dry_run);
  ~HardwareSession();
  HardwareSession(const HardwareSession&) = delete;
  HardwareSession& operator=(const HardwareSession&) = delete;

  // InputError naming `trajectory`'s problem (a joint the hardware lacks, a limit it breaks).
  void check_fits(const JointTrajectory& trajectory) const;
  // Opens the GPIO lines and configures the backend (nothing is enabled, nothing moves);
  // RuntimeError naming the backend when either fails. Once: later calls do nothing.
  void open();
  // Ends the session: enable line released, drives off. Nothing moves after it. A failure is
  // the backend's deactivation that was not confirmed: the drives may still be enabled.
  HardwareResult close();

  // Plays `trajectory` (open() first); `stop` (may be null) brakes it to a stop within the
  // limits; `log` (may be null) receives the execution log as the run goes.
  ExecutionReport execute(const JointTrajectory& trajectory,
                          const std::atomic<bool>* stop = nullptr, ExecutionLogSink* log = nullptr);
  // The joint state now (open() first); RuntimeError when the read fails. Safe to call from
  // another thread while execute() runs: it then returns the executor's latest read.
  JointState read_joints();

  const HardwareConfig& config() const { return config_; }
  bool dry_run() const { return dry_run_; }
  std::string backend() const;  // "sim", "dynamixel /dev/ttyUSB0"
  LifecycleState state() const;

 private:
  HardwareConfig config_;
  bool dry_run_;
  std::unique_ptr<Clock> clock_;
  std::unique_ptr<HardwareInterface> backend_;
  std::unique_ptr<SharedHardware> hardware_;      // backend_ behind a lock, with its last read
  std::unique_ptr<SafetyIo> safety_;              // after open(), where the config has GPIO lines
  std::unique_ptr<TrajectoryExecutor> executor_;  // after open(), until close()
  bool closed_ = false;
};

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
  ExecutionReport execution;  // deactivation_failure includes the session's end
  LifecycleState state_before_close = LifecycleState::kInactive;  // active: it held, then off
};

// A HardwareSession's check_fits, open and execute of `trajectory`, under the config's executor
// settings (the failures as HardwareSession says). `stop_request` (may be null): when it turns
// true the motion brakes to a stop within the limits (outcome kStopRequested). `log` (may be
// null) receives the execution log as the run goes.
SessionReport play_trajectory(const HardwareConfig& config, const JointTrajectory& trajectory,
                              bool dry_run, const std::atomic<bool>* stop_request = nullptr,
                              ExecutionLogSink* log = nullptr);

}  // namespace jl2p::hw
