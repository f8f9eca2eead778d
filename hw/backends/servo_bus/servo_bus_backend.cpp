#include "servo_bus/servo_bus_backend.hpp"

#include <set>
#include <string>

#include "jl2p/util/csv.hpp"
#include "servo_bus/serial_port.hpp"

namespace jl2p::hw {
namespace {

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

// The bus of a `dynamixel:` or `feetech:` section (`feetech`: which of the two).
ServoBusConfig parse_servo_bus(const YamlNode& bus, bool feetech) {
  ServoBusConfig config;
  config.kind = ServoBusKind::kDynamixel;
  if (feetech) {
    bus.expect_keys({"device", "baud", "reply_timeout_s", "sync_read", "series", "control_table"});
    config.kind = ServoBusKind::kFeetechSts;
    if (const auto series = bus.find("series")) {
      config.kind = series->one_of<ServoBusKind>(
          "series", {{"sts", ServoBusKind::kFeetechSts}, {"scs", ServoBusKind::kFeetechScs}});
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

class ServoBusSettings final : public BackendSettings {
 public:
  explicit ServoBusSettings(ServoBusConfig bus) : bus_(std::move(bus)) {}
  std::unique_ptr<HardwareInterface> make(const HardwareConfig& config,
                                          const Clock&) const override {
    return std::make_unique<ServoBusHardware>(config.joint_names, bus_);
  }
  const ServoBusConfig& bus() const { return bus_; }

 private:
  ServoBusConfig bus_;
};

std::shared_ptr<const BackendSettings> parse_servo_bus_backend(const BackendYaml& yaml,
                                                               const char* section) {
  const bool feetech = std::string(section) == "feetech";
  ServoBusConfig bus = parse_servo_bus(yaml.root[section], feetech);
  std::set<int> ids;
  for (const BackendJoint& joint : yaml.joints) {
    bus.joints.push_back(parse_servo_joint(joint.entry, joint.name, joint.limits));
    if (!ids.insert(bus.joints.back().id).second) {
      joint.entry["id"].fail("servo id " + std::to_string(bus.joints.back().id) +
                             " is used by two joints");
    }
  }
  return std::make_shared<const ServoBusSettings>(std::move(bus));
}

BackendType servo_bus_type(const char* name) {
  return {name,
          {"id", "counts_per_revolution", "zero_offset", "direction", "position_range"},
          [name](const BackendYaml& yaml) { return parse_servo_bus_backend(yaml, name); }};
}

}  // namespace

BackendType dynamixel_backend_type() {
  return servo_bus_type("dynamixel");
}
BackendType feetech_backend_type() {
  return servo_bus_type("feetech");
}

const ServoBusConfig& servo_bus_config(const HardwareConfig& config) {
  const auto* settings = dynamic_cast<const ServoBusSettings*>(config.settings.get());
  if (settings == nullptr) {
    throw std::invalid_argument("'" + config.backend + "' is not a servo bus backend");
  }
  return settings->bus();
}

}  // namespace jl2p::hw
