#include "jl2p/trajectory/resample.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>

#include <random>

#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/stop_signal.hpp"

#include "hermite.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/trajectory/limit_bounds.hpp"
#include "limit_check.hpp"

namespace jl2p {
namespace {

// Knots at 12.5 Hz chattering between the extremes of their step bounds (the worst case a
// limit-keeping IK can produce), standing still at both ends.
JointTrajectory chattering_knots(const std::vector<JointLimits>& limits, double dt, unsigned seed) {
  std::mt19937 rng(seed);
  JointTrajectory t;
  t.limits = limits;
  const int steps = 120;
  for (std::size_t j = 0; j < limits.size(); ++j) t.joint_names.push_back("j" + std::to_string(j));
  t.positions.resize(steps, static_cast<Eigen::Index>(limits.size()));
  for (int k = 0; k < steps; ++k) t.times_s.push_back(k * dt);
  for (std::size_t j = 0; j < limits.size(); ++j) {
    const JointLimits& l = limits[j];
    double q = l.lower + 0.3 * (l.upper - l.lower), v = 0;
    const auto col = static_cast<Eigen::Index>(j);
    t.positions(0, col) = q;
    for (int k = 1; k < steps; ++k) {
      const StepBounds b = step_bounds(l, q, v, dt);
      double next = std::bernoulli_distribution(0.5)(rng) ? b.upper : b.lower;
      if (k >= steps - 40) next = braking_step(l, q, v, dt);  // come to rest
      v = (next - q) / dt;
      q = next;
      t.positions(k, col) = q;
    }
  }
  return t;
}

TEST(Resample, EverySampleAndEveryDifferenceStaysWithinLimits) {
  const std::vector<JointLimits> limits = {{-1.0, 1.0, 2.0, 10.0}, {0.0, 0.05, 0.1, 1.0}};
  for (unsigned seed = 0; seed < 5; ++seed) {
    const JointTrajectory knots = chattering_knots(limits, 0.08, seed);
    ASSERT_TRUE(testing::within_limits(knots, limits));
    for (const auto& [rate, degree] :
         {std::pair{100.0, SplineDegree::kCubic}, std::pair{333.0, SplineDegree::kCubic},
          std::pair{10.0, SplineDegree::kCubic}, std::pair{100.0, SplineDegree::kQuadratic},
          std::pair{10.0, SplineDegree::kQuadratic}}) {
      const JointTrajectory out = resample_within_limits(knots, rate, degree);
      EXPECT_TRUE(testing::within_limits(out, limits))
          << "rate " << rate << " seed " << seed << " degree " << static_cast<int>(degree);
      for (Eigen::Index j = 0; j < 2; ++j) {
        const JointLimits& l = limits[static_cast<std::size_t>(j)];
        EXPECT_LE(out.velocities.col(j).cwiseAbs().maxCoeff(), l.velocity);
        EXPECT_LE(out.accelerations.col(j).cwiseAbs().maxCoeff(), l.acceleration);
      }
    }
  }
}

TEST(Resample, StartsAndEndsOnTheKnotsAndStaysClose) {
  const std::vector<JointLimits> limits = {{-1.0, 1.0, 2.0, 10.0}};
  const double dt = 0.08;
  const JointTrajectory knots = chattering_knots(limits, dt, 9);
  const JointTrajectory out = resample_within_limits(knots, 100.0);
  EXPECT_DOUBLE_EQ(out.times_s[1], 0.01);
  EXPECT_NEAR(out.duration_s(), (knots.step_count() + 1) * dt, 1e-9);  // two knot periods longer
  EXPECT_NEAR(out.positions(0, 0), knots.positions(0, 0), 1e-12);
  EXPECT_NEAR(out.positions(out.step_count() - 1, 0), knots.positions(knots.step_count() - 1, 0),
              1e-12);
  EXPECT_NEAR(out.velocities(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(out.accelerations(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(out.velocities(out.step_count() - 1, 0), 0.0, 1e-12);
  EXPECT_NEAR(out.accelerations(out.step_count() - 1, 0), 0.0, 1e-9);
  // One knot period late, within acceleration * dt^2 / 6 of each knot.
  for (int k = 0; k < knots.step_count(); ++k) {
    const int s = static_cast<int>(std::lround((k + 1) * dt * 100.0));
    EXPECT_NEAR(out.positions(s, 0), knots.positions(k, 0), 10.0 * dt * dt / 6.0 + 1e-12) << k;
  }
  out.validate("resampled");
  // A rate that does not divide the curve's length: the last sample still holds the last knot,
  // at rest, and the samples stay within the limits.
  const JointTrajectory odd = resample_within_limits(knots, 30.0);
  EXPECT_GE(odd.duration_s(), (knots.step_count() + 1) * dt - 1e-9);
  EXPECT_NEAR(odd.positions(odd.step_count() - 1, 0), knots.positions(knots.step_count() - 1, 0),
              1e-12);
  EXPECT_NEAR(odd.velocities(odd.step_count() - 1, 0), 0.0, 1e-12);
  EXPECT_TRUE(testing::within_limits(odd, limits));
}

// The curve is C2: a controller's quintic through the samples' positions, velocities and
// accelerations redraws it exactly where the sample period divides the knot period, so it stays
// within the velocity and acceleration limits between the samples too.
TEST(Resample, AQuinticThroughTheSamplesStaysWithinTheLimitsBetweenThem) {
  const std::vector<JointLimits> limits = {{-1.0, 1.0, 2.0, 10.0}};
  const double dt = 0.08;
  const JointTrajectory knots = chattering_knots(limits, dt, 4);
  for (const double rate : {12.5, 50.0, 100.0, 200.0}) {
    const JointTrajectory out = resample_within_limits(knots, rate);
    double worst_velocity = 0.0, worst_acceleration = 0.0, worst_jump = 0.0;
    for (int s = 0; s + 1 < out.step_count(); ++s) {
      const Eigen::Vector3d from(out.positions(s, 0), out.velocities(s, 0),
                                 out.accelerations(s, 0));
      const Eigen::Vector3d to(out.positions(s + 1, 0), out.velocities(s + 1, 0),
                               out.accelerations(s + 1, 0));
      for (int k = 0; k <= 16; ++k) {
        const Eigen::Vector3d q = testing::quintic_hermite(from, to, 1.0 / rate, k / 16.0);
        worst_velocity = std::max(worst_velocity, std::abs(q[1]));
        worst_acceleration = std::max(worst_acceleration, std::abs(q[2]));
      }
      worst_jump = std::max(worst_jump, std::abs(to[2] - from[2]));
    }
    EXPECT_LE(worst_velocity, 2.0 * (1 + 1e-9)) << rate;
    EXPECT_LE(worst_acceleration, 10.0 * (1 + 1e-9)) << rate;
    // Continuous acceleration: between two samples it changes by at most the change between
    // two knots' second differences over the part of a knot period between them.
    EXPECT_LE(worst_jump, 2.0 * 10.0 / (rate * dt) * (1 + 1e-9)) << rate;
  }
}

TEST(Resample, RefusesUnevenTimesAndMovingEnds) {
  const std::vector<JointLimits> limits = {{-1.0, 1.0, 2.0, 10.0}};
  JointTrajectory knots = chattering_knots(limits, 0.08, 1);
  knots.times_s[5] += 0.01;
  EXPECT_THAT(testing::input_error_of([&] { resample_within_limits(knots, 100.0); }),
              ::testing::HasSubstr("steps are not evenly spaced"));
  knots = chattering_knots(limits, 0.08, 1);
  knots.positions(knots.step_count() - 1, 0) += 0.1;
  EXPECT_THAT(testing::input_error_of([&] { resample_within_limits(knots, 100.0); }),
              ::testing::HasSubstr("does not start and end standing still"));
  EXPECT_THAT(testing::input_error_of(
                  [&] { resample_within_limits(chattering_knots(limits, 0.08, 1), 0.0); }),
              ::testing::HasSubstr("rate_hz: must be a positive number"));
}

// A Ctrl-C inside a command's StopScope reaches the resampler and the trajectory writers (the
// long phases after the IK): they stop with Interrupted, naming the phase.
TEST(Resample, AStopRequestEndsResamplingAndWriting) {
  const std::vector<JointLimits> limits(3, JointLimits{-1.0, 1.0, 2.0, 10.0});
  const JointTrajectory knots = chattering_knots(limits, 0.08, 7);
  const JointTrajectory out = resample_within_limits(knots, 100.0);  // no request: runs
  {
    const StopScope scope;
    ::raise(SIGINT);  // inside the scope: a request, not the end
    ASSERT_TRUE(stop_requested());
    EXPECT_THROW(
        try { resample_within_limits(knots, 100.0); } catch (const Interrupted& e) {
          EXPECT_STREQ(e.what(), "interrupted while resampling the trajectory");
          throw;
        },
        Interrupted);
    std::ostringstream csv, json;
    EXPECT_THROW(write_trajectory_csv(csv, out), Interrupted);
    EXPECT_THROW(write_trajectory_json(json, out), Interrupted);
  }
  EXPECT_FALSE(stop_requested());  // the request ended with its scope
}

}  // namespace
}  // namespace jl2p
