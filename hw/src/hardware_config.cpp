#include "jl2p/hw/hardware_config.hpp"

#include "jl2p/hw/backend.hpp"

#include <algorithm>
#include <cmath>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/text.hpp"
#include "sim/sim_backend.hpp"

namespace jl2p::hw {
namespace {

// Index of `name` in `names`, or nullopt.
std::optional<std::size_t> index_of(const std::vector<std::string>& names,
                                    const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names.begin());
}

// The fault of the file, moved to the joint of the same name in `to` (dropped, with a warning,
// when there is none).
template <typename Fault>
void move_fault(std::optional<Fault>& fault, const std::vector<std::string>& from,
                const std::vector<std::string>& to, const std::string& source) {
  if (!fault) return;
  const auto moved = index_of(to, from.at(fault->joint));
  if (!moved) {
    log_warn(source, ": injected fault on '", from.at(fault->joint),
             "' dropped: not a joint of the robot");
    fault.reset();
    return;
  }
  fault->joint = *moved;
}

// The type `backend:` names (one of the registered types, jl2p/hw/backend.hpp).
const BackendType& parse_backend(const YamlNode& node) {
  const auto name = node.as<std::string>();
  if (const BackendType* type = find_backend_type(name)) return *type;
  const auto names = backend_type_names();
  node.fail_unknown("backend", name, {names.begin(), names.end()});
}

ExecutorConfig parse_executor(const std::optional<YamlNode>& node) {
  ExecutorConfig config;
  if (!node) return config;
  node->expect_keys({"rate_hz", "tracking_tolerance", "stop_mode", "fault_deadline_s",
                     "max_attempts", "allow_limiting"});
  config.rate_hz = node->get_or<double>("rate_hz", config.rate_hz);
  config.tracking_tolerance = node->get_or<double>("tracking_tolerance", config.tracking_tolerance);
  config.fault_deadline_s = node->get_or<double>("fault_deadline_s", config.fault_deadline_s);
  config.max_attempts = node->get_or<int>("max_attempts", config.max_attempts);
  config.allow_limiting = node->get_or<bool>("allow_limiting", config.allow_limiting);
  if (const auto mode = node->find("stop_mode")) {
    config.stop_mode = mode->one_of<StopMode>(
        "stop_mode", {{"hold", StopMode::kHold}, {"torque_off", StopMode::kTorqueOff}});
  }
  config.validate(node->where());
  return config;
}

// The tighter of the file's limits (any field may be absent) and the robot's.
JointLimits parse_limits(const YamlNode& joint, const std::string& name,
                         const RobotJointLimits* robot) {
  JointLimits limits = robot != nullptr ? robot->limits : JointLimits{};
  const auto node = joint.find("limits");
  if (node) {
    node->expect_keys({"lower", "upper", "velocity", "acceleration"});
    if (const auto v = node->find("lower")) limits.lower = std::max(limits.lower, v->as<double>());
    if (const auto v = node->find("upper")) limits.upper = std::min(limits.upper, v->as<double>());
    if (const auto v = node->find("velocity")) {
      if (!(v->as<double>() > 0.0)) v->fail("velocity limit must be > 0");
      limits.velocity = std::min(limits.velocity, v->as<double>());
    }
    if (const auto v = node->find("acceleration")) {
      if (!(v->as<double>() > 0.0)) v->fail("acceleration limit must be > 0");
      limits.acceleration = std::min(limits.acceleration, v->as<double>());
    }
  }
  const YamlNode& at = node ? *node : joint;
  const std::string source = robot != nullptr ? " (the file's and the robot's)" : "";
  if (!std::isfinite(limits.lower) || !std::isfinite(limits.upper)) {
    at.fail("joint '" + name + "' needs finite lower and upper position limits" +
            (robot != nullptr ? std::string(", here or in the robot model") : std::string()));
  }
  if (limits.lower > limits.upper) {
    at.fail("joint '" + name + "': lower limit " + format_number(limits.lower) +
            " is above upper limit " + format_number(limits.upper) + source);
  }
  if (!std::isfinite(limits.velocity)) {
    at.fail("joint '" + name + "' needs a finite velocity limit" +
            (robot != nullptr ? std::string(", here or in the robot model") : std::string()));
  }
  if (!std::isfinite(limits.acceleration)) {
    at.fail("joint '" + name + "' needs a finite acceleration limit (rad/s^2)" +
            (robot != nullptr ? std::string(", here or in the robot model") : std::string()));
  }
  return limits;
}

GpioLineConfig parse_gpio_line(const YamlNode& node) {
  node.expect_keys({"offset", "active_low"});
  GpioLineConfig line;
  line.offset = node.get<unsigned>("offset");
  line.active_low = node.get_or<bool>("active_low", false);
  return line;
}

std::optional<GpioConfig> parse_gpio(const std::optional<YamlNode>& node) {
  if (!node) return std::nullopt;
  node->expect_keys({"chip", "consumer", "enable", "estop"});
  GpioConfig gpio;
  gpio.chip = node->get<std::string>("chip");
  gpio.consumer = node->get_or<std::string>("consumer", gpio.consumer);
  if (const auto line = node->find("enable")) gpio.enable = parse_gpio_line(*line);
  if (const auto line = node->find("estop")) gpio.estop = parse_gpio_line(*line);
  if (!gpio.enable && !gpio.estop) node->fail("gpio needs an enable or an estop line");
  if (gpio.enable && gpio.estop && gpio.enable->offset == gpio.estop->offset) {
    (*node)["estop"].fail("enable and estop cannot be the same line");
  }
  return gpio;
}

}  // namespace

