#include "jl2p/trajectory/limit_bounds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "limit_check.hpp"

namespace jl2p {
namespace {

TEST(LimitBounds, BrakingDistanceIsTheSumOfTheBrakingSteps) {
  // From 1 rad/s at 10 rad/s^2, dt 0.01: speeds 0.9, 0.8, ..., 0.1 then stop.
  EXPECT_NEAR(braking_distance(1.0, 10.0, 0.01), 0.01 * 4.5, 1e-12);
  EXPECT_EQ(braking_distance(0.05, 10.0, 0.01), 0.0);
  EXPECT_EQ(braking_distance(-1.0, 10.0, 0.01), 0.0);
}

TEST(LimitBounds, BoundsHoldAtTheLimitsAndLeaveRoomToBrake) {
  const JointLimits l{-1.0, 1.0, 2.0, 10.0};
  const double dt = 0.01;
  // Standing still in the middle: the acceleration box is the narrowest.
  StepBounds b = step_bounds(l, 0.0, 0.0, dt);
  EXPECT_NEAR(b.upper, 10.0 * dt * dt, 1e-9);
  EXPECT_NEAR(b.lower, -10.0 * dt * dt, 1e-9);
  // At full speed towards the upper limit, just far enough away to stop: only braking is left.
  const double v = 2.0;
  const double q = 1.0 - braking_distance(v, 10.0, dt) - v * dt;
  b = step_bounds(l, q, v, dt);
  EXPECT_LE(b.upper, q + v * dt + 1e-12);
  EXPECT_GE(b.upper, b.lower);
  // Sitting on the limit: cannot go past it.
  b = step_bounds(l, 1.0, 0.0, dt);
  EXPECT_EQ(b.upper, 1.0);
}

TEST(LimitBounds, ApproachSpeedCoversExactlyTheDistance) {
  const double a = 10.0;
  const double dt = 0.01;
  // One step at v then braking by a dt a step: the whole path is the distance given.
  for (const double d : {1e-6, 5e-4, 1e-3, 0.0123, 0.5, 3.0}) {
    const double v = approach_speed(d, a, dt);
    EXPECT_NEAR(v * dt + braking_distance(v, a, dt), d, 1e-12 + 1e-9 * d) << d;
    EXPECT_LE(v * dt, d + 1e-15) << d;  // never past the target in the first step
  }
  EXPECT_EQ(approach_speed(0.0, a, dt), 0.0);
  EXPECT_EQ(approach_speed(-1.0, a, dt), 0.0);
  EXPECT_DOUBLE_EQ(approach_speed(0.3, std::numeric_limits<double>::infinity(), dt), 30.0);
}

// Tracking a target that jumps: the joint gets there within its limits, and stops on it.
TEST(LimitBounds, TrackStepReachesAStandingTargetWithoutOvershoot) {
  const JointLimits l{-1.0, 1.0, 2.0, 10.0};
  const double dt = 0.005;
  double q = -0.5;
  double v = 0.0;
  double highest = q;
  int k = 0;
  for (; k < 2000 && !(q == 0.7 && v == 0.0); ++k) {
    const double next = track_step(l, q, v, 0.7, 0.0, dt);
    const double velocity = (next - q) / dt;
    ASSERT_LE(std::abs(velocity), l.velocity * (1 + 1e-9)) << k;
    ASSERT_LE(std::abs(velocity - v), l.acceleration * dt * (1 + 1e-9)) << k;
    q = next;
    v = velocity;
    highest = std::max(highest, q);
  }
  EXPECT_EQ(q, 0.7);
  EXPECT_LE(highest, 0.7);
  // 1.2 rad at 2 rad/s, 0.2 s to reach full speed and 0.2 s to stop: about 0.8 s.
  EXPECT_NEAR(k * dt, 0.8, 0.03);
  // A target moving within the limits is followed exactly.
  q = 0.0;
  v = 0.0;
  for (int i = 1; i < 200; ++i) {
    const double target = 0.1 * std::sin(i * dt * 3.0) * std::sin(i * dt * 3.0);
    const double previous = 0.1 * std::sin((i - 1) * dt * 3.0) * std::sin((i - 1) * dt * 3.0);
    const double next = track_step(l, q, v, target, (target - previous) / dt, dt);
    ASSERT_EQ(next, target) << i;
    v = (next - q) / dt;
    q = next;
  }
}

// Any choice inside the bounds, step after step, stays within all limits: random choices,
// always the highest, always the lowest, and flipping between the two (the worst chatter).
TEST(LimitBounds, EveryPathThroughTheBoundsIsWithinLimits) {
  std::mt19937 rng(42);
  const std::vector<JointLimits> limits = {
      {-1.0, 1.0, 2.0, 10.0}, {0.0, 0.05, 0.1, 1.0}, {-3.0, -2.9, 5.0, 100.0}};
  for (const double dt : {0.001, 0.01, 0.08}) {
    for (int policy = 0; policy < 4; ++policy) {
      JointTrajectory t;
      t.joint_names = {"a", "b", "c"};
      const int steps = 600;
      t.positions.resize(steps, 3);
      for (int k = 0; k < steps; ++k) t.times_s.push_back(k * dt);
      for (int j = 0; j < 3; ++j) {
        const JointLimits& l = limits[static_cast<std::size_t>(j)];
        double q = 0.5 * (l.lower + l.upper);
        double v = 0.0;
        t.positions(0, j) = q;
        for (int k = 1; k < steps; ++k) {
          const StepBounds b = step_bounds(l, q, v, dt);
          ASSERT_LE(b.lower, b.upper);
          double next = 0;
          switch (policy) {
            case 0: next = std::uniform_real_distribution<double>(b.lower, b.upper)(rng); break;
            case 1: next = b.upper; break;
            case 2: next = b.lower; break;
            default: next = (k / 7) % 2 ? b.upper : b.lower; break;
          }
          v = (next - q) / dt;
          q = next;
          t.positions(k, j) = q;
        }
      }
      EXPECT_TRUE(testing::within_limits(t, limits)) << "dt " << dt << " policy " << policy;
    }
  }
}

}  // namespace
}  // namespace jl2p
