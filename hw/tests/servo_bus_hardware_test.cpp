// The Dynamixel and Feetech backends against a fake servo bus on a pseudo-terminal: the
// lifecycle, unit conversion, sync read/write, and every fault a real bus shows.
#include "servo_bus/servo_bus_hardware.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "config_error.hpp"
#include "fake_servo_bus.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/hw/trajectory_executor.hpp"
#include "jl2p/util/error.hpp"
#include "recording_hardware.hpp"
#include "servo_bus/dynamixel_protocol.hpp"
#include "servo_bus/servo_bus_backend.hpp"

namespace jl2p::hw {
namespace {

using testing::FakeServoBus;
using ::testing::HasSubstr;

constexpr double kRadPerCount = 2.0 * std::numbers::pi / 4096.0;

ServoBusConfig bus_config(ServoBusKind kind, const std::string& device,
                          std::vector<std::uint8_t> ids) {
  ServoBusConfig c;
  c.kind = kind;
  c.device = device;
  // Generous: the fake bus is a thread, and a loaded CI machine may not run it for a while.
  // Only the tests that expect a timeout wait this long.
  c.reply_timeout_s = 0.25;
  c.table = default_control_table(kind);
  for (std::uint8_t id : ids) {
    ServoJointConfig s;
    s.id = id;
    c.joints.push_back(s);
  }
  return c;
}

class ServoBusTest : public ::testing::TestWithParam<ServoBusKind> {
 protected:
  ServoBusKind kind() const { return GetParam(); }
  ControlTable table() const { return default_control_table(kind()); }
};

TEST_P(ServoBusTest, ConfiguresActivatesReadsAndWrites) {
  FakeServoBus bus(kind(), {1, 2, 3});
  const ControlTable t = table();
  bus.set_register(2, t.present_position, 3000, t.present_position_size);
  bus.set_register(3, t.present_velocity.value(), -10, t.present_velocity_size);
  ServoBusConfig config = bus_config(kind(), bus.device_path(), {1, 2, 3});
  config.joints[2].direction = -1;
  ServoBusHardware hw({"a", "b", "c"}, config);
  ASSERT_TRUE(hw.configure());
  EXPECT_EQ(bus.packets(0x01), 3);  // a ping per servo

  ASSERT_TRUE(hw.activate());
  // Goal := present before torque on: enabling moves nothing.
  EXPECT_EQ(bus.get_register(2, t.goal_position, t.goal_position_size), 3000);
  for (std::uint8_t id : {1, 2, 3}) EXPECT_EQ(bus.get_register(id, t.torque_enable, 1), 1);

  JointState state;
  ASSERT_TRUE(hw.read(state));
  EXPECT_NEAR(state.positions[0], 0.0, 1e-12);
  EXPECT_NEAR(state.positions[1], (3000 - 2048) * kRadPerCount, 1e-12);
  ASSERT_EQ(state.velocities.size(), 3u);
  // Direction -1 flips the velocity too; -10 counts of velocity_unit_rpm.
  EXPECT_NEAR(state.velocities[2], 10 * t.velocity_unit_rpm * 2.0 * std::numbers::pi / 60.0, 1e-12);

  ASSERT_TRUE(hw.write({0.5, -0.25, 0.5}));
  ASSERT_TRUE(hw.read(state));  // the fake is at its goal by the next request
  const auto goals = bus.sync_written_goals();
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0], (std::vector<std::int64_t>{2048 + std::llround(0.5 / kRadPerCount),
                                                 2048 - std::llround(0.25 / kRadPerCount),
                                                 2048 - std::llround(0.5 / kRadPerCount)}));
  EXPECT_NEAR(state.positions[0], 0.5, kRadPerCount / 2);
  EXPECT_NEAR(state.positions[1], -0.25, kRadPerCount / 2);
  EXPECT_NEAR(state.positions[2], 0.5, kRadPerCount / 2);
  EXPECT_EQ(bus.packets(0x82), 2);  // one sync read per read()

  ASSERT_TRUE(hw.deactivate());
  for (std::uint8_t id : {1, 2, 3}) EXPECT_EQ(bus.get_register(id, t.torque_enable, 1), 0);
}

