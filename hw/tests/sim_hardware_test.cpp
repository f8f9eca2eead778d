// The sim backend: exact first-order dynamics under a velocity limit, latency, seeded noise,
// injected faults, and the lifecycle rules every backend shares.
#include "sim/sim_hardware.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "jl2p/util/error.hpp"

namespace jl2p::hw {
namespace {

SimConfig one_joint(double tau, double vmax, double initial = 0.0) {
  SimConfig config;
  config.joints = {SimJointParams{tau, vmax, initial}};
  return config;
}

struct Rig {
  explicit Rig(SimConfig config) : sim({"j"}, std::move(config), clock) {
    EXPECT_TRUE(sim.configure());
    EXPECT_TRUE(sim.activate());
  }
  double read_at(double t) {
    clock.sleep_until_s(t);
    JointState state;
    const HardwareResult r = sim.read(state);
    EXPECT_TRUE(r) << r.message;
    return state.positions.at(0);
  }
  ManualClock clock;
  SimHardware sim;
};

TEST(SimHardware, SmallStepFollowsTheFirstOrderResponseExactly) {
  Rig rig(one_joint(0.1, 10.0));  // band vmax * tau = 1 rad: a 0.5 rad step never saturates
  ASSERT_TRUE(rig.sim.write({0.5}));
  EXPECT_NEAR(rig.read_at(0.1), 0.5 * (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(rig.read_at(0.3), 0.5 * (1.0 - std::exp(-3.0)), 1e-12);
}

TEST(SimHardware, LargeStepMovesAtTheVelocityLimitThenSettles) {
  Rig rig(one_joint(0.05, 1.0));  // band 0.05 rad
  ASSERT_TRUE(rig.sim.write({1.0}));
  EXPECT_NEAR(rig.read_at(0.5), 0.5, 1e-12);  // saturated: 1 rad/s
  JointState state;
  ASSERT_TRUE(rig.sim.read(state));
  ASSERT_EQ(state.velocities.size(), 1u);
  EXPECT_DOUBLE_EQ(state.velocities[0], 1.0);
  // Saturated until the error is 0.05 (t = 0.95 s), then exponential.
  EXPECT_NEAR(rig.read_at(0.95 + 0.05), 1.0 - 0.05 * std::exp(-1.0), 1e-12);
}

TEST(SimHardware, ResultDoesNotDependOnHowOftenItIsRead) {
  Rig often(one_joint(0.03, 0.8));
  Rig once(one_joint(0.03, 0.8));
  ASSERT_TRUE(often.sim.write({0.7}));
  ASSERT_TRUE(once.sim.write({0.7}));
  for (int i = 1; i <= 100; ++i) often.read_at(0.01 * i);
  EXPECT_NEAR(often.read_at(1.0), once.read_at(1.0), 1e-12);
}

TEST(SimHardware, LatencyDelaysTheCommand) {
  SimConfig config = one_joint(0.0, 1.0);
  config.latency_s = 0.2;
  Rig rig(config);
  ASSERT_TRUE(rig.sim.write({1.0}));
  EXPECT_EQ(rig.read_at(0.2), 0.0);
  EXPECT_NEAR(rig.read_at(0.5), 0.3, 1e-12);
}

TEST(SimHardware, NoiseIsSeededAndReproducible) {
  SimConfig config = one_joint(0.02, 1.0);
  config.noise_stddev = 0.01;
  config.seed = 42;
  Rig a(config), b(config);
  config.seed = 43;
  Rig c(config);
  double sum_sq = 0.0;
  bool differs_from_other_seed = false;
  for (int i = 1; i <= 200; ++i) {
    const double va = a.read_at(0.01 * i);
    EXPECT_EQ(va, b.read_at(0.01 * i));
    if (va != c.read_at(0.01 * i)) differs_from_other_seed = true;
    sum_sq += va * va;
  }
  EXPECT_TRUE(differs_from_other_seed);
  EXPECT_NEAR(std::sqrt(sum_sq / 200.0), 0.01, 0.003);  // sample stddev of 200 draws
}

TEST(SimHardware, TorqueOffFreezesTheJoints) {
  Rig rig(one_joint(0.0, 1.0));
  ASSERT_TRUE(rig.sim.write({1.0}));
  EXPECT_NEAR(rig.read_at(0.25), 0.25, 1e-12);
  ASSERT_TRUE(rig.sim.deactivate());
  EXPECT_NEAR(rig.read_at(1.0), 0.25, 1e-12);
}

TEST(SimHardware, StopsAnsweringAfterTheConfiguredCycles) {
  SimConfig config = one_joint(0.02, 1.0);
  config.faults.stop_answering_after_cycles = 3;
  Rig rig(config);
  JointState state;
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(rig.sim.read(state));
  const HardwareResult r = rig.sim.read(state);
  EXPECT_FALSE(r);
  EXPECT_NE(r.message.find("stopped answering"), std::string::npos) << r.message;
  EXPECT_FALSE(rig.sim.write({0.0}));
  EXPECT_FALSE(rig.sim.deactivate());
  EXPECT_EQ(rig.sim.state(), LifecycleState::kInactive);  // never believed active afterwards
}

TEST(SimHardware, TransientFailureRecovers) {
  SimConfig config = one_joint(0.02, 1.0);
  config.faults.transient_failure = SimFaults::Transient{1, 2};
  Rig rig(config);
  JointState state;
  EXPECT_TRUE(rig.sim.read(state));
  EXPECT_FALSE(rig.sim.read(state));
  EXPECT_FALSE(rig.sim.read(state));
  EXPECT_TRUE(rig.sim.read(state));
}

TEST(SimHardware, StuckJointNoLongerFollows) {
  SimConfig config = one_joint(0.0, 1.0);
  config.faults.stuck_joint = SimFaults::Stuck{0, 1};
  Rig rig(config);
  ASSERT_TRUE(rig.sim.write({1.0}));
  const double at_fault = rig.read_at(0.1);  // read 1: still moving up to here
  EXPECT_NEAR(at_fault, 0.1, 1e-12);
  EXPECT_NEAR(rig.read_at(0.5), 0.1, 1e-12);
}

TEST(SimHardware, DriftingJointCreepsAway) {
  SimConfig config = one_joint(0.01, 1.0);
  config.faults.drifting_joint = SimFaults::Drift{0, 0.5, 1};
  Rig rig(config);
  EXPECT_NEAR(rig.read_at(0.1), 0.0, 1e-12);
  EXPECT_NEAR(rig.read_at(1.1), 0.5, 1e-9);  // commanded 0, measured drifts 0.5 rad/s
}

TEST(HardwareInterface, EnforcesTheLifecycle) {
  ManualClock clock;
  SimConfig config;
  config.joints = {SimJointParams{}, SimJointParams{}};
  SimHardware sim({"a", "b"}, config, clock);
  JointState state;
  EXPECT_FALSE(sim.read(state));
  EXPECT_FALSE(sim.activate());
  const HardwareResult early = sim.write({0.0, 0.0});
  EXPECT_FALSE(early);
  EXPECT_NE(early.message.find("write needs the hardware active, but it is unconfigured"),
            std::string::npos)
      << early.message;
  ASSERT_TRUE(sim.configure());
  EXPECT_FALSE(sim.configure());
  EXPECT_FALSE(sim.write({0.0, 0.0}));  // configured is not active
  ASSERT_TRUE(sim.activate());
  EXPECT_FALSE(sim.write({0.0}));  // wrong size
  EXPECT_FALSE(sim.write({0.0, std::nan("")}));
  EXPECT_TRUE(sim.write({0.1, 0.2}));
  EXPECT_EQ(sim.active_command(), (std::vector<double>{0.1, 0.2}));
  ASSERT_TRUE(sim.deactivate());
  EXPECT_EQ(sim.state(), LifecycleState::kInactive);
}

TEST(SimHardware, RejectsInvalidParameters) {
  ManualClock clock;
  EXPECT_THROW(SimHardware({"a"}, SimConfig{}, clock), InputError);
  EXPECT_THROW(SimHardware({"a"}, one_joint(-1.0, 1.0), clock), InputError);
  EXPECT_THROW(SimHardware({"a"}, one_joint(0.1, 0.0), clock), InputError);
  SimConfig bad_fault = one_joint(0.1, 1.0);
  bad_fault.faults.stuck_joint = SimFaults::Stuck{3, 0};
  EXPECT_THROW(SimHardware({"a"}, bad_fault, clock), InputError);
}

}  // namespace
}  // namespace jl2p::hw
