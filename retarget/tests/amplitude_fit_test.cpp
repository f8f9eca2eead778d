#include "jl2p/retarget/amplitude_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace jl2p {
namespace {

constexpr double kDt = 1.0 / 12.5;

// Joint 0 and 1: sinusoids of `amplitude` rad at `hz` about 0.1 rad (the rest pose); joint 2 (a
// travel joint): `pace` per second forward.
Eigen::MatrixXd path_of(double amplitude, double hz, double pace, double seconds) {
  const auto frames = static_cast<Eigen::Index>(std::round(seconds / kDt)) + 1;
  Eigen::MatrixXd path(frames, 3);
  for (Eigen::Index f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) * kDt;
    path(f, 0) = 0.1 + amplitude * std::sin(2.0 * std::numbers::pi * hz * t);
    path(f, 1) = 0.1 + 0.5 * amplitude * std::sin(2.0 * std::numbers::pi * hz * t + 1.0);
    path(f, 2) = pace * t;
  }
  return path;
}

const std::vector<JointLimits> kLimits = {{-3.0, 3.0, 2.0, 20.0}, {-3.0, 3.0, 2.0, 20.0}, {}};
const std::vector<bool> kTravel = {false, false, true};

// The largest finite-difference velocity and acceleration of column j over rows [begin, end).
std::pair<double, double> peaks(const Eigen::MatrixXd& p, Eigen::Index j, Eigen::Index begin = 1,
                                Eigen::Index end = -1) {
  if (end < 0) end = p.rows() - 1;
  double v = 0.0, a = 0.0;
  for (Eigen::Index k = std::max<Eigen::Index>(begin, 1); k < end; ++k) {
    v = std::max(v, std::abs(p(k + 1, j) - p(k - 1, j)) / (2.0 * kDt));
    a = std::max(a, std::abs(p(k + 1, j) - 2.0 * p(k, j) + p(k - 1, j)) / (kDt * kDt));
  }
  return {v, a};
}

TEST(AmplitudeFit, APathWithinTheLimitsIsUnchanged) {
  const Eigen::MatrixXd path = path_of(0.1, 0.5, 0.5, 4.0);  // 0.31 rad/s, 1 rad/s^2
  const std::vector<bool> keep(static_cast<std::size_t>(path.rows()), true);
  std::vector<JointLimits> limits = kLimits;
  limits[2].velocity = 1.0;
  const AmplitudeFit fit = fit_amplitude(path, limits, kTravel, keep, kDt);
  EXPECT_FALSE(fit.changed());
  EXPECT_EQ(fit.path, path);
  EXPECT_EQ(fit.amplitude, Eigen::MatrixXd::Ones(path.rows(), 3));
}

// Three times too fast for the velocity limit: the body joints' swing shrinks together about its
// centre (0.1 rad) to within the limits at the same timing, the travel joint keeps its pace
// (within its own limit).
TEST(AmplitudeFit, AFastPathSwingsLessAboutItsCentreAtTheSameTiming) {
  const Eigen::MatrixXd path = path_of(0.6, 1.6, 0.5, 5.0);  // 6.0 rad/s, 60 rad/s^2 peaks
  const std::vector<bool> keep(static_cast<std::size_t>(path.rows()), true);
  const AmplitudeFit fit = fit_amplitude(path, kLimits, kTravel, keep, kDt);
  ASSERT_TRUE(fit.changed());
  ASSERT_EQ(fit.path.rows(), path.rows());
  for (Eigen::Index j = 0; j < 2; ++j) {
    const auto [v, a] = peaks(fit.path, j);
    EXPECT_LE(v, kLimits[0].velocity) << j;
    EXPECT_LE(a, kLimits[0].acceleration) << j;
  }
  EXPECT_GT(peaks(fit.path, 0).first, 0.5 * kLimits[0].velocity);  // not smaller than it needs
  EXPECT_EQ(fit.min_amplitude[0], fit.min_amplitude[1]);           // the body shrinks as a whole
  EXPECT_LT(fit.min_amplitude[0], 0.5);
  EXPECT_EQ(fit.min_amplitude[2], 1.0);
  EXPECT_EQ(fit.path.col(2), path.col(2));
  for (Eigen::Index k = 0; k < path.rows(); ++k) {
    EXPECT_GT(fit.amplitude(k, 0), 0.0);
    EXPECT_LE(fit.amplitude(k, 0), 1.0);
  }
  // The swing shrinks about where the joint is on average (0.1 rad), not about anything else.
  const Eigen::Index inner = static_cast<Eigen::Index>(std::lround(1.0 / kDt));
  const auto middle = fit.path.col(0).segment(inner, path.rows() - 2 * inner);
  EXPECT_NEAR(middle.mean(), 0.1, 0.03);
  EXPECT_LT(middle.maxCoeff() - middle.minCoeff(), 0.5 * 2.0 * 0.6);
  EXPECT_GT(middle.maxCoeff() - middle.minCoeff(), 0.15 * 2.0 * 0.6);
}