TEST_P(ServoBusTest, ReadsServoByServoWithoutSyncRead) {
  FakeServoBus bus(kind(), {4, 5});
  ServoBusConfig config = bus_config(kind(), bus.device_path(), {4, 5});
  config.use_sync_read = false;
  ServoBusHardware hw({"a", "b"}, config);
  ASSERT_TRUE(hw.configure());
  JointState state;
  ASSERT_TRUE(hw.read(state));
  EXPECT_EQ(bus.packets(0x82), 0);
  EXPECT_EQ(bus.packets(0x02), 2);
}

TEST_P(ServoBusTest, AServoThatDoesNotAnswerIsNamed) {
  FakeServoBus bus(kind(), {1, 2});
  ServoBusHardware hw({"a", "b", "c"}, bus_config(kind(), bus.device_path(), {1, 2, 9}));
  const HardwareResult r = hw.configure();
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message, HasSubstr("ping: servo id 9 (joint 'c') did not reply within 250 ms"));
  EXPECT_EQ(hw.state(), LifecycleState::kUnconfigured);
}

TEST_P(ServoBusTest, ADroppedReplyFailsThatReadAndTheNextOneRecovers) {
  FakeServoBus bus(kind(), {1, 2});
  ServoBusHardware hw({"a", "b"}, bus_config(kind(), bus.device_path(), {1, 2}));
  ASSERT_TRUE(hw.configure());
  bus.drop_replies(2, 1);
  JointState state;
  const HardwareResult r = hw.read(state);
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message, HasSubstr("sync read: servo id 2 (joint 'b') did not reply"));
  EXPECT_TRUE(hw.read(state));
}

TEST_P(ServoBusTest, ACorruptedReplyIsRejected) {
  FakeServoBus bus(kind(), {1});
  ServoBusHardware hw({"a"}, bus_config(kind(), bus.device_path(), {1}));
  ASSERT_TRUE(hw.configure());
  bus.corrupt_replies(1);
  JointState state;
  const HardwareResult r = hw.read(state);
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message,
              HasSubstr(kind() == ServoBusKind::kDynamixel
                            ? "the reply of servo id 1 (joint 'a') failed its CRC check"
                            : "the reply of servo id 1 (joint 'a') failed its checksum"));
  EXPECT_TRUE(hw.read(state));
}

TEST_P(ServoBusTest, AServoReportingAnErrorIsAFault) {
  FakeServoBus bus(kind(), {1});
  ServoBusHardware hw({"a"}, bus_config(kind(), bus.device_path(), {1}));
  ASSERT_TRUE(hw.configure());
  bus.set_status_error(1, kind() == ServoBusKind::kDynamixel ? dynamixel::kAlertBit : 0x04);
  JointState state;
  const HardwareResult r = hw.read(state);
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message,
              HasSubstr(kind() == ServoBusKind::kDynamixel ? "reports hardware error alert"
                                                           : "reports overheating"));
}

// An adapter that echoes what it sends: its echoes are skipped (the replies behind them are
// read), and where only the echo comes back the error says so, not "input voltage error"
// (what a Feetech echo of a Read would decode as).
TEST_P(ServoBusTest, AnEchoingAdapterIsToldApartFromAServoFault) {
  FakeServoBus bus(kind(), {1, 2});
  bus.echo_requests(true);
  ServoBusHardware hw({"a", "b"}, bus_config(kind(), bus.device_path(), {1, 2}));
  ASSERT_TRUE(hw.configure());
  JointState state;
  ASSERT_TRUE(hw.read(state));
  const auto notices = hw.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_THAT(notices[0], HasSubstr("the adapter echoes what it sends"));
  bus.drop_replies(1, -1);
  bus.drop_replies(2, -1);
  const HardwareResult r = hw.read(state);
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message,
              HasSubstr("servo id 1 (joint 'a') did not reply within 250 ms (only the request's "
                        "own echo came back: TX wired to RX"));
  EXPECT_THAT(r.message, ::testing::Not(HasSubstr("reports")));
}

