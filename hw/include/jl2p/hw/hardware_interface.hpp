// The lifecycle every hardware backend implements (after ros2_control's SystemInterface).
//
// A backend knows nothing of trajectories or safety policy: the TrajectoryExecutor owns the
// control loop and acts on the results returned here (a failed result never throws).
// Units: radians (revolute) or metres (prismatic), per second for velocities.
//
// The public calls are non-virtual: they enforce the state machine once for every backend
//   unconfigured --configure--> inactive --activate--> active --deactivate--> inactive
// and a backend only implements the on_* steps. A call in the wrong state fails with a message
// and never reaches the backend, so a backend's on_write only ever runs while active.
#pragma once

#include <string>
#include <vector>

namespace jl2p::hw {

// The outcome of one lifecycle call: ok, or a message naming the joint/servo/bus at fault.
struct HardwareResult {
  bool ok = true;
  std::string message;

  static HardwareResult success() { return {}; }
  static HardwareResult failure(std::string why) { return {false, std::move(why)}; }
  explicit operator bool() const { return ok; }
};

enum class LifecycleState { kUnconfigured, kInactive, kActive };
const char* to_string(LifecycleState state);

// What read() reports for each joint, in the order of joint_names().
struct JointState {
  std::vector<double> positions;
  std::vector<double> velocities;  // empty where the hardware does not report them
};

class HardwareInterface {
 public:
  explicit HardwareInterface(std::vector<std::string> joint_names);
  virtual ~HardwareInterface() = default;
  HardwareInterface(const HardwareInterface&) = delete;
  HardwareInterface& operator=(const HardwareInterface&) = delete;

  const std::vector<std::string>& joint_names() const { return joint_names_; }
  std::size_t joint_count() const { return joint_names_.size(); }
  LifecycleState state() const { return state_; }
  // A short name of the backend for messages ("sim", "dynamixel /dev/ttyUSB0").
  virtual std::string describe() const = 0;

  // Opens the bus and checks that every configured servo answers. Unconfigured -> inactive.
  HardwareResult configure();
  // Enables the drives (torque on). Inactive -> active.
  HardwareResult activate();
  // Positions (and velocities where available) of every joint; active or inactive.
  HardwareResult read(JointState& state);
  // Position commands, one per joint, already within limits (the executor guarantees it).
  // Only while active.
  HardwareResult write(const std::vector<double>& positions);
  // Torque off (or hold, where the backend is configured so). Active -> inactive, even when
  // the backend reports a failure (the executor must never believe a faulty bus is active).
  HardwareResult deactivate();

  // What the backend recovered from by itself since the last call (a reconnect, a stale reply
  // flushed), one line each, for the execution log. Decorators forward their inner backend's.
  virtual std::vector<std::string> take_notices();

  // How many attempts one failed read() or write() made on the bus (a backend that retries
  // by itself, as Modbus does, makes several): the executor counts them against its own
  // max_attempts, so that the two retry loops share one budget instead of multiplying.
  virtual int attempts_per_call() const { return 1; }

 protected:
  // Records a recovery for take_notices().
  void notice(std::string what) { notices_.push_back(std::move(what)); }

  virtual HardwareResult on_configure() = 0;
  virtual HardwareResult on_activate() = 0;
  // `state` arrives sized to the joint count (positions; velocities empty).
  virtual HardwareResult on_read(JointState& state) = 0;
  virtual HardwareResult on_write(const std::vector<double>& positions) = 0;
  virtual HardwareResult on_deactivate() = 0;

 private:
  HardwareResult wrong_state(const char* call, const char* needed) const;

  std::vector<std::string> joint_names_;
  LifecycleState state_ = LifecycleState::kUnconfigured;
  std::vector<std::string> notices_;
};

}  // namespace jl2p::hw
