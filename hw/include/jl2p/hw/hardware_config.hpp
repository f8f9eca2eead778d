// The hardware configuration file (config/hardware/*.yaml): which backend drives which joints,
// with what limits, and how the executor runs the loop. Format and units in docs/hardware.md:
//
//   backend: sim                 # sim | dynamixel | feetech | modbus (jl2p/hw/backend.hpp)
//   executor: {rate_hz: 200, tracking_tolerance: 0.2, stop_mode: hold, allow_limiting: false}
//   sim: {seed: 1, noise_stddev: 0.0, latency_s: 0.0, faults: {...}}
//   gpio: {chip: gpiochip0, enable: {offset: 17}, estop: {offset: 27, active_low: true}}
//   dynamixel: {device: /dev/ttyUSB0, baud: 1000000}      # or feetech: {..., series: sts}
//   modbus: {transport: tcp, host: 192.168.0.10, port: 502}  # or rtu: device, baud, ...
//   joints:
//     - name: shoulder_pitch     # must be a joint of the robot
//       limits: {lower: -1.5, upper: 1.5, velocity: 2.0, acceleration: 10}  # rad, /s, /s^2
//       sim: {time_constant_s: 0.03}
//       id: 1                    # bus servos: id, counts_per_revolution, zero_offset, ...
//       slave: 1                 # modbus: slave, goal, present, scale, offset, direction
//
// Every joint ends up with finite position, velocity and acceleration limits: the tighter of
// the file's and the robot model's. Every error names file:line:col and the key.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "jl2p/hw/clock.hpp"
#include "jl2p/hw/gpio_safety_io.hpp"
#include "jl2p/hw/hardware_interface.hpp"
#include "jl2p/hw/safety_io.hpp"
#include "jl2p/hw/sim_config.hpp"
#include "jl2p/hw/trajectory_executor.hpp"
#include "jl2p/trajectory/joint_limits.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::hw {

class BackendSettings;  // jl2p/hw/backend.hpp: what the backend read from its section

struct HardwareConfig {
  std::string source;   // file name, for messages
  std::string backend;  // the backend type's name (jl2p/hw/backend.hpp): "sim", "modbus", ...
  std::vector<std::string> joint_names;
  std::vector<JointLimits> limits;  // per joint: finite lower <= upper, velocity, acceleration > 0
  ExecutorConfig executor;
  SimConfig sim;  // always filled: dry runs use it whatever the backend
  std::shared_ptr<const BackendSettings>
      settings;  // the backend's own part; never null once loaded
  std::optional<GpioConfig> gpio;
};

// The config's joints with their limits (the tighter of the file's and the robot's), named as
// the robot's joints: what retargeting plans within (jl2p/retarget/mapping.hpp
// with_tighter_limits).
std::vector<RobotJointLimits> joint_limits(const HardwareConfig& config);

// Reads and checks a hardware config. With `robot` non-empty (retarget's robot_joint_limits of
// the robot model) every joint must be one of the robot's and limits are intersected with the
// robot's; with it empty, the file's limits must be complete. Throws InputError naming
// file:line:col and key on any problem.
HardwareConfig load_hardware_config(const std::filesystem::path& path,
                                    std::span<const RobotJointLimits> robot = {});
HardwareConfig parse_hardware_config(const YamlNode& root,
                                     std::span<const RobotJointLimits> robot = {});

// The hardware config of `path` for a robot (`robot`: retarget's robot_joint_limits of the robot
// model named `robot_name`). A real backend must name robot joints (limits are intersected with
// the robot's, as load_hardware_config). A sim simulates the robot: every movable joint of the
// robot, with the robot's limits tightened by a joint of the same name in the file (and that
// joint's sim parameters); a sim file that names none of the robot's joints
// (config/hardware/sim.yaml simulates a 4-joint arm) lends only its executor and sim settings
// (rate, tolerance, seed, noise, latency; its injected faults are dropped). InputError naming
// the file and key on any problem.
HardwareConfig load_hardware_for_robot(const std::filesystem::path& path,
                                       std::span<const RobotJointLimits> robot,
                                       const std::string& robot_name);

// The sim of a robot's own joints (`robot`, named `robot_name`), with the default executor and
// sim settings (those of config/hardware/sim.yaml): what `jl2p run` and the ROS node use when no
// hardware config is given. Every joint needs finite position, velocity and acceleration limits
// (InputError naming the robot and the joint).
HardwareConfig simulated_robot(std::span<const RobotJointLimits> robot,
                               const std::string& robot_name);

// The backend of the config, unconfigured; with `dry_run` always the sim (on `clock`).
// InputError when the config has no backend settings (a HardwareConfig not made here).
std::unique_ptr<HardwareInterface> make_hardware(const HardwareConfig& config, const Clock& clock,
                                                 bool dry_run);
// The GPIO safety lines of the config, or null where it has none or in a dry run.
std::unique_ptr<SafetyIo> make_safety_io(const HardwareConfig& config, bool dry_run);

}  // namespace jl2p::hw