// An activation that fails part-way (servo 2 silent) leaves no servo on: servo 1, already
// switched on, is switched off again.
TEST_P(ServoBusTest, AFailedActivationLeavesNoServoOn) {
  FakeServoBus bus(kind(), {1, 2});
  ServoBusHardware hw({"a", "b"}, bus_config(kind(), bus.device_path(), {1, 2}));
  ASSERT_TRUE(hw.configure());
  bus.drop_replies(2, -1);
  EXPECT_FALSE(hw.activate());
  EXPECT_EQ(hw.state(), LifecycleState::kInactive);
  EXPECT_EQ(bus.get_register(1, table().torque_enable, 1), 0);
}

TEST_P(ServoBusTest, ACommandBeyondTheServosRangeIsNotWritten) {
  FakeServoBus bus(kind(), {1});
  ServoBusHardware hw({"a"}, bus_config(kind(), bus.device_path(), {1}));
  ASSERT_TRUE(hw.configure());
  ASSERT_TRUE(hw.activate());
  const HardwareResult r = hw.write({3.5});  // 2048 + 2282 counts > 4095
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message, HasSubstr("outside the servo's range [0, 4095]; nothing written"));
  EXPECT_EQ(bus.packets(0x83), 0);
}

TEST_P(ServoBusTest, TheExecutorPlaysOnTheBusAndStopsWhenAServoGoesSilent) {
  FakeServoBus bus(kind(), {1, 2});
  ServoBusHardware hw({"a", "b"}, bus_config(kind(), bus.device_path(), {1, 2}));
  testing::RecordingHardware recorder(hw);
  ASSERT_TRUE(recorder.configure());
  recorder.after_write = [&](std::size_t writes) {
    if (writes == 15) bus.drop_replies(2, -1);  // servo 2 goes silent for good
  };
  ManualClock clock;
  ExecutorConfig config;
  config.rate_hz = 100;
  config.max_attempts = 2;
  config.stop_mode = StopMode::kHold;
  const JointLimits limits{-1.0, 1.0, 2.0, 20.0};
  TrajectoryExecutor executor(recorder, {limits, limits}, config, clock);
  JointTrajectory t;
  t.joint_names = {"a", "b"};
  t.times_s = {0.0, 0.5};
  t.positions.resize(2, 2);
  t.positions << 0.0, 0.0, 0.5, -0.5;
  const ExecutionReport r = executor.run(t);
  EXPECT_EQ(r.outcome, ExecutionOutcome::kBusFault);
  EXPECT_THAT(r.message, HasSubstr("servo id 2 (joint 'b') did not reply"));
  EXPECT_EQ(r.final_state, LifecycleState::kInactive);
  EXPECT_EQ(r.log.rows(), 15u);
  // Torque off reached servo 1; servo 2 could not be told, and the report says so.
  EXPECT_EQ(bus.get_register(1, table().torque_enable, 1), 0);
  EXPECT_THAT(r.events.back().message, HasSubstr("deactivation reported a failure"));
  // What reached the bus matches what the executor commanded.
  const auto goals = bus.sync_written_goals();
  ASSERT_EQ(goals.size(), 15u);
  EXPECT_EQ(goals.back()[0], 2048 + std::llround(recorder.writes.back()[0] / kRadPerCount));
}

INSTANTIATE_TEST_SUITE_P(Buses, ServoBusTest,
                         ::testing::Values(ServoBusKind::kDynamixel, ServoBusKind::kFeetechSts,
                                           ServoBusKind::kFeetechScs),
                         [](const auto& param_info) {
                           switch (param_info.param) {
                             case ServoBusKind::kDynamixel: return std::string("Dynamixel");
                             case ServoBusKind::kFeetechSts: return std::string("FeetechSts");
                             case ServoBusKind::kFeetechScs: return std::string("FeetechScs");
                           }
                           return std::string("Unknown");
                         });

