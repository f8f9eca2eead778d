#include "modbus/modbus_backend.hpp"

#include <stdexcept>
#include <string>

#include "jl2p/util/error.hpp"

namespace jl2p::hw {
namespace {

std::vector<ModbusRegisterWrite> parse_register_writes(const std::optional<YamlNode>& node) {
  std::vector<ModbusRegisterWrite> writes;
  if (!node) return writes;
  for (const YamlNode& w : node->elements()) {
    w.expect_keys({"slave", "address", "value"});
    writes.push_back({w["slave"].int_in(0, 247, "slave id"),
                      w["address"].int_in(0, 65535, "register address"),
                      static_cast<std::uint16_t>(w["value"].int_in(0, 65535, "register value"))});
  }
  return writes;
}

ModbusConfig parse_modbus(const YamlNode& bus) {
  bus.expect_keys({"transport", "host", "port", "device", "baud", "parity", "data_bits",
                   "stop_bits", "rs485", "response_timeout_s", "retries", "enable_sequence",
                   "disable_sequence"});
  ModbusConfig config;
  config.transport = bus["transport"].one_of<ModbusTransport>(
      "transport", {{"tcp", ModbusTransport::kTcp}, {"rtu", ModbusTransport::kRtu}});
  if (config.transport == ModbusTransport::kTcp) {
    config.host = bus.get<std::string>("host");
    config.port = bus["port"].int_in(1, 65535, "port");
  } else {
    config.device = bus.get<std::string>("device");
    config.baud = bus.get_or<int>("baud", config.baud);
    if (config.baud <= 0) bus["baud"].fail("must be > 0");
    if (const auto parity = bus.find("parity")) {
      config.parity = parity->one_of<char>("parity", {{"none", 'N'}, {"even", 'E'}, {"odd", 'O'}});
    }
    if (const auto bits = bus.find("data_bits")) config.data_bits = bits->int_in(5, 8, "data_bits");
    if (const auto bits = bus.find("stop_bits")) config.stop_bits = bits->int_in(1, 2, "stop_bits");
    config.rs485 = bus.get_or<bool>("rs485", config.rs485);
  }
  config.response_timeout_s =
      bus.number_in_or("response_timeout_s", config.response_timeout_s, 1e-4, 10.0, "s");
  if (const auto retries = bus.find("retries")) config.retries = retries->int_in(0, 10, "retries");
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
  r.address = node["address"].int_in(0, 65535, "register address");
  if (const auto type = node.find("type")) {
    try {
      r.type = parse_register_type(type->as<std::string>());
    } catch (const std::invalid_argument& e) {
      type->fail(e.what());
    }
  }
  if (r.address + register_count(r.type) > 65536) node["address"].fail("register runs past 65535");
  if (const auto order = node.find("word_order")) {
    r.word_order = order->one_of<WordOrder>(
        "word_order", {{"big", WordOrder::kBig}, {"little", WordOrder::kLittle}});
  }
  if (const auto table = node.find("table")) {
    r.table = table->one_of<RegisterTable>(
        "table", {{"holding", RegisterTable::kHolding}, {"input", RegisterTable::kInput}});
  }
  return r;
}

ModbusJointConfig parse_modbus_joint(const YamlNode& joint, const std::string& name,
                                     const JointLimits& limits) {
  ModbusJointConfig m;
  m.slave = joint["slave"].int_in(0, 247, "slave id");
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

class ModbusSettings final : public BackendSettings {
 public:
  explicit ModbusSettings(ModbusConfig drives) : drives_(std::move(drives)) {}
  std::unique_ptr<HardwareInterface> make(const HardwareConfig& config,
                                          const Clock&) const override {
    return std::make_unique<ModbusHardware>(config.joint_names, drives_);
  }
  const ModbusConfig& drives() const { return drives_; }

 private:
  ModbusConfig drives_;
};

std::shared_ptr<const BackendSettings> parse_modbus_backend(const BackendYaml& yaml) {
  const YamlNode section = yaml.root["modbus"];
  ModbusConfig drives = parse_modbus(section);
  std::vector<std::string> names;
  for (const BackendJoint& joint : yaml.joints) {
    drives.joints.push_back(parse_modbus_joint(joint.entry, joint.name, joint.limits));
    names.push_back(joint.name);
  }
  // The register map as a whole (no two joints on one register): checked by the backend,
  // which only connects at configure.
  try {
    const ModbusHardware check(names, drives);
  } catch (const InputError& e) {
    section.fail(e.what());
  }
  return std::make_shared<const ModbusSettings>(std::move(drives));
}

}  // namespace

BackendType modbus_backend_type() {
  return {
      "modbus", {"slave", "goal", "present", "scale", "offset", "direction"}, parse_modbus_backend};
}

const ModbusConfig& modbus_config(const HardwareConfig& config) {
  const auto* settings = dynamic_cast<const ModbusSettings*>(config.settings.get());
  if (settings == nullptr) {
    throw std::invalid_argument("'" + config.backend + "' is not a modbus backend");
  }
  return settings->drives();
}

}  // namespace jl2p::hw
