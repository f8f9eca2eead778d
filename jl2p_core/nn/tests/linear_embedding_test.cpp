#include <gtest/gtest.h>

#include "jl2p/nn/embedding.hpp"
#include "jl2p/nn/linear.hpp"
#include "jl2p/testing/gradient_check.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::nn {
namespace {

using testing::random_matrix;

TEST(Linear, ForwardIsWeightTimesInputPlusBias) {
  ParameterLayout layout;
  const Linear linear(layout, "fc", 3, 2);
  ParameterBuffer<double> params(std::make_shared<const ParameterLayout>(layout));
  params[linear.weight()] << 1, 2, 3, 4, 5, 6;
  params[linear.bias()] << 0.5, -1;
  Matrix<double> x(3, 2);
  x << 1, 0, 0, 1, 1, 2;
  Matrix<double> y(2, 2);
  linear.forward<double>(params, x, y);
  Matrix<double> expected(2, 2);
  expected << 1 + 3 + 0.5, 2 + 6 + 0.5, 4 + 6 - 1, 5 + 12 - 1;
  EXPECT_EQ(y, expected);
}

TEST(Linear, GradientsMatchFiniteDifferences) {
  ParameterLayout layout;
  const Linear linear(layout, "fc", 4, 3);
  ParameterBuffer<double> params(std::make_shared<const ParameterLayout>(layout));
  ParameterInitializer init(1);
  linear.initialize(params, init);
  Matrix<double> x = random_matrix(4, 5, 2);
  const Matrix<double> weights = random_matrix(3, 5, 3);  // loss = sum(weights .* y)
  const auto loss = [&] {
    Matrix<double> y(3, 5);
    linear.forward<double>(params, x, y);
    return y.cwiseProduct(weights).sum();
  };
  ParameterBuffer<double> grads(params.shared_layout());
  Matrix<double> dx;
  linear.backward<double>(params, x, weights, grads, &dx);
  testing::expect_gradients_match(params, grads, x, dx, loss);
}

TEST(Embedding, LooksUpColumnsAndRejectsUnknownIds) {
  ParameterLayout layout;
  const Embedding embedding(layout, "emb", 4, 2);
  ParameterBuffer<float> params(std::make_shared<const ParameterLayout>(layout));
  params[embedding.weight()] << 0, 1, 2, 3, 10, 11, 12, 13;  // (2 x 4): column k = token k
  Matrix<float> out;
  const std::vector<std::int32_t> ids = {3, 0, 3};
  embedding.forward<float>(params, ids, out);
  ASSERT_EQ(out.cols(), 3);
  EXPECT_EQ(out(0, 0), 3);
  EXPECT_EQ(out(1, 0), 13);
  EXPECT_EQ(out(1, 1), 10);
  const std::vector<std::int32_t> bad = {1, 4};
  EXPECT_THROW(embedding.forward<float>(params, bad, out), InputError);
  const std::vector<std::int32_t> negative = {-1};
  EXPECT_THROW(embedding.forward<float>(params, negative, out), InputError);
}

TEST(Embedding, GradientsAccumulateOverRepeatedIdsAndMatchFiniteDifferences) {
  ParameterLayout layout;
  const Embedding embedding(layout, "emb", 5, 3);
  ParameterBuffer<double> params(std::make_shared<const ParameterLayout>(layout));
  ParameterInitializer init(4);
  embedding.initialize(params, init);
  const std::vector<std::int32_t> ids = {1, 4, 1, 0, 2, 3};
  const Matrix<double> weights = random_matrix(3, 6, 5);
  const auto loss = [&] {
    Matrix<double> out;
    embedding.forward<double>(params, ids, out);
    return out.cwiseProduct(weights).sum();
  };
  ParameterBuffer<double> grads(params.shared_layout());
  embedding.backward<double>(ids, weights, grads);
  testing::expect_parameter_gradients_match(params, grads, loss);
  EXPECT_TRUE(grads[embedding.weight()].col(1).isApprox(weights.col(0) + weights.col(2)));
}

TEST(Embedding, FrozenTableGetsNoGradient) {
  ParameterLayout layout;
  const Embedding embedding(layout, "emb", 3, 2, /*trainable=*/false);
  ParameterBuffer<double> grads(std::make_shared<const ParameterLayout>(layout));
  const std::vector<std::int32_t> ids = {0, 2};
  embedding.backward<double>(ids, Matrix<double>::Ones(2, 2), grads);
  EXPECT_EQ(grads.flat().norm(), 0.0);
}

}  // namespace
}  // namespace jl2p::nn