// A raised arm that waves too fast keeps its arm raised: the swing shrinks about its centre, not
// about the rest pose (0).
TEST(AmplitudeFit, ARaisedArmWavingTooFastStaysRaised) {
  Eigen::MatrixXd path = path_of(0.6, 1.6, 0.5, 5.0);
  path.col(0).array() += 1.4;  // about 1.5 rad: the arm up
  const std::vector<bool> keep(static_cast<std::size_t>(path.rows()), true);
  const AmplitudeFit fit = fit_amplitude(path, kLimits, kTravel, keep, kDt);
  ASSERT_TRUE(fit.changed());
  for (Eigen::Index k = 0; k < path.rows(); ++k) EXPECT_GT(fit.path(k, 0), 1.0) << k;
  EXPECT_LE(peaks(fit.path, 0).first, kLimits[0].velocity);
}

// A travel joint faster than its limit has its velocity scaled: it starts where the path does,
// keeps going the same way, within its limit, and travels less far.
TEST(AmplitudeFit, ATravelJointTooFastGoesLessFarAtItsLimit) {
  const Eigen::MatrixXd path = path_of(0.0, 1.0, 3.0, 4.0);
  const std::vector<bool> keep(static_cast<std::size_t>(path.rows()), true);
  std::vector<JointLimits> limits = kLimits;
  limits[2].velocity = 1.0;
  limits[2].acceleration = 10.0;
  const AmplitudeFit fit = fit_amplitude(path, limits, kTravel, keep, kDt);
  EXPECT_EQ(fit.path(0, 2), path(0, 2));
  for (Eigen::Index k = 1; k < path.rows(); ++k) EXPECT_GT(fit.path(k, 2), fit.path(k - 1, 2));
  EXPECT_LE(peaks(fit.path, 2).first, limits[2].velocity);
  EXPECT_LT(fit.path(path.rows() - 1, 2), 0.5 * path(path.rows() - 1, 2));
  EXPECT_EQ(fit.min_amplitude[0], 1.0);  // the body was within its limits
}

// Only the second half keeps its timing: the first half, beyond the smoothing window, is the
// person's exactly.
TEST(AmplitudeFit, FramesNotKeepingTheirTimingAreLeftAlone) {
  const Eigen::MatrixXd path = path_of(0.6, 1.6, 0.5, 6.0);
  std::vector<bool> keep(static_cast<std::size_t>(path.rows()), false);
  const Eigen::Index half = path.rows() / 2;
  for (Eigen::Index k = half; k < path.rows(); ++k) keep[static_cast<std::size_t>(k)] = true;
  const AmplitudeFitOptions options;
  const AmplitudeFit fit = fit_amplitude(path, kLimits, kTravel, keep, kDt, options);
  const auto window = static_cast<Eigen::Index>(std::lround(options.window_s / kDt));
  for (Eigen::Index k = 0; k < half - 2 * window; ++k) EXPECT_EQ(fit.path.row(k), path.row(k));
  const auto [v, a] = peaks(fit.path, 0, half);
  EXPECT_LE(v, kLimits[0].velocity);
  EXPECT_LE(a, kLimits[0].acceleration);
}

TEST(AmplitudeFit, BadArgumentsThrow) {
  const Eigen::MatrixXd path = path_of(0.1, 0.5, 0.5, 1.0);
  const std::vector<bool> keep(static_cast<std::size_t>(path.rows()), true);
  EXPECT_THROW(fit_amplitude(path, kLimits, kTravel, {true}, kDt), std::invalid_argument);
  EXPECT_THROW(fit_amplitude(path, kLimits, {false}, keep, kDt), std::invalid_argument);
  EXPECT_THROW(fit_amplitude(path, {{}}, kTravel, keep, kDt), std::invalid_argument);
  EXPECT_THROW(fit_amplitude(path, kLimits, kTravel, keep, 0.0), std::invalid_argument);
  EXPECT_THROW(fit_amplitude(path, kLimits, kTravel, keep, std::nan("")), std::invalid_argument);
  AmplitudeFitOptions options;
  options.limit_share = 1.5;
  EXPECT_THROW(fit_amplitude(path, kLimits, kTravel, keep, kDt, options), std::invalid_argument);
}

}  // namespace
}  // namespace jl2p
