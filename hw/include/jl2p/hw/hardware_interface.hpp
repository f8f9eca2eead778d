// The lifecycle every hardware backend implements (after ros2_control's SystemInterface).
//
// A backend knows nothing of trajectories or safety policy: the TrajectoryExecutor owns the
// control loop, and acts on the results returned here (a failed result never throws).
// Units: radians (revolute) or metres (prismatic), per second for velocities.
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

enum class LifecycleState { kUnconfigured, kInactive, kActive, kFailed };
const char* to_string(LifecycleState state);

// What read() reports for each joint, in the order of joint_names().
struct JointState {
  std::vector<double> positions;
  std::vector<double> velocities;  // empty where the hardware does not report them
};

class HardwareInterface {
 public:
  virtual ~HardwareInterface() = default;

  virtual const std::vector<std::string>& joint_names() const = 0;
  // Opens the bus and checks that every configured servo answers. Unconfigured -> inactive.
  virtual HardwareResult configure() = 0;
  // Enables the drives (torque on). Inactive -> active.
  virtual HardwareResult activate() = 0;
  virtual HardwareResult read(JointState& state) = 0;
  // Position commands, one per joint, already within limits (the executor guarantees it).
  virtual HardwareResult write(const std::vector<double>& positions) = 0;
  // Torque off or hold, per the backend's configuration. Active -> inactive.
  virtual HardwareResult deactivate() = 0;
  virtual LifecycleState state() const = 0;
};

}  // namespace jl2p::hw