HardwareConfig load_hardware_config(const std::filesystem::path& path,
                                    std::span<const RobotJointLimits> robot) {
  return parse_hardware_config(YamlNode::load_file(path), robot);
}

HardwareConfig parse_hardware_config(const YamlNode& root,
                                     std::span<const RobotJointLimits> robot) {
  if (!root.is_map()) root.fail("a hardware config must be a map with 'backend' and 'joints'");
  const std::vector<std::string> backend_names = backend_type_names();
  std::vector<std::string_view> top_keys = {"backend", "executor", "sim", "gpio", "joints"};
  top_keys.insert(top_keys.end(), backend_names.begin(), backend_names.end());
  root.expect_keys(top_keys);
  HardwareConfig config;
  config.source = root.location();
  const BackendType& type = parse_backend(root["backend"]);
  config.backend = type.name;
  config.executor = parse_executor(root.find("executor"));

  std::vector<std::string_view> joint_keys = {"name", "limits", "sim"};
  joint_keys.insert(joint_keys.end(), type.joint_keys.begin(), type.joint_keys.end());
  const YamlNode joints = root["joints"];
  if (joints.size() == 0) joints.fail("needs at least one joint");
  std::vector<std::string> robot_names;
  for (const auto& r : robot) robot_names.push_back(r.name);
  BackendYaml backend{root, {}};
  for (const YamlNode& joint : joints.elements()) {
    joint.expect_keys(joint_keys);
    const YamlNode name_node = joint["name"];
    const auto name = name_node.as<std::string>();
    if (name.empty()) name_node.fail("joint name is empty");
    if (index_of(config.joint_names, name)) name_node.fail("joint '" + name + "' appears twice");
    const RobotJointLimits* robot_joint = nullptr;
    if (!robot.empty()) {
      const auto it = std::find_if(robot.begin(), robot.end(),
                                   [&](const RobotJointLimits& r) { return r.name == name; });
      if (it == robot.end()) {
        name_node.fail("'" + name +
                       "' is not a joint of the robot (robot joints: " + join(robot_names) + ")");
      }
      robot_joint = &*it;
    }
    config.joint_names.push_back(name);
    config.limits.push_back(parse_limits(joint, name, robot_joint));
    config.sim.joints.push_back(parse_sim_joint(joint, config.limits.back()));
    backend.joints.push_back({name, config.limits.back(), joint});
  }
  config.settings = type.parse(backend);
  if (!config.settings) root["backend"].fail("backend '" + type.name + "' read no settings");
  parse_sim_section(root.find("sim"), config.joint_names, config.sim);
  config.gpio = parse_gpio(root.find("gpio"));
  return config;
}

std::unique_ptr<HardwareInterface> make_hardware(const HardwareConfig& config, const Clock& clock,
                                                 bool dry_run) {
  if (dry_run) return make_simulated(config, clock);
  if (!config.settings) {
    throw InputError(config.source, "backend '" + config.backend + "' has no settings");
  }
  return config.settings->make(config, clock);
}

