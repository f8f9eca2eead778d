#include "jl2p/retarget/time_scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace jl2p {
namespace {

constexpr double kDt = 1.0 / 12.5;

// Three joints along a smooth path: sinusoids of `amplitude` rad at `hz` over `seconds`.
Eigen::MatrixXd sine_path(double amplitude, double hz, double seconds) {
  const auto frames = static_cast<Eigen::Index>(std::round(seconds / kDt)) + 1;
  Eigen::MatrixXd path(frames, 3);
  for (Eigen::Index f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) * kDt;
    for (Eigen::Index j = 0; j < 3; ++j)
      path(f, j) = amplitude * std::sin(2.0 * std::numbers::pi * hz * t + static_cast<double>(j));
  }
  return path;
}

std::vector<JointLimits> limits(double velocity, double acceleration) {
  return std::vector<JointLimits>(3, JointLimits{-10.0, 10.0, velocity, acceleration});
}

TEST(TimeScaling, APathWithinTheLimitsKeepsItsTimingExactly) {
  // Peak 0.2 * 2 pi * 0.5 = 0.63 rad/s and 2 rad/s^2, limits 2 and 10.
  const Eigen::MatrixXd path = sine_path(0.2, 0.5, 4.0);
  const TimeScaling scaling = time_scale_path(path, limits(2.0, 10.0), kDt);
  ASSERT_EQ(scaling.frame_times.size(), static_cast<std::size_t>(path.rows()));
  for (std::size_t i = 0; i < scaling.frame_times.size(); ++i)
    EXPECT_NEAR(scaling.frame_times[i], static_cast<double>(i) * kDt, 1e-12) << i;
  IkTargetFrames targets = path;
  const IkTargetFrames resampled =
      resample_targets(targets, {IkTargetKind::kPosition}, scaling, kDt);
  ASSERT_EQ(resampled.rows(), path.rows());
  EXPECT_LT((resampled - targets).cwiseAbs().maxCoeff(), 1e-12);
}

