#include "jl2p/hw/hardware_config.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/text.hpp"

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

// One of a fixed set of names, e.g. parse_choice(node, "stop_mode", {{"hold", kHold}, ...}).
template <typename T>
T parse_choice(const YamlNode& node, const char* what,
               std::initializer_list<std::pair<const char*, T>> choices) {
  const auto name = node.as<std::string>();
  std::string expected;
  for (const auto& [choice, value] : choices) {
    if (name == choice) return value;
    expected += (expected.empty() ? "" : ", ") + std::string(choice);
  }
  node.fail("unknown " + std::string(what) + " '" + name + "' (expected one of: " + expected + ")");
}

BackendKind parse_backend(const YamlNode& node) {
  return parse_choice<BackendKind>(node, "backend",
                                   {{"sim", BackendKind::kSim},
                                    {"dynamixel", BackendKind::kDynamixel},
                                    {"feetech", BackendKind::kFeetech},
                                    {"modbus", BackendKind::kModbus}});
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
    config.stop_mode = parse_choice<StopMode>(
        *mode, "stop_mode", {{"hold", StopMode::kHold}, {"torque_off", StopMode::kTorqueOff}});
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

SimJointParams parse_sim_joint(const YamlNode& joint, const JointLimits& limits) {
  SimJointParams params;
  params.max_velocity = limits.velocity;
  // 0 where it is strictly inside the limits, else their middle (never on a limit, where
  // noise alone would put the measured start outside and the executor would refuse).
  params.initial_position =
      limits.lower < 0.0 && 0.0 < limits.upper ? 0.0 : 0.5 * (limits.lower + limits.upper);
  const auto node = joint.find("sim");
  if (!node) return params;
  node->expect_keys({"time_constant_s", "max_velocity", "initial_position"});
  params.time_constant_s = node->get_or<double>("time_constant_s", params.time_constant_s);
  if (params.time_constant_s < 0.0) (*node)["time_constant_s"].fail("must be >= 0");
  params.max_velocity = node->get_or<double>("max_velocity", params.max_velocity);
  if (!(params.max_velocity > 0.0)) (*node)["max_velocity"].fail("must be > 0");
  params.initial_position = node->get_or<double>("initial_position", params.initial_position);
  if (!limits.contains(params.initial_position)) {
    (*node)["initial_position"].fail("must be within the joint's limits [" +
                                     format_number(limits.lower) + ", " +
                                     format_number(limits.upper) + "]");
  }
  return params;
}

std::size_t fault_joint(const YamlNode& fault, const std::vector<std::string>& names) {
  const YamlNode node = fault["joint"];
  const auto name = node.as<std::string>();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) node.fail("unknown joint '" + name + "' (joints: " + join(names) + ")");
  return static_cast<std::size_t>(it - names.begin());
}

long non_negative_cycles(const YamlNode& node, std::string_view key) {
  const YamlNode value = node[key];
  const auto cycles = value.as<long>();
  if (cycles < 0) value.fail("must be >= 0");
  return cycles;
}

