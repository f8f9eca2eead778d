// check_hardware and play_trajectory: what `jl2p hw check` and `jl2p hw run` do.
#include "jl2p/hw/hardware_session.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config_error.hpp"
#include "fake_servo_bus.hpp"

namespace jl2p::hw {
namespace {

using ::testing::HasSubstr;

const char* kTwoJoints = R"(
backend: sim
executor: {rate_hz: 100, allow_limiting: true}  # the trajectory starts away from the sim
joints:
  - {name: a, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}, sim: {initial_position: 0.5}}
  - {name: b, limits: {lower: 0, upper: 2, velocity: 1, acceleration: 5}}
)";

JointTrajectory two_steps(const std::vector<std::string>& names) {
  JointTrajectory t;
  t.joint_names = names;
  t.times_s = {0.0, 0.5};
  t.positions = Eigen::MatrixXd::Constant(2, static_cast<int>(names.size()), 0.25);
  return t;
}

TEST(HardwareSession, ChecksEveryJoint) {
  const HardwareCheck check = check_hardware(testing::parse_config(kTwoJoints, "sim.yaml"), false);
  ASSERT_TRUE(check.ok) << check.message;
  EXPECT_EQ(check.backend, "sim");
  ASSERT_EQ(check.joints.size(), 2u);
  EXPECT_EQ(check.joints[0].name, "a");
  EXPECT_EQ(check.joints[0].position, 0.5);
  EXPECT_TRUE(check.joints[0].velocity.has_value());
  EXPECT_TRUE(check.joints[1].within_limits);
}

TEST(HardwareSession, ChecksAServoBusAndNamesWhatIsWrong) {
  testing::FakeServoBus bus(ServoBusKind::kDynamixel, {1, 2});
  bus.set_register(2, 132, 0, 4);  // servo 2 at -pi: outside [-1, 1]
  const std::string text = "backend: dynamixel\ndynamixel: {device: " + bus.device_path() +
                           ", reply_timeout_s: 0.5}\njoints:\n"
                           "  - {name: a, id: 1, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n"
                           "  - {name: b, id: 2, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n";
  const HardwareCheck check = check_hardware(testing::parse_config(text, "dxl.yaml"), false);
  EXPECT_FALSE(check.ok);
  EXPECT_EQ(check.message, "dynamixel " + bus.device_path() + ": joint 'b' is outside its limits: nothing would move");
  ASSERT_EQ(check.joints.size(), 2u);
  EXPECT_TRUE(check.joints[0].within_limits);
  EXPECT_FALSE(check.joints[1].within_limits);
  EXPECT_EQ(bus.get_register(1, 64, 1), 0);  // a check never enables torque

  const std::string missing = "backend: dynamixel\ndynamixel: {device: /dev/ttyJL2P_NONE}\njoints:\n"
                              "  - {name: a, id: 1, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n";
  const HardwareCheck none = check_hardware(testing::parse_config(missing, "dxl.yaml"), false);
  EXPECT_FALSE(none.ok);
  EXPECT_THAT(none.message, HasSubstr("dynamixel /dev/ttyJL2P_NONE: cannot open the serial port"));
  EXPECT_TRUE(check_hardware(testing::parse_config(missing, "dxl.yaml"), true).ok);  // the sim
}

TEST(HardwareSession, PlaysADryRunAndRejectsABadTrajectoryBeforeTheBusOpens) {
  const HardwareConfig sim = testing::parse_config(kTwoJoints, "sim.yaml");
  const SessionReport report = play_trajectory(sim, two_steps({"a", "b"}), true);
  EXPECT_TRUE(report.execution.completed()) << report.execution.message;
  EXPECT_EQ(report.backend, "sim");

  const std::string missing = "backend: dynamixel\ndynamixel: {device: /dev/ttyJL2P_NONE}\njoints:\n"
                              "  - {name: a, id: 1, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n";
  const HardwareConfig dxl = testing::parse_config(missing, "dxl.yaml");
  EXPECT_THROW(play_trajectory(dxl, two_steps({"zz"}), false), InputError);
  const SessionReport refused = play_trajectory(dxl, two_steps({"a"}), false);
  EXPECT_EQ(refused.execution.outcome, ExecutionOutcome::kRefused);
  EXPECT_THAT(refused.execution.message, HasSubstr("could not configure"));
}

}  // namespace
}  // namespace jl2p::hw
