// HardwareSession, check_hardware and play_trajectory: what `jl2p run`, the ROS node,
// `jl2p hw check` and `jl2p hw run` do with the hardware.
#include "jl2p/hw/hardware_session.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "config_error.hpp"
#include "fake_servo_bus.hpp"
#include "jl2p/util/error.hpp"
#include "limit_breach.hpp"
#include "recording_hardware.hpp"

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
  const std::string text =
      "backend: dynamixel\ndynamixel: {device: " + bus.device_path() +
      ", reply_timeout_s: 0.5}\njoints:\n"
      "  - {name: a, id: 1, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n"
      "  - {name: b, id: 2, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n";
  const HardwareCheck check = check_hardware(testing::parse_config(text, "dxl.yaml"), false);
  EXPECT_FALSE(check.ok);
  EXPECT_EQ(check.message, "dynamixel " + bus.device_path() +
                               ": joint 'b' is outside its limits: nothing would move");
  ASSERT_EQ(check.joints.size(), 2u);
  EXPECT_TRUE(check.joints[0].within_limits);
  EXPECT_FALSE(check.joints[1].within_limits);
  EXPECT_EQ(bus.get_register(1, 64, 1), 0);  // a check never enables torque

  const std::string missing =
      "backend: dynamixel\ndynamixel: {device: /dev/ttyJL2P_NONE}\njoints:\n"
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

  const std::string missing =
      "backend: dynamixel\ndynamixel: {device: /dev/ttyJL2P_NONE}\njoints:\n"
      "  - {name: a, id: 1, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n";
  const HardwareConfig dxl = testing::parse_config(missing, "dxl.yaml");
  EXPECT_THROW(play_trajectory(dxl, two_steps({"zz"}), false), InputError);
  // A bus that cannot be opened is one error naming the backend, before anything moves.
  try {
    play_trajectory(dxl, two_steps({"a"}), false);
    ADD_FAILURE() << "no error";
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("dynamixel /dev/ttyJL2P_NONE"));
    EXPECT_THAT(e.what(), HasSubstr("could not configure"));
  }
}

// The session of `jl2p run` and the ROS node: nothing moves before open(); commands continue
// from where the last one left the robot; joint reads answer between and during commands.
TEST(HardwareSession, MovesOnlyOnceOpenedAndContinuesFromTheLastCommand) {
  HardwareSession session(testing::parse_config(kTwoJoints, "sim.yaml"), true);
  EXPECT_EQ(session.backend(), "sim");
  EXPECT_THROW(session.execute(two_steps({"a", "b"})), RuntimeError);
  EXPECT_THROW(session.check_fits(two_steps({"zz"})), InputError);
  session.open();
  session.open();  // once: the second call does nothing
  EXPECT_DOUBLE_EQ(session.read_joints().positions.at(0), 0.5);
  const ExecutionReport first = session.execute(two_steps({"a", "b"}));
  ASSERT_TRUE(first.completed()) << first.message;
  EXPECT_EQ(first.final_state, LifecycleState::kActive);  // stop_mode hold: the servos hold
  EXPECT_NEAR(session.read_joints().positions.at(0), 0.25, 1e-3);
  const ExecutionReport second = session.execute(two_steps({"a"}));
  EXPECT_TRUE(second.completed()) << second.message;
  // The end of the session switches the drives off; nothing moves after it.
  session.close();
  EXPECT_EQ(session.state(), LifecycleState::kInactive);
  EXPECT_THROW(session.execute(two_steps({"a"})), RuntimeError);
  EXPECT_THROW(session.open(), RuntimeError);
}

// A config the executor cannot run is refused when the session is built, before anything opens.
TEST(HardwareSession, RefusesABadExecutorConfigBeforeOpening) {
  HardwareConfig config = testing::parse_config(kTwoJoints, "sim.yaml");
  config.executor.rate_hz = 5.0;  // below kMinRateHz
  EXPECT_THROW(HardwareSession(config, true), InputError);
}

// Every shipped hardware config, dry run (its sim, its limits, its executor settings and, in
// sim_faults.yaml, its injected faults), with limiting allowed: random trajectories sampled at
// 1 Hz to 1 kHz, with steps, spikes and jumps from the start pose far outside the limits, never
// make a command beyond the position, velocity or acceleration limits.
TEST(HardwareSession, EveryShippedConfigKeepsItsLimitsOnAnyTrajectory) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int configs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(JL2P_HARDWARE_CONFIG_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    HardwareConfig config = load_hardware_config(entry.path());
    config.executor.allow_limiting = true;
    ++configs;
    long commands = 0;
    for (int trial = 0; trial < 30; ++trial) {
      JointTrajectory t;
      t.joint_names = config.joint_names;
      const int steps = 2 + static_cast<int>(unit(rng) * 30);
      const double period = std::pow(10.0, -3.0 * unit(rng));
      const auto joints = static_cast<Eigen::Index>(config.joint_names.size());
      t.positions.resize(steps, joints);
      for (int k = 0; k < steps; ++k) {
        t.times_s.push_back(k * period);
        for (Eigen::Index j = 0; j < joints; ++j) {
          const JointLimits& l = config.limits[static_cast<std::size_t>(j)];
          const double span = l.upper - l.lower;
          const bool hold = k > 0 && unit(rng) < 0.5;
          t.positions(k, j) =
              hold ? t.positions(k - 1, j) : l.lower - span + 3.0 * span * unit(rng);
        }
      }
      ManualClock clock;
      const auto sim = make_hardware(config, clock, true);
      testing::RecordingHardware recorder(*sim);
      ASSERT_TRUE(recorder.configure());
      TrajectoryExecutor executor(recorder, config.limits, config.executor, clock);
      const ExecutionReport r = executor.run(t);
      ASSERT_EQ(testing::limit_breach(recorder.writes, r.start_positions, config.limits,
                                      1.0 / config.executor.rate_hz),
                "")
          << "trial " << trial << ": " << to_string(r.outcome) << ": " << r.message;
      commands += static_cast<long>(recorder.writes.size());
    }
    EXPECT_GT(commands, 1000);
  }
  EXPECT_EQ(configs, 5);
}

}  // namespace
}  // namespace jl2p::hw
