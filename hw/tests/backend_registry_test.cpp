// The backend registry: a backend added by another program is selected, parsed and made as the
// built-in ones are, and bad registrations are refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "config_error.hpp"
#include "jl2p/hw/backend.hpp"
#include "jl2p/hw/clock.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/hw/hardware_session.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/text.hpp"
#include "modbus/modbus_backend.hpp"
#include "servo_bus/servo_bus_backend.hpp"

namespace jl2p::hw {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// A backend as a user would add one: a `bench_arm:` section with a gain, one channel per
// joint. Its joints follow their commands at once.
class BenchArm final : public HardwareInterface {
 public:
  BenchArm(std::vector<std::string> names, double gain, std::vector<int> channels)
      : HardwareInterface(names),
        gain_(gain),
        channels_(std::move(channels)),
        position_(names.size(), 0.0) {}
  std::string describe() const override {
    std::vector<std::string> channels;
    for (const int c : channels_) channels.push_back(std::to_string(c));
    return "bench_arm gain " + format_number(gain_) + " channels " + join(channels);
  }

 protected:
  HardwareResult on_configure() override { return {}; }
  HardwareResult on_activate() override { return {}; }
  HardwareResult on_read(JointState& state) override {
    state.positions = position_;
    return {};
  }
  HardwareResult on_write(const std::vector<double>& positions) override {
    position_ = positions;
    return {};
  }
  HardwareResult on_deactivate() override { return {}; }

 private:
  double gain_;
  std::vector<int> channels_;
  std::vector<double> position_;
};

class BenchArmSettings final : public BackendSettings {
 public:
  BenchArmSettings(double gain, std::vector<int> channels)
      : gain_(gain), channels_(std::move(channels)) {}
  std::unique_ptr<HardwareInterface> make(const HardwareConfig& config,
                                          const Clock&) const override {
    return std::make_unique<BenchArm>(config.joint_names, gain_, channels_);
  }

 private:
  double gain_;
  std::vector<int> channels_;
};

void register_bench_arm_once() {
  static const bool registered = [] {
    register_backend_type({"bench_arm", {"channel"}, [](const BackendYaml& yaml) {
                             const YamlNode section = yaml.root["bench_arm"];
                             section.expect_keys({"gain"});
                             const double gain = section["gain"].number_in(0.1, 10.0, "");
                             std::vector<int> channels;
                             for (const BackendJoint& joint : yaml.joints)
                               channels.push_back(joint.entry["channel"].int_in(0, 15, "channel"));
                             return std::make_shared<const BenchArmSettings>(gain, channels);
                           }});
    return true;
  }();
  (void)registered;
}

const std::string kBenchArm = R"(
backend: bench_arm
bench_arm: {gain: 2.5}
joints:
  - {name: a, channel: 3, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}
  - {name: b, channel: 4, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}
)";

TEST(BackendRegistry, TheBuiltInTypesComeFirst) {
  const auto names = backend_type_names();
  ASSERT_GE(names.size(), 4u);
  EXPECT_THAT(std::vector<std::string>(names.begin(), names.begin() + 4),
              ElementsAre("sim", "dynamixel", "feetech", "modbus"));
  EXPECT_EQ(find_backend_type("no such backend"), nullptr);
}

TEST(BackendRegistry, ARegisteredBackendIsParsedAndMadeLikeABuiltInOne) {
  register_bench_arm_once();
  const HardwareConfig config = testing::parse_config(kBenchArm, "arm.yaml");
  EXPECT_EQ(config.backend, "bench_arm");
  ManualClock clock;
  EXPECT_EQ(make_hardware(config, clock, false)->describe(), "bench_arm gain 2.5 channels 3, 4");
  EXPECT_EQ(make_hardware(config, clock, true)->describe(), "sim");  // a dry run is the sim's
  // The whole session runs on it: limits and executor as for any backend.
  const HardwareCheck check = check_hardware(config, false);
  EXPECT_TRUE(check.ok) << check.message;
}

TEST(BackendRegistry, ARegisteredBackendsErrorsNameFileLineAndKey) {
  register_bench_arm_once();
  const auto error = [](const std::string& text) {
    return testing::config_error(text, "arm.yaml");
  };
  EXPECT_THAT(error("backend: bench_arm\nbench_arm: {gain: 20}\njoints:\n"
                    "  - {name: a, channel: 3, limits: {lower: -1, upper: 1, velocity: 1, "
                    "acceleration: 5}}\n"),
              HasSubstr("arm.yaml:2:19: bench_arm.gain: must be 0.1 to 10, got 20"));
  // A joint may carry only its backend's keys.
  EXPECT_THAT(error("backend: bench_arm\nbench_arm: {gain: 2}\njoints:\n"
                    "  - {name: a, id: 3, limits: {lower: -1, upper: 1, velocity: 1, "
                    "acceleration: 5}}\n"),
              HasSubstr("joints[0].id: unknown key 'id' (expected one of: name, limits, sim, "
                        "channel)"));
  // A config naming a backend nobody registered lists those that are.
  EXPECT_THAT(error("backend: arm9\njoints: []\n"),
              HasSubstr("backend: unknown backend 'arm9' (expected one of: sim, dynamixel, "
                        "feetech, modbus, bench_arm"));
}

TEST(BackendRegistry, RefusesANameTakenEmptyOrAKeyOfTheConfig) {
  register_bench_arm_once();
  const auto parse = [](const BackendYaml&) -> std::shared_ptr<const BackendSettings> {
    return nullptr;
  };
  for (const char* name : {"sim", "modbus", "bench_arm", "", "joints", "executor", "gpio"}) {
    EXPECT_THROW(register_backend_type({name, {}, parse}), std::invalid_argument) << name;
  }
  EXPECT_THROW(register_backend_type({"no_parser", {}, nullptr}), std::invalid_argument);
  EXPECT_EQ(find_backend_type("no_parser"), nullptr);
}

// A parser that returns no settings is the config's error, at its `backend:` line, not a crash
// when the backend is made.
TEST(BackendRegistry, AParserThatReadsNoSettingsIsAnErrorOfTheConfig) {
  static const bool registered = [] {
    register_backend_type({"empty_arm", {}, [](const BackendYaml&) {
                             return std::shared_ptr<const BackendSettings>();
                           }});
    return true;
  }();
  ASSERT_TRUE(registered);
  EXPECT_EQ(testing::config_error("backend: empty_arm\njoints:\n  - {name: a, limits: {lower: -1, "
                                  "upper: 1, velocity: 1, acceleration: 5}}\n",
                                  "arm.yaml"),
            "arm.yaml:1:10: backend: backend 'empty_arm' read no settings");
}

TEST(BackendRegistry, ABuiltInConfigIsReadOnlyByItsOwnBackend) {
  // The settings of one backend are not another's: asking for the wrong ones is an error.
  const HardwareConfig sim = testing::parse_config(
      "backend: sim\njoints:\n  - {name: a, limits: {lower: -1, upper: 1, velocity: 1, "
      "acceleration: 5}}\n",
      "sim.yaml");
  ASSERT_NE(sim.settings, nullptr);
  EXPECT_THROW(servo_bus_config(sim), std::invalid_argument);
  EXPECT_THROW(modbus_config(sim), std::invalid_argument);
  // Nor are its joint keys.
  EXPECT_THAT(testing::config_error("backend: sim\njoints:\n  - {name: a, slave: 1, limits: "
                                    "{lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n",
                                    "sim.yaml"),
              StartsWith("sim.yaml:3:15: joints[0].slave: unknown key 'slave'"));
}

}  // namespace
}  // namespace jl2p::hw
