#include "jl2p/nn/loss.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "jl2p/testing/gradient_check.hpp"

namespace jl2p::nn {
namespace {

TEST(SmoothL1Loss, IsQuadraticBelowOneAndLinearAboveSummedOverElements) {
  Matrix<double> prediction(2, 2), target = Matrix<double>::Zero(2, 2);
  prediction << 0.5, -3, 1, -0.2;
  Matrix<double> grad;
  const double value = smooth_l1_loss<double>(prediction, target, &grad);
  EXPECT_DOUBLE_EQ(value, 0.125 + 2.5 + 0.5 + 0.02);
  Matrix<double> expected(2, 2);
  expected << 0.5, -1, 1, -0.2;
  EXPECT_EQ(grad, expected);
}

TEST(L2Loss, IsTheSumOfSquaredDifferences) {
  Matrix<double> prediction(1, 3), target(1, 3);
  prediction << 1, 2, 3;
  target << 0, 4, 3;
  Matrix<double> grad;
  EXPECT_DOUBLE_EQ(l2_loss<double>(prediction, target, &grad), 1 + 4);
  Matrix<double> expected(1, 3);
  expected << 2, -4, 0;
  EXPECT_EQ(grad, expected);
}

TEST(Loss, GradientsMatchFiniteDifferencesAwayFromTheKink) {
  // Differences in (-3, 3) but never within 0.01 of +-1, where Smooth L1's second derivative
  // jumps.
  Matrix<double> prediction = testing::random_matrix(4, 6, 9, 3.0);
  const Matrix<double> target = Matrix<double>::Zero(4, 6);
  for (Index i = 0; i < prediction.size(); ++i) {
    double& p = prediction.data()[i];
    if (std::abs(std::abs(p) - 1) < 0.01) p *= 1.1;
  }
  for (LossKind kind : {LossKind::kSmoothL1, LossKind::kL2}) {
    Matrix<double> grad;
    loss<double>(kind, prediction, target, &grad);
    const Matrix<double> numerical = testing::numerical_gradient(
        prediction, [&] { return loss<double>(kind, prediction, target, nullptr); });
    EXPECT_LT(testing::relative_error(grad, numerical), testing::kMaxRelativeError);
  }
}

TEST(Loss, RejectsMismatchedShapes) {
  EXPECT_THROW(l2_loss<float>(Matrix<float>::Zero(2, 3), Matrix<float>::Zero(3, 2), nullptr),
               std::logic_error);
}

}  // namespace
}  // namespace jl2p::nn
