// Test helper: checks a sampled trajectory against joint limits using finite differences of
// its positions (what a controller would see), not the derivative columns it carries.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p::testing {

// Relative slack for rounding in the finite differences (the limits are kept with a margin of
// kLimitMargin = 1e-7, so a real violation is far above this).
inline constexpr double kLimitSlack = 1e-9;

inline ::testing::AssertionResult within_limits(const JointTrajectory& t,
                                                const std::vector<JointLimits>& limits) {
  const auto n = static_cast<Eigen::Index>(limits.size());
  if (t.positions.cols() != n) return ::testing::AssertionFailure() << "joint count differs";
  for (Eigen::Index k = 0; k < t.positions.rows(); ++k) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const JointLimits& l = limits[static_cast<std::size_t>(j)];
      const double q = t.positions(k, j);
      std::ostringstream where;
      where << "joint " << t.joint_names[static_cast<std::size_t>(j)] << " step " << k << ": ";
      if (!std::isfinite(q) || q < l.lower || q > l.upper) {
        return ::testing::AssertionFailure() << where.str() << "position " << q << " outside ["
                                             << l.lower << ", " << l.upper << "]";
      }
      if (k == 0) continue;
      const double dt =
          t.times_s[static_cast<std::size_t>(k)] - t.times_s[static_cast<std::size_t>(k - 1)];
      const double v = (q - t.positions(k - 1, j)) / dt;
      if (std::abs(v) > l.velocity * (1 + kLimitSlack)) {
        return ::testing::AssertionFailure()
               << where.str() << "velocity " << v << " above " << l.velocity;
      }
      // A step k after a start standing still has previous velocity 0.
      const double v_prev = k >= 2 ? (t.positions(k - 1, j) - t.positions(k - 2, j)) / dt : 0.0;
      const double a = (v - v_prev) / dt;
      if (std::abs(a) > l.acceleration * (1 + kLimitSlack)) {
        return ::testing::AssertionFailure()
               << where.str() << "acceleration " << a << " above " << l.acceleration;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace jl2p::testing
