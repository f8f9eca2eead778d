// What a hardware backend adds to the hardware layer, for a backend's author. A backend is a
// HardwareInterface (hardware_interface.hpp) and a BackendType: the name a hardware config
// selects it by (`backend: <name>`), the keys its joints may carry, and the parser of its part
// of the file. As a ros2_control hardware component reads its HardwareInfo in on_init, a
// backend reads its own section (`<name>: {device: ..., baud: ...}`) and its joints' entries;
// the hardware config (hardware_config.hpp) reads everything the backends share (the joints'
// names and limits, the executor, the sim, the GPIO lines) and hands them over settled.
//
// The built-in types are sim, dynamixel, feetech and modbus (hw/backends/<name>/). Another
// program adds its own with register_backend_type before it loads a config naming it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/hw/clock.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/hw/hardware_interface.hpp"
#include "jl2p/trajectory/joint_limits.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::hw {

// One joint of the config as its backend sees it.
struct BackendJoint {
  std::string name;
  JointLimits limits;  // final: the tighter of the file's and the robot's, all finite
  YamlNode entry;      // its entry under `joints:` (the backend's keys: id, slave, ...)
};

// The part of a hardware config a backend parses.
struct BackendYaml {
  YamlNode root;                     // the whole file: root[<name>] is the backend's section
  std::vector<BackendJoint> joints;  // one per entry of `joints:`, in file order
};

// A backend's parsed settings, immutable and shared by copies of the config.
class BackendSettings {
 public:
  virtual ~BackendSettings() = default;
  // The backend for `config`'s joints (config.joint_names, in order), unconfigured: nothing
  // opens before configure(). `clock` outlives the backend.
  virtual std::unique_ptr<HardwareInterface> make(const HardwareConfig& config,
                                                  const Clock& clock) const = 0;
};

struct BackendType {
  std::string name;                     // the `backend:` value, and the key of its section
  std::vector<std::string> joint_keys;  // keys a joint may hold besides name, limits and sim
  // Reads and checks the backend's section and joints; InputError naming file:line:col and
  // key on any problem. Never null on success.
  std::function<std::shared_ptr<const BackendSettings>(const BackendYaml&)> parse;
};

// Adds a backend type for configs loaded from now on (thread-safe). std::invalid_argument when
// the name is empty, is a key of the config itself (backend, executor, gpio, joints), is taken
// (sim and the other built-in ones are) or the type has no parser. Every registered name is a
// key a config may carry, whatever its backend; a parser checks its own section's keys
// (YamlNode::expect_keys), as the built-in ones do: nothing else does.
void register_backend_type(BackendType type);
// The type named `name`, or null. Registered types live as long as the program.
const BackendType* find_backend_type(std::string_view name);
// Every type's name: the built-in ones first, in the order above, then those registered.
std::vector<std::string> backend_type_names();

}  // namespace jl2p::hw
