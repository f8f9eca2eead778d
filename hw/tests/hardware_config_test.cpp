// The hardware config loader: what a valid file gives, and the one-line errors of bad ones.
#include "jl2p/hw/hardware_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "config_error.hpp"
#include "jl2p/retarget/robot_model.hpp"
#include "jl2p/testing/mutations.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::hw {
namespace {

using ::testing::HasSubstr;

HardwareConfig parse(const std::string& text, std::span<const RobotJointLimits> robot = {}) {
  return testing::parse_config(text, "hw.yaml", robot);
}

std::string error_of(const std::string& text, std::span<const RobotJointLimits> robot = {}) {
  return testing::config_error(text, "hw.yaml", robot);
}

const char* kSimConfig = R"(
backend: sim
executor: {rate_hz: 250, tracking_tolerance: 0.1, stop_mode: torque_off, fault_deadline_s: 0.01,
           max_attempts: 2}
sim:
  seed: 7
  noise_stddev: 0.001
  latency_s: 0.004
  faults:
    stuck_joint: {joint: elbow, after_cycles: 10}
    drifting_joint: {joint: shoulder, rate: 0.2, after_cycles: 3}
    stop_answering_after_cycles: 50
    transient_failure: {after_cycles: 5, count: 2}
joints:
  - name: shoulder
    limits: {lower: -1.5, upper: 1.5, velocity: 2.0, acceleration: 10}
    sim: {time_constant_s: 0.03, initial_position: 0.25}
  - name: elbow
    limits: {lower: 0.1, upper: 2.0, velocity: 3.0, acceleration: 15}
)";

TEST(HardwareConfig, ReadsEveryFieldOfASimConfig) {
  const HardwareConfig c = parse(kSimConfig);
  EXPECT_EQ(c.backend, "sim");
  EXPECT_EQ(c.joint_names, (std::vector<std::string>{"shoulder", "elbow"}));
  EXPECT_EQ(c.limits[1].lower, 0.1);
  EXPECT_EQ(c.limits[1].velocity, 3.0);
  EXPECT_EQ(c.executor.rate_hz, 250.0);
  EXPECT_EQ(c.executor.stop_mode, StopMode::kTorqueOff);
  EXPECT_EQ(c.executor.max_attempts, 2);
  EXPECT_EQ(c.sim.seed, 7u);
  EXPECT_EQ(c.sim.latency_s, 0.004);
  EXPECT_EQ(c.sim.joints[0].time_constant_s, 0.03);
  EXPECT_EQ(c.sim.joints[0].initial_position, 0.25);
  EXPECT_EQ(c.sim.joints[0].max_velocity, 2.0);       // defaults to the velocity limit
  EXPECT_EQ(c.sim.joints[1].initial_position, 1.05);  // 0 is outside [0.1, 2]: the middle
  ASSERT_TRUE(c.sim.faults.stuck_joint);
  EXPECT_EQ(c.sim.faults.stuck_joint->joint, 1u);
  ASSERT_TRUE(c.sim.faults.drifting_joint);
  EXPECT_EQ(c.sim.faults.drifting_joint->rate, 0.2);
  EXPECT_EQ(c.sim.faults.stop_answering_after_cycles, 50);
  EXPECT_EQ(c.sim.faults.transient_failure->count, 2);
  EXPECT_FALSE(c.gpio);
}

TEST(HardwareConfig, IntersectsLimitsWithTheRobotsAndChecksNames) {
  JointLimits robot_limits{-1.0, 2.0, 1.5, 10.0};
  const std::vector<RobotJointLimits> robot = {{"shoulder", robot_limits}, {"elbow", robot_limits}};
  const HardwareConfig c = parse(kSimConfig, robot);
  EXPECT_EQ(c.limits[0].lower, -1.0);    // robot tighter
  EXPECT_EQ(c.limits[0].upper, 1.5);     // file tighter
  EXPECT_EQ(c.limits[0].velocity, 1.5);  // robot tighter
  EXPECT_EQ(c.limits[0].acceleration, 10.0);

  const std::vector<RobotJointLimits> other = {{"shoulder", robot_limits}, {"wrist", robot_limits}};
  EXPECT_THAT(error_of(kSimConfig, other),
              HasSubstr("hw.yaml:18:11: joints[1].name: 'elbow' is not a joint of the robot "
                        "(robot joints: shoulder, wrist)"));
}