void parse_sim(const std::optional<YamlNode>& node, const std::vector<std::string>& names,
               SimConfig& sim) {
  if (!node) return;
  node->expect_keys({"seed", "noise_stddev", "latency_s", "faults"});
  sim.seed = node->get_or<std::uint64_t>("seed", sim.seed);
  sim.noise_stddev = node->get_or<double>("noise_stddev", sim.noise_stddev);
  if (sim.noise_stddev < 0.0) (*node)["noise_stddev"].fail("must be >= 0");
  sim.latency_s = node->get_or<double>("latency_s", sim.latency_s);
  if (sim.latency_s < 0.0) (*node)["latency_s"].fail("must be >= 0");
  const auto faults = node->find("faults");
  if (!faults) return;
  faults->expect_keys(
      {"stop_answering_after_cycles", "transient_failure", "stuck_joint", "drifting_joint"});
  if (faults->has("stop_answering_after_cycles")) {
    sim.faults.stop_answering_after_cycles =
        non_negative_cycles(*faults, "stop_answering_after_cycles");
  }
  if (const auto f = faults->find("transient_failure")) {
    f->expect_keys({"after_cycles", "count"});
    SimFaults::Transient t;
    t.after_cycles = non_negative_cycles(*f, "after_cycles");
    t.count = f->get<int>("count");
    if (t.count < 1) (*f)["count"].fail("must be >= 1");
    sim.faults.transient_failure = t;
  }
  if (const auto f = faults->find("stuck_joint")) {
    f->expect_keys({"joint", "after_cycles"});
    sim.faults.stuck_joint =
        SimFaults::Stuck{fault_joint(*f, names), non_negative_cycles(*f, "after_cycles")};
  }
  if (const auto f = faults->find("drifting_joint")) {
    f->expect_keys({"joint", "rate", "after_cycles"});
    sim.faults.drifting_joint = SimFaults::Drift{fault_joint(*f, names), f->get<double>("rate"),
                                                 non_negative_cycles(*f, "after_cycles")};
  }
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

std::uint16_t register_address(const YamlNode& node) {
  const auto address = node.as<long>();
  if (address < 0 || address > 0xFFFF) node.fail("register address must be in [0, 65535]");
  return static_cast<std::uint16_t>(address);
}

int register_size(const YamlNode& node) {
  const int size = node.as<int>();
  if (size != 1 && size != 2 && size != 4) node.fail("register size must be 1, 2 or 4 bytes");
  return size;
}

ServoBusConfig parse_servo_bus(BackendKind backend, const YamlNode& root) {
  const char* section = backend == BackendKind::kDynamixel ? "dynamixel" : "feetech";
  const YamlNode bus = root[section];
  ServoBusConfig config;
  config.kind = ServoBusKind::kDynamixel;
  if (backend == BackendKind::kFeetech) {
    bus.expect_keys({"device", "baud", "reply_timeout_s", "sync_read", "series", "control_table"});
    config.kind = ServoBusKind::kFeetechSts;
    if (const auto series = bus.find("series")) {
      config.kind = parse_choice<ServoBusKind>(
          *series, "series",
          {{"sts", ServoBusKind::kFeetechSts}, {"scs", ServoBusKind::kFeetechScs}});
    }
  } else {
    bus.expect_keys({"device", "baud", "reply_timeout_s", "sync_read", "control_table"});
  }
  config.device = bus.get<std::string>("device");
  config.baud = bus.get_or<int>("baud", config.baud);
  if (!is_supported_baud_rate(config.baud)) {
    bus["baud"].fail("unsupported baud rate " + std::to_string(config.baud) +
                     " (a standard rate from 9600 to 4000000)");
  }
  config.reply_timeout_s =
      bus.number_in_or("reply_timeout_s", config.reply_timeout_s, 1e-4, 10.0, "s");
  config.use_sync_read = bus.get_or<bool>("sync_read", config.use_sync_read);
  config.table = default_control_table(config.kind);
  if (const auto t = bus.find("control_table")) {
    t->expect_keys({"torque_enable", "goal_position", "goal_position_size", "present_position",
                    "present_position_size", "present_velocity", "present_velocity_size",
                    "velocity_unit_rpm"});
    ControlTable& c = config.table;
    if (const auto v = t->find("torque_enable")) c.torque_enable = register_address(*v);
    if (const auto v = t->find("goal_position")) c.goal_position = register_address(*v);
    if (const auto v = t->find("goal_position_size")) c.goal_position_size = register_size(*v);
    if (const auto v = t->find("present_position")) c.present_position = register_address(*v);
    if (const auto v = t->find("present_position_size"))
      c.present_position_size = register_size(*v);
    if (const auto v = t->find("present_velocity")) {
      if (v->is_null()) {
        c.present_velocity.reset();
      } else {
        c.present_velocity = register_address(*v);
      }
    }
    if (const auto v = t->find("present_velocity_size"))
      c.present_velocity_size = register_size(*v);
    if (const auto v = t->find("velocity_unit_rpm")) {
      c.velocity_unit_rpm = v->as<double>();
      if (!(c.velocity_unit_rpm > 0.0)) v->fail("must be > 0");
    }
  }
  return config;
}

ServoJointConfig parse_servo_joint(const YamlNode& joint, const std::string& name,
                                   const JointLimits& limits) {
  ServoJointConfig s;
  const YamlNode id = joint["id"];
  const auto id_value = id.as<int>();
  if (id_value < 0 || id_value > 252) id.fail("servo id must be in [0, 252]");
  s.id = static_cast<std::uint8_t>(id_value);
  s.counts_per_revolution = joint.get_or<double>("counts_per_revolution", s.counts_per_revolution);
  if (!(s.counts_per_revolution > 0.0)) joint["counts_per_revolution"].fail("must be > 0");
  s.zero_offset = joint.get_or<double>("zero_offset", s.zero_offset);
  s.direction = joint.get_or<int>("direction", s.direction);
  if (s.direction != 1 && s.direction != -1) joint["direction"].fail("must be 1 or -1");
  if (const auto range = joint.find("position_range")) {
    const auto values = range->as<std::vector<long>>();
    if (values.size() != 2 || values[0] > values[1])
      range->fail("expected [min_counts, max_counts]");
    s.min_counts = values[0];
    s.max_counts = values[1];
  }
  // The executor never commands beyond the limits; they must map into the servo's range.
  for (const double bound : {limits.lower, limits.upper}) {
    const std::int64_t counts = s.to_counts(bound);
    if (counts < s.min_counts || counts > s.max_counts) {
      (joint.has("limits") ? joint["limits"] : joint)
          .fail("joint '" + name + "': limit " + format_number(bound) + " rad is " +
                std::to_string(counts) + " counts, outside the servo's position_range [" +
                std::to_string(s.min_counts) + ", " + std::to_string(s.max_counts) + "]");
    }
  }
  return s;
}

int bounded_int(const YamlNode& node, int lower, int upper, const char* what) {
  const int value = node.as<int>();
  if (value < lower || value > upper) {
    node.fail(std::string(what) + " must be in [" + std::to_string(lower) + ", " +
              std::to_string(upper) + "]");
  }
  return value;
}

std::vector<ModbusRegisterWrite> parse_register_writes(const std::optional<YamlNode>& node) {
  std::vector<ModbusRegisterWrite> writes;
  if (!node) return writes;
  for (const YamlNode& w : node->elements()) {
    w.expect_keys({"slave", "address", "value"});
    writes.push_back(
        {bounded_int(w["slave"], 0, 247, "slave id"),
         bounded_int(w["address"], 0, 65535, "register address"),
         static_cast<std::uint16_t>(bounded_int(w["value"], 0, 65535, "register value"))});
  }
  return writes;
}

ModbusConfig parse_modbus(const YamlNode& root) {
  const YamlNode bus = root["modbus"];
  bus.expect_keys({"transport", "host", "port", "device", "baud", "parity", "data_bits",
                   "stop_bits", "rs485", "response_timeout_s", "retries", "enable_sequence",
                   "disable_sequence"});
  ModbusConfig config;
  config.transport = parse_choice<ModbusTransport>(
      bus["transport"], "transport",
      {{"tcp", ModbusTransport::kTcp}, {"rtu", ModbusTransport::kRtu}});
  if (config.transport == ModbusTransport::kTcp) {
    config.host = bus.get<std::string>("host");
    config.port = bounded_int(bus["port"], 1, 65535, "port");
  } else {
    config.device = bus.get<std::string>("device");
    config.baud = bus.get_or<int>("baud", config.baud);
    if (config.baud <= 0) bus["baud"].fail("must be > 0");
    if (const auto parity = bus.find("parity")) {
      config.parity =
          parse_choice<char>(*parity, "parity", {{"none", 'N'}, {"even", 'E'}, {"odd", 'O'}});
    }
    if (const auto bits = bus.find("data_bits"))
      config.data_bits = bounded_int(*bits, 5, 8, "data_bits");
    if (const auto bits = bus.find("stop_bits"))
      config.stop_bits = bounded_int(*bits, 1, 2, "stop_bits");
    config.rs485 = bus.get_or<bool>("rs485", config.rs485);
  }
  config.response_timeout_s =
      bus.number_in_or("response_timeout_s", config.response_timeout_s, 1e-4, 10.0, "s");
  if (const auto retries = bus.find("retries"))
    config.retries = bounded_int(*retries, 0, 10, "retries");
  config.enable_sequence = parse_register_writes(bus.find("enable_sequence"));
  config.disable_sequence = parse_register_writes(bus.find("disable_sequence"));
  return config;
}

ModbusRegister parse_modbus_register(const YamlNode& node, bool goal) {
  if (goal) {
    node.expect_keys({"address", "type", "word_order"});
  } else {
    node.expect_keys({"address", "type", "word_order", "table"});
  }
  ModbusRegister r;
  r.address = bounded_int(node["address"], 0, 65535, "register address");
  if (const auto type = node.find("type")) {
    try {
      r.type = parse_register_type(type->as<std::string>());
    } catch (const std::invalid_argument& e) {
      type->fail(e.what());
    }
  }
  if (r.address + register_count(r.type) > 65536) node["address"].fail("register runs past 65535");
  if (const auto order = node.find("word_order")) {
    r.word_order = parse_choice<WordOrder>(
        *order, "word_order", {{"big", WordOrder::kBig}, {"little", WordOrder::kLittle}});
  }
  if (const auto table = node.find("table")) {
    r.table = parse_choice<RegisterTable>(
        *table, "table", {{"holding", RegisterTable::kHolding}, {"input", RegisterTable::kInput}});
  }
  return r;
}

ModbusJointConfig parse_modbus_joint(const YamlNode& joint, const std::string& name,
                                     const JointLimits& limits) {
  ModbusJointConfig m;
  m.slave = bounded_int(joint["slave"], 0, 247, "slave id");
  m.goal = parse_modbus_register(joint["goal"], true);
  m.present = parse_modbus_register(joint["present"], false);
  m.scale = joint.get_or<double>("scale", m.scale);
  if (m.scale == 0.0) joint["scale"].fail("must not be 0");
  m.offset = joint.get_or<double>("offset", m.offset);
  m.direction = joint.get_or<int>("direction", m.direction);
  if (m.direction != 1 && m.direction != -1) joint["direction"].fail("must be 1 or -1");
  check_modbus_limits(
      m, limits,
      (joint.has("limits") ? joint["limits"] : joint).where() + ": joint '" + name + "'");
  return m;
}

}  // namespace

