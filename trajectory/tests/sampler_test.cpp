// The executor's interpolation: through every point, continuous in velocity, no overshoot.
#include "jl2p/trajectory/sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace jl2p {
namespace {

JointTrajectory points(const std::vector<double>& times, const std::vector<double>& positions) {
  JointTrajectory t;
  t.joint_names = {"a"};
  t.times_s = times;
  t.positions.resize(static_cast<Eigen::Index>(positions.size()), 1);
  for (std::size_t k = 0; k < positions.size(); ++k)
    t.positions(static_cast<Eigen::Index>(k), 0) = positions[k];
  return t;
}

double at(TrajectorySampler& sampler, double t) {
  sampler.seek(t);
  return sampler.position(0);
}

TEST(TrajectorySampler, PassesThroughEveryPointAndHoldsTheEnds) {
  const JointTrajectory t = points({0.0, 0.1, 0.35, 0.4, 1.0}, {0.0, 0.3, -0.2, -0.2, 1.0});
  TrajectorySampler sampler(t);
  for (int k = 0; k < t.step_count(); ++k) {
    EXPECT_DOUBLE_EQ(at(sampler, t.times_s[static_cast<std::size_t>(k)]), t.positions(k, 0)) << k;
  }
  EXPECT_EQ(at(sampler, 5.0), 1.0);
  EXPECT_EQ(at(sampler, 0.0), 0.0);  // seeking back restarts
}

// Steps, spikes and plateaus: between two points the curve stays within their range (so within
// any position limit the points keep), and its slope has no jump at a point.
TEST(TrajectorySampler, IsMonotoneBetweenPointsAndContinuousInVelocity) {
  const std::vector<double> times = {0.0, 0.08, 0.16, 0.24, 0.5, 0.58, 0.66, 1.0};
  const JointTrajectory t = points(times, {0.0, 0.0, 1.0, 1.0, 0.9, -1.0, 0.2, 0.2});
  TrajectorySampler sampler(t);
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const double lo = std::min(t.positions(static_cast<Eigen::Index>(k), 0),
                               t.positions(static_cast<Eigen::Index>(k + 1), 0));
    const double hi = std::max(t.positions(static_cast<Eigen::Index>(k), 0),
                               t.positions(static_cast<Eigen::Index>(k + 1), 0));
    for (int i = 0; i <= 100; ++i) {
      const double q = at(sampler, times[k] + (times[k + 1] - times[k]) * i / 100.0);
      EXPECT_GE(q, lo - 1e-12) << k << " " << i;
      EXPECT_LE(q, hi + 1e-12) << k << " " << i;
    }
  }
  // One-sided differences over h: off the slope by about h / 2 times the curvature (here up to
  // about 2000 rad/s^2), plus rounding.
  const double h = 1e-9;
  for (std::size_t k = 1; k + 1 < times.size(); ++k) {
    const double left = (at(sampler, times[k]) - at(sampler, times[k] - h)) / h;
    const double right = (at(sampler, times[k] + h) - at(sampler, times[k])) / h;
    EXPECT_NEAR(left, right, 1e-5) << "point " << k;
  }
  // At rest at both ends.
  EXPECT_NEAR((at(sampler, h) - at(sampler, 0.0)) / h, 0.0, 1e-5);
  EXPECT_NEAR((at(sampler, 1.0) - at(sampler, 1.0 - h)) / h, 0.0, 1e-5);
}

TEST(TrajectorySampler, UsesTheTrajectorysVelocitiesWhereItHasThem) {
  JointTrajectory t = points({0.0, 1.0, 2.0}, {0.0, 1.0, 1.0});
  t.velocities = Eigen::MatrixXd::Zero(3, 1);
  t.velocities(1, 0) = 2.0;  // PCHIP would give 0 here (a plateau follows)
  TrajectorySampler sampler(t);
  const double h = 1e-7;
  EXPECT_NEAR((at(sampler, 1.0 + h) - at(sampler, 1.0)) / h, 2.0, 1e-5);
  EXPECT_NEAR((at(sampler, 1.0) - at(sampler, 1.0 - h)) / h, 2.0, 1e-5);
}

}  // namespace
}  // namespace jl2p