TEST(HardwareConfig, LimitsMayComeFromTheRobotAlone) {
  const std::vector<RobotJointLimits> robot = {{"a", JointLimits{-1.0, 1.0, 2.0, 10.0}}};
  const HardwareConfig c = parse("backend: sim\njoints: [{name: a}]\n", robot);
  EXPECT_EQ(c.limits[0].upper, 1.0);
  EXPECT_THAT(error_of("backend: sim\njoints: [{name: a}]\n"),
              HasSubstr("joint 'a' needs finite lower and upper position limits"));
  EXPECT_THAT(error_of("backend: sim\njoints: [{name: a, limits: {lower: -1, upper: 1}}]\n"),
              HasSubstr("joints[0].limits: joint 'a' needs a finite velocity limit"));
  // Without an acceleration limit the executor could not bound the commands' acceleration.
  EXPECT_THAT(
      error_of("backend: sim\njoints: [{name: a, limits: {lower: -1, upper: 1, velocity: 1}}]\n"),
      HasSubstr("hw.yaml:2:28: joints[0].limits: joint 'a' needs a finite acceleration limit"));
  const std::vector<RobotJointLimits> no_acceleration = {{"a", JointLimits{-1.0, 1.0, 2.0}}};
  EXPECT_THAT(error_of("backend: sim\njoints: [{name: a}]\n", no_acceleration),
              HasSubstr("needs a finite acceleration limit (rad/s^2), here or in the robot model"));
}

// What `jl2p run` simulates without a hardware config: the robot's own joints and limits, the
// default executor and sim settings; a joint without finite limits is one error naming it.
TEST(HardwareConfig, SimulatesARobotsOwnJoints) {
  const std::vector<RobotJointLimits> robot = {{"a", JointLimits{-1.0, 1.0, 2.0, 10.0}},
                                               {"b", JointLimits{0.5, 2.0, 1.0, 5.0}}};
  const HardwareConfig c = simulated_robot(robot, "two");
  EXPECT_EQ(c.backend, "sim");
  EXPECT_EQ(c.joint_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(c.limits[1].lower, 0.5);
  EXPECT_EQ(c.limits[1].acceleration, 5.0);
  ASSERT_EQ(c.sim.joints.size(), 2u);
  EXPECT_EQ(c.sim.joints[1].initial_position, 0.5);  // 0 clamped into the limits
  EXPECT_EQ(c.sim.joints[0].max_velocity, 2.0);
  EXPECT_EQ(c.executor.rate_hz, ExecutorConfig{}.rate_hz);
  const std::vector<RobotJointLimits> continuous = {{"wheel", JointLimits{}}};
  try {
    simulated_robot(continuous, "rover");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the sim of robot 'rover': robot joint 'wheel' has no finite"));
  }
}

TEST(HardwareConfig, ErrorsNameTheFileLineAndKey) {
  EXPECT_THAT(error_of("backend: warp\njoints: []\n"),
              HasSubstr("hw.yaml:1:10: backend: unknown backend 'warp'"));
  EXPECT_THAT(error_of("backend: sim\njoints: []\n"),
              HasSubstr("joints: needs at least one joint"));
  EXPECT_THAT(error_of("backend: sim\nexecutor: {rate_hz: 0}\njoints: [{name: a}]\n"),
              HasSubstr("hw.yaml:2:11: executor: rate_hz must be in [10, 2000] Hz, got 0"));
  EXPECT_THAT(error_of("backend: sim\nexecutor: {stop_mode: brake}\njoints: [{name: a}]\n"),
              HasSubstr("executor.stop_mode: unknown stop_mode 'brake'"));
  EXPECT_THAT(error_of("backend: sim\njoints:\n  - {name: a, limits: {lower: 1, upper: -1, "
                       "velocity: 1, acceleration: 5}}\n"),
              HasSubstr("lower limit 1 is above upper limit -1"));
  EXPECT_THAT(
      error_of("backend: sim\njoints:\n  - {name: a, limits: {lower: .nan, upper: 1, "
               "velocity: 1, acceleration: 5}}\n"),
      HasSubstr("hw.yaml:3:31: joints[0].limits.lower: expected a finite number, got '.nan'"));
  EXPECT_THAT(
      error_of(
          "backend: sim\njoints:\n  - {name: a, limits: {lower: -1, upper: 1, veloctiy: 1}}\n"),
      HasSubstr("joints[0].limits.veloctiy: unknown key 'veloctiy'"));
  EXPECT_THAT(
      error_of("backend: sim\njoints:\n  - {name: a, limits: {lower: -1, upper: 1, velocity: 1, "
               "acceleration: 5}}\n"
               "  - {name: a, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}\n"),
      HasSubstr("joints[1].name: joint 'a' appears twice"));
  EXPECT_THAT(
      error_of(
          "backend: sim\nsim: {faults: {stuck_joint: {joint: b, after_cycles: 1}}}\n"
          "joints: [{name: a, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}]\n"),
      HasSubstr("sim.faults.stuck_joint.joint: unknown joint 'b' (joints: a)"));
  EXPECT_THAT(
      error_of("backend: sim\njoints: [{name: a, limits: {lower: -1, upper: 1, velocity: 1, "
               "acceleration: 5},"
               " sim: {initial_position: 3}}]\n"),
      HasSubstr("joints[0].sim.initial_position: must be within the joint's limits [-1, 1]"));
  EXPECT_THAT(
      error_of(
          "backend: sim\ngpio: {chip: gpiochip0}\n"
          "joints: [{name: a, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}]\n"),
      HasSubstr("gpio: gpio needs an enable or an estop line"));
}

TEST(HardwareConfig, LoadsAFileAndMakesTheSim) {
  jl2p::testing::TempDir dir;
  {
    std::ofstream out(dir / "sim.yaml");
    out << kSimConfig;
  }
  const HardwareConfig c = load_hardware_config(dir / "sim.yaml");
  EXPECT_NE(c.source.find("sim.yaml"), std::string::npos);
  ManualClock clock;
  auto hw = make_hardware(c, clock, false);
  EXPECT_EQ(hw->describe(), "sim");
  EXPECT_EQ(hw->joint_names(), c.joint_names);
  EXPECT_EQ(make_safety_io(c, false), nullptr);
  EXPECT_THROW(load_hardware_config(dir / "missing.yaml"), InputError);
}

TEST(HardwareConfig, ReadsGpioLines) {
  const HardwareConfig c = parse(
      "backend: sim\ngpio: {chip: gpiochip3, enable: {offset: 17}, estop: {offset: 27, active_low: "
      "true}}\n"
      "joints: [{name: a, limits: {lower: -1, upper: 1, velocity: 1, acceleration: 5}}]\n");
  ASSERT_TRUE(c.gpio);
  EXPECT_EQ(c.gpio->chip, "gpiochip3");
  EXPECT_EQ(c.gpio->enable->offset, 17u);
  EXPECT_FALSE(c.gpio->enable->active_low);
  EXPECT_TRUE(c.gpio->estop->active_low);
  EXPECT_EQ(make_safety_io(c, true), nullptr);  // dry runs never touch GPIO
}

}  // namespace
}  // namespace jl2p::hw