std::unique_ptr<SafetyIo> make_safety_io(const HardwareConfig& config, bool dry_run) {
  if (dry_run || !config.gpio) return nullptr;
  return open_gpio_safety_io(*config.gpio);
}

namespace {

// A joint the sim moves needs finite position, velocity and acceleration limits (the executor
// bounds every command by them).
void check_simulable(const std::string& joint, const JointLimits& limits,
                     const std::string& where) {
  if (!std::isfinite(limits.lower) || !std::isfinite(limits.upper) ||
      !std::isfinite(limits.velocity) || !std::isfinite(limits.acceleration)) {
    throw InputError(where, "robot joint '" + joint +
                                "' has no finite position, velocity or acceleration limit; the sim "
                                "needs them: list the joint with limits in a hardware config");
  }
}

// The sim of a joint the file does not describe: as fast as its limit, starting at 0 (clamped).
SimJointParams sim_params_of(const JointLimits& limits) {
  SimJointParams params;
  params.max_velocity = limits.velocity;
  params.initial_position = limits.clamp(0.0);
  return params;
}

}  // namespace

HardwareConfig simulated_robot(std::span<const RobotJointLimits> robot,
                               const std::string& robot_name) {
  HardwareConfig config;
  config.source = "the sim of robot '" + robot_name + "'";
  config.backend = "sim";
  config.settings = sim_backend_settings();
  for (const auto& joint : robot) {
    check_simulable(joint.name, joint.limits, config.source);
    config.joint_names.push_back(joint.name);
    config.limits.push_back(joint.limits);
    config.sim.joints.push_back(sim_params_of(joint.limits));
  }
  return config;
}

HardwareConfig load_hardware_for_robot(const std::filesystem::path& path,
                                       std::span<const RobotJointLimits> robot,
                                       const std::string& robot_name) {
  const YamlNode root = YamlNode::load_file(path);
  const bool sim =
      root.is_map() && root.find("backend") && root["backend"].as<std::string>() == "sim";
  if (!sim) return parse_hardware_config(root, robot);

  std::vector<std::string> robot_names;
  for (const auto& j : robot) robot_names.push_back(j.name);
  bool names_robot_joints = false;
  if (const auto joints = root.find("joints")) {
    for (const YamlNode& joint : joints->elements()) {
      if (const auto name = joint.find("name")) {
        names_robot_joints = names_robot_joints || index_of(robot_names, name->as<std::string>());
      }
    }
  }
  // A sim of the robot's own joints is checked against the robot (a foreign name is a typo).
  const HardwareConfig file =
      names_robot_joints ? parse_hardware_config(root, robot) : parse_hardware_config(root);
  HardwareConfig config = file;
  if (!names_robot_joints) {
    log_debug(file.source, ": simulating the ", robot.size(), " joints of robot '", robot_name,
              "' with the robot's limits (the file's joints are not the robot's)");
    const HardwareConfig robot_sim = simulated_robot(robot, robot_name);
    config.joint_names = robot_sim.joint_names;
    config.limits = robot_sim.limits;
    config.sim.joints = robot_sim.sim.joints;
    const SimFaults& faults = file.sim.faults;
    if (faults.stuck_joint || faults.drifting_joint || faults.stop_answering_after_cycles ||
        faults.transient_failure) {
      log_warn(file.source, ": its injected faults are dropped (its joints are not the robot's)");
      config.sim.faults = {};
    }
    return config;
  }
  config.joint_names.clear();
  config.limits.clear();
  config.sim.joints.clear();
  for (const auto& joint : robot) {
    const auto in_file = index_of(file.joint_names, joint.name);
    const JointLimits limits = in_file ? file.limits[*in_file] : joint.limits;
    check_simulable(joint.name, limits, file.source);
    config.joint_names.push_back(joint.name);
    config.limits.push_back(limits);
    config.sim.joints.push_back(in_file ? file.sim.joints[*in_file] : sim_params_of(limits));
  }
  move_fault(config.sim.faults.stuck_joint, file.joint_names, config.joint_names, file.source);
  move_fault(config.sim.faults.drifting_joint, file.joint_names, config.joint_names, file.source);
  return config;
}

std::vector<RobotJointLimits> joint_limits(const HardwareConfig& config) {
  std::vector<RobotJointLimits> out;
  for (std::size_t j = 0; j < config.joint_names.size(); ++j)
    out.push_back({config.joint_names[j], config.limits[j]});
  return out;
}

}  // namespace jl2p::hw