// A path 3x faster than the velocity limit allows: slowed so that its samples every dt stay
// within the limits (the plan is at 90% of each limit: room for the discretisation), along the same
// path, and not much slower than the limits require.
TEST(TimeScaling, AFastPathIsSlowedAlongTheSamePathToWithinTheLimits) {
  const double velocity = 1.0;
  const double acceleration = 4.0;
  const Eigen::MatrixXd path = sine_path(0.6, 0.8, 5.0);  // peak 3.0 rad/s, 15 rad/s^2
  const TimeScaling scaling = time_scale_path(path, limits(velocity, acceleration), kDt);
  const double human = static_cast<double>(path.rows() - 1) * kDt;
  EXPECT_GT(scaling.duration_s(), 2.5 * human);
  for (std::size_t i = 1; i < scaling.frame_times.size(); ++i)
    EXPECT_GE(scaling.frame_times[i] - scaling.frame_times[i - 1], kDt - 1e-12);
  for (const double speed : scaling.grid_speeds) EXPECT_LE(speed, 1.0 / kDt + 1e-9);
  const IkTargetFrames resampled =
      resample_targets(IkTargetFrames(path), {IkTargetKind::kPosition}, scaling, kDt);
  double peak_velocity = 0.0;
  double peak_acceleration = 0.0;
  for (Eigen::Index k = 1; k < resampled.rows(); ++k) {
    const Eigen::RowVectorXd v = (resampled.row(k) - resampled.row(k - 1)) / kDt;
    peak_velocity = std::max(peak_velocity, v.cwiseAbs().maxCoeff());
    if (k > 1) {
      const Eigen::RowVectorXd before = (resampled.row(k - 1) - resampled.row(k - 2)) / kDt;
      peak_acceleration = std::max(peak_acceleration, ((v - before) / kDt).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LE(peak_velocity, velocity);
  EXPECT_GT(peak_velocity, 0.8 * velocity);  // near time-optimal, not just slow
  EXPECT_LE(peak_acceleration, acceleration);
  // The same path: it starts and ends where the motion does, and every sample lies between
  // the extremes of the motion's frames around it.
  EXPECT_LT((resampled.row(0) - path.row(0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((resampled.row(resampled.rows() - 1) - path.row(path.rows() - 1)).cwiseAbs().maxCoeff(),
            1e-9);
  for (Eigen::Index k = 0; k < resampled.rows(); ++k) {
    const double s = scaling.frame_at(static_cast<double>(k) * kDt);
    const auto i = static_cast<Eigen::Index>(std::floor(s));
    const Eigen::Index lo = std::max<Eigen::Index>(i - 1, 0);
    const Eigen::Index hi = std::min<Eigen::Index>(i + 2, path.rows() - 1);
    for (Eigen::Index j = 0; j < 3; ++j) {
      const double low = path.col(j).segment(lo, hi - lo + 1).minCoeff();
      const double high = path.col(j).segment(lo, hi - lo + 1).maxCoeff();
      EXPECT_GE(resampled(k, j), low - 0.02) << k;
      EXPECT_LE(resampled(k, j), high + 0.02) << k;
    }
  }
}

// Frames marked keep_pace keep the human's pace whatever the limits; the others are slowed.
TEST(TimeScaling, KeptFramesKeepTheHumansPace) {
  const Eigen::MatrixXd path = sine_path(0.6, 0.8, 5.0);  // 3x the velocity limit below
  TimeScalingOptions options;
  options.keep_pace.assign(static_cast<std::size_t>(path.rows()), true);
  const TimeScaling kept = time_scale_path(path, limits(1.0, 4.0), kDt, options);
  for (std::size_t i = 0; i < kept.frame_times.size(); ++i)
    EXPECT_NEAR(kept.frame_times[i], static_cast<double>(i) * kDt, 1e-9) << i;
  const auto half = static_cast<std::size_t>(path.rows() / 2);
  for (std::size_t i = half; i < options.keep_pace.size(); ++i) options.keep_pace[i] = false;
  const TimeScaling partly = time_scale_path(path, limits(1.0, 4.0), kDt, options);
  // The first part (before the slowing down ahead of the second) at the human's pace.
  for (std::size_t i = 1; i < half / 2; ++i)
    EXPECT_NEAR(partly.frame_times[i] - partly.frame_times[i - 1], kDt, 1e-9) << i;
  EXPECT_GT(partly.duration_s(), 1.5 * kept.duration_s());
  options.keep_pace = {true};
  EXPECT_THROW(time_scale_path(path, limits(1.0, 4.0), kDt, options), std::invalid_argument);
}

TEST(TimeScaling, FrameAtIsMonotoneAndHitsEveryFrameAtItsTime) {
  const Eigen::MatrixXd path = sine_path(0.6, 0.8, 3.0);
  const TimeScaling scaling = time_scale_path(path, limits(1.0, 4.0), kDt);
  for (std::size_t i = 0; i < scaling.frame_times.size(); ++i)
    EXPECT_NEAR(scaling.frame_at(scaling.frame_times[i]), static_cast<double>(i), 1e-6) << i;
  double previous = 0.0;
  for (double t = 0.0; t < scaling.duration_s() + 0.5; t += 0.01) {
    const double s = scaling.frame_at(t);
    EXPECT_GE(s, previous - 1e-12);
    previous = s;
  }
  EXPECT_EQ(previous, static_cast<double>(path.rows() - 1));
}

TEST(TimeScaling, DirectionsStayUnitVectors) {
  IkTargetFrames directions(3, 3);
  directions << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  // A path of three still frames, timed at 2 frames per second: 0.5 s a frame.
  const TimeScaling slow =
      time_scale_path(Eigen::MatrixXd::Zero(3, 1), {JointLimits{-1.0, 1.0, 1.0, 1.0}}, 0.5);
  ASSERT_NEAR(slow.duration_s(), 1.0, 1e-12);
  const IkTargetFrames out = resample_targets(directions, {IkTargetKind::kDirection}, slow, 0.1);
  ASSERT_EQ(out.rows(), 11);
  for (Eigen::Index k = 0; k < out.rows(); ++k) EXPECT_NEAR(out.row(k).norm(), 1.0, 1e-12) << k;
}

TEST(TimeScaling, BadArgumentsThrow) {
  const Eigen::MatrixXd path = sine_path(0.2, 0.5, 1.0);
  EXPECT_THROW(time_scale_path(path, limits(1, 4), 0.0), std::invalid_argument);
  EXPECT_THROW(time_scale_path(path, limits(1, 4), std::nan("")), std::invalid_argument);
  EXPECT_THROW(time_scale_path(path, {JointLimits{}}, kDt), std::invalid_argument);
  TimeScalingOptions bad;
  bad.limit_share = 1.5;
  EXPECT_THROW(time_scale_path(path, limits(1, 4), kDt, bad), std::invalid_argument);
  const TimeScaling scaling = time_scale_path(path, limits(1, 4), kDt);
  EXPECT_THROW(
      resample_targets(IkTargetFrames(path.topRows(2)), {IkTargetKind::kPosition}, scaling, kDt),
      std::invalid_argument);
}

}  // namespace
}  // namespace jl2p