namespace jl2p::hw {
namespace {

// Every shipped example under config/hardware/ loads and makes its backend (a dry run for the
// ones that need a real bus).
TEST(HardwareConfig, EveryShippedConfigLoads) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(JL2P_HARDWARE_CONFIG_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const HardwareConfig config = load_hardware_config(entry.path());
    ManualClock clock;
    auto hw = make_hardware(config, clock, true);
    EXPECT_EQ(hw->joint_names(), config.joint_names);
    ++loaded;
  }
  EXPECT_GE(loaded, 2);
}

}  // namespace
}  // namespace jl2p::hw

namespace jl2p::hw {
namespace {

TEST(HardwareConfig, TheSo100ServosMatchTheSo100RobotModel) {
  const RobotModel robot = load_robot_model(std::string(JL2P_ROBOTS_DIR) + "/so100_arm.yaml");
  const auto joints = robot_joint_limits(robot);
  const HardwareConfig c =
      load_hardware_config(std::string(JL2P_HARDWARE_CONFIG_DIR) + "/so100_feetech.yaml", joints);
  EXPECT_EQ(c.backend, "feetech");
  ASSERT_EQ(c.joint_names.size(), 5u);
  for (std::size_t j = 0; j < c.joint_names.size(); ++j) {
    const auto it = std::find_if(joints.begin(), joints.end(),
                                 [&](const auto& r) { return r.name == c.joint_names[j]; });
    ASSERT_NE(it, joints.end());
    EXPECT_GE(c.limits[j].lower, it->limits.lower);
    EXPECT_LE(c.limits[j].upper, it->limits.upper);
    EXPECT_LE(c.limits[j].velocity, it->limits.velocity);
  }
}

// Mutants of every shipped hardware config are parsed or refused with an InputError, never a
// crash or another exception.
TEST(HardwareConfig, MutantsOfTheShippedConfigsAreReadOrRefused) {
  std::size_t mutants = 0;
  for (const auto& entry : std::filesystem::directory_iterator(JL2P_HARDWARE_CONFIG_DIR)) {
    const std::string seed = read_file(entry.path());
    for (const std::string& mutant : jl2p::testing::mutations_of(seed, 150, mutants)) {
      ++mutants;
      try {
        (void)parse_hardware_config(YamlNode::load_string(mutant, entry.path().filename()));
      } catch (const InputError&) {
      }
    }
  }
  EXPECT_GE(mutants, 600u);
}

}  // namespace
}  // namespace jl2p::hw