TEST(ServoBusHardware, RejectsBadSettingsAndMissingDevices) {
  EXPECT_THROW(
      ServoBusHardware({"a", "b"}, bus_config(ServoBusKind::kDynamixel, "/dev/null", {1, 1})),
      InputError);
  EXPECT_THROW(ServoBusHardware({"a"}, bus_config(ServoBusKind::kDynamixel, "/dev/null", {1, 2})),
               InputError);
  ServoBusHardware missing({"a"},
                           bus_config(ServoBusKind::kDynamixel, "/dev/ttyJL2P_MISSING", {1}));
  const HardwareResult r = missing.configure();
  EXPECT_FALSE(r);
  EXPECT_THAT(r.message, HasSubstr("/dev/ttyJL2P_MISSING: cannot open the serial port"));
  ServoBusConfig slow = bus_config(ServoBusKind::kDynamixel, "/dev/null", {1});
  slow.baud = 12345;
  ServoBusHardware odd_baud({"a"}, slow);
  EXPECT_THAT(odd_baud.configure().message, HasSubstr("unsupported baud rate 12345"));
  ServoBusHardware not_a_tty({"a"}, bus_config(ServoBusKind::kDynamixel, "/dev/null", {1}));
  EXPECT_THAT(not_a_tty.configure().message, HasSubstr("not a serial port"));
}

TEST(ServoBusConfig, LoadsFromYamlAndChecksLimitsAgainstTheRange) {
  const HardwareConfig c = testing::parse_config(R"(
backend: feetech
feetech: {device: /dev/ttyACM0, baud: 500000, series: scs, control_table: {present_velocity: null}}
joints:
  - {name: a, id: 3, direction: -1, zero_offset: 512, counts_per_revolution: 1024,
     position_range: [0, 1023], limits: {lower: -1, upper: 1, velocity: 2, acceleration: 10}}
)",
                                                 "bus.yaml");
  const ServoBusConfig& bus = servo_bus_config(c);
  EXPECT_EQ(bus.kind, ServoBusKind::kFeetechScs);
  EXPECT_EQ(bus.baud, 500000);
  EXPECT_FALSE(bus.table.present_velocity);
  EXPECT_EQ(bus.table.goal_position, 42);
  EXPECT_EQ(bus.joints[0].id, 3);
  EXPECT_EQ(bus.joints[0].direction, -1);
  EXPECT_EQ(bus.joints[0].max_counts, 1023);
  ManualClock clock;
  EXPECT_EQ(make_hardware(c, clock, false)->describe(), "feetech scs /dev/ttyACM0");
  EXPECT_EQ(make_hardware(c, clock, true)->describe(), "sim");

  const auto error = [](const std::string& text) {
    return testing::config_error(text, "bus.yaml");
  };
  EXPECT_THAT(error("backend: dynamixel\ndynamixel: {device: /dev/x}\n"
                    "joints: [{name: a, id: 1, limits: {lower: -4, upper: 1, velocity: 1, "
                    "acceleration: 5}}]\n"),
              HasSubstr("joints[0].limits: joint 'a': limit -4 rad is -560 counts, outside the "
                        "servo's position_range [0, 4095]"));
  EXPECT_THAT(error("backend: dynamixel\ndynamixel: {device: /dev/x, baud: 1234}\n"
                    "joints: [{name: a, id: 1, limits: {lower: -1, upper: 1, velocity: 1, "
                    "acceleration: 5}}]\n"),
              HasSubstr("dynamixel.baud: unsupported baud rate 1234"));
  EXPECT_THAT(error("backend: dynamixel\ndynamixel: {device: /dev/x}\n"
                    "joints: [{name: a, id: 1, limits: {lower: -1, upper: 1, velocity: 1, "
                    "acceleration: 5}},\n"
                    "         {name: b, id: 1, limits: {lower: -1, upper: 1, velocity: 1, "
                    "acceleration: 5}}]\n"),
              HasSubstr("joints[1].id: servo id 1 is used by two joints"));
  EXPECT_THAT(error("backend: dynamixel\njoints: [{name: a, id: 1, limits: {lower: -1, upper: 1, "
                    "velocity: 1, acceleration: 5}}]\n"),
              HasSubstr("missing required key 'dynamixel'"));
  EXPECT_THAT(error("backend: sim\njoints: [{name: a, id: 1, limits: {lower: -1, upper: 1, "
                    "velocity: 1, acceleration: 5}}]\n"),
              HasSubstr("joints[0].id: unknown key 'id'"));
}

}  // namespace
}  // namespace jl2p::hw