const char* to_string(BackendKind kind) {
  switch (kind) {
    case BackendKind::kSim: return "sim";
    case BackendKind::kDynamixel: return "dynamixel";
    case BackendKind::kFeetech: return "feetech";
    case BackendKind::kModbus: return "modbus";
  }
  return "unknown";
}

HardwareConfig load_hardware_config(const std::filesystem::path& path,
                                    std::span<const RobotJointLimits> robot) {
  return parse_hardware_config(YamlNode::load_file(path), robot);
}

HardwareConfig parse_hardware_config(const YamlNode& root,
                                     std::span<const RobotJointLimits> robot) {
  if (!root.is_map()) root.fail("a hardware config must be a map with 'backend' and 'joints'");
  root.expect_keys(
      {"backend", "executor", "sim", "gpio", "joints", "dynamixel", "feetech", "modbus"});
  HardwareConfig config;
  config.source = root.location();
  config.backend = parse_backend(root["backend"]);
  config.executor = parse_executor(root.find("executor"));

  const YamlNode joints = root["joints"];
  if (joints.size() == 0) joints.fail("needs at least one joint");
  std::vector<std::string> robot_names;
  for (const auto& r : robot) robot_names.push_back(r.name);
  std::set<std::string> seen;
  const bool servo_bus =
      config.backend == BackendKind::kDynamixel || config.backend == BackendKind::kFeetech;
  const bool modbus = config.backend == BackendKind::kModbus;
  if (servo_bus) config.servo_bus = parse_servo_bus(config.backend, root);
  if (modbus) config.modbus = parse_modbus(root);
  for (const YamlNode& joint : joints.elements()) {
    if (servo_bus) {
      joint.expect_keys({"name", "limits", "sim", "id", "counts_per_revolution", "zero_offset",
                         "direction", "position_range"});
    } else if (modbus) {
      joint.expect_keys(
          {"name", "limits", "sim", "slave", "goal", "present", "scale", "offset", "direction"});
    } else {
      joint.expect_keys({"name", "limits", "sim"});
    }
    const YamlNode name_node = joint["name"];
    const auto name = name_node.as<std::string>();
    if (name.empty()) name_node.fail("joint name is empty");
    if (!seen.insert(name).second) name_node.fail("joint '" + name + "' appears twice");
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
    if (servo_bus) {
      config.servo_bus->joints.push_back(parse_servo_joint(joint, name, config.limits.back()));
    }
    if (modbus)
      config.modbus->joints.push_back(parse_modbus_joint(joint, name, config.limits.back()));
  }
  if (modbus) {
    // The register map as a whole (no two joints on one register): checked by the backend,
    // which only connects at configure.
    try {
      const ModbusHardware check(config.joint_names, *config.modbus);
    } catch (const InputError& e) {
      root["modbus"].fail(e.what());
    }
  }
  if (servo_bus) {
    std::set<int> ids;
    for (std::size_t j = 0; j < config.joint_names.size(); ++j) {
      if (!ids.insert(config.servo_bus->joints[j].id).second) {
        joints.at(j)["id"].fail("servo id " + std::to_string(config.servo_bus->joints[j].id) +
                                " is used by two joints");
      }
    }
  }
  parse_sim(root.find("sim"), config.joint_names, config.sim);
  config.gpio = parse_gpio(root.find("gpio"));
  return config;
}

std::unique_ptr<HardwareInterface> make_hardware(const HardwareConfig& config, const Clock& clock,
                                                 bool dry_run) {
  if (dry_run || config.backend == BackendKind::kSim) {
    return std::make_unique<SimHardware>(config.joint_names, config.sim, clock);
  }
  if (config.servo_bus)
    return std::make_unique<ServoBusHardware>(config.joint_names, *config.servo_bus);
  if (config.modbus) return std::make_unique<ModbusHardware>(config.joint_names, *config.modbus);
  throw InputError(config.source,
                   std::string("backend '") + to_string(config.backend) + "' cannot be created");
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
  config.backend = BackendKind::kSim;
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
