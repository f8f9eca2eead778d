#include "jl2p/nn/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace jl2p::nn {
namespace {

struct Quadratic {
  std::shared_ptr<const ParameterLayout> layout;
  ParamId x, frozen;
  Quadratic() {
    ParameterLayout l;
    x = l.add("x", 3, 1);
    frozen = l.add("frozen", 2, 1, /*trainable=*/false);
    layout = std::make_shared<const ParameterLayout>(l);
  }
};

TEST(Adam, FirstStepMovesEachWeightByTheLearningRateAgainstItsGradient) {
  Quadratic q;
  ParameterBuffer<double> params(q.layout), grads(q.layout);
  grads[q.x] << 2.0, -0.001, 0.0;
  Adam<double> adam(q.layout, {.learning_rate = 0.1, .epsilon = 1e-12});
  adam.step(params, grads);
  // Bias-corrected m / sqrt(v) = sign(g) on the first step.
  EXPECT_NEAR(params[q.x](0), -0.1, 1e-9);
  EXPECT_NEAR(params[q.x](1), 0.1, 1e-6);
  EXPECT_EQ(params[q.x](2), 0.0);
  EXPECT_EQ(adam.steps(), 1);
}

TEST(Adam, ConvergesOnAQuadraticAndNeverTouchesFrozenTensors) {
  Quadratic q;
  ParameterBuffer<double> params(q.layout), grads(q.layout);
  const Vector<double> target = (Vector<double>(3) << 1.5, -2.0, 0.25).finished();
  params[q.frozen] << 4, 5;
  Adam<double> adam(q.layout, {.learning_rate = 0.05, .lr_decay = 0.9});
  for (int epoch = 0; epoch < 40; ++epoch) {
    for (int i = 0; i < 50; ++i) {
      // f = sum (x - target)^2 * scale_k; gradients of very different sizes per coordinate.
      grads[q.x].col(0) =
          2 * (params[q.x].col(0) - target).cwiseProduct(Vector<double>::LinSpaced(3, 1, 100));
      grads[q.frozen].setOnes();
      adam.step(params, grads);
    }
    adam.end_epoch();
  }
  EXPECT_LT((params[q.x].col(0) - target).norm(), 1e-3);
  EXPECT_EQ(params[q.frozen](0), 4);
  EXPECT_EQ(params[q.frozen](1), 5);
  EXPECT_NEAR(adam.learning_rate(), 0.05 * std::pow(0.9, 40), 1e-15);
}

TEST(Adam, APrefixLimitsTheStepToThoseTensors) {
  ParameterLayout l;
  const ParamId encoder = l.add("pe.w", 2, 1);
  const ParamId decoder = l.add("qd.w", 2, 1);
  const auto layout = std::make_shared<const ParameterLayout>(l);
  ParameterBuffer<double> params(layout), grads(layout);
  grads.flat().setConstant(1.0);
  Adam<double> adam(layout, {.learning_rate = 0.1});
  adam.step(params, grads, "pe.");
  EXPECT_NEAR(params[encoder](0), -0.1, 1e-6);
  EXPECT_EQ(params[decoder](0), 0.0);
  EXPECT_EQ(adam.first_moment()[decoder](0), 0.0);  // its moments did not advance either
}

TEST(Adam, RestoredStateContinuesExactlyLikeTheOriginal) {
  Quadratic q;
  ParameterBuffer<float> a(q.layout), grads(q.layout);
  Adam<float> original(q.layout, {});
  for (int i = 0; i < 5; ++i) {
    grads[q.x] << 0.1f * i, -1.0f, 2.0f;
    original.step(a, grads);
  }
  ParameterBuffer<float> b = a;
  Adam<float> restored(q.layout, {});
  restored.restore(original.steps(), original.learning_rate(), original.first_moment(),
                   original.second_moment());
  original.step(a, grads);
  restored.step(b, grads);
  EXPECT_EQ(a.flat(), b.flat());
}

TEST(ClipGradientNorm, BoundsTheNormAndKeepsTheDirection) {
  Quadratic q;
  ParameterBuffer<double> grads(q.layout);
  grads[q.x] << 3, 4, 0;
  grads[q.frozen] << 0, 12;  // total norm 13
  const Vector<double> before = grads.flat();
  EXPECT_DOUBLE_EQ(clip_gradient_norm(grads, 1.0), 13.0);
  EXPECT_LE(gradient_norm(grads), 1.0);
  EXPECT_NEAR(gradient_norm(grads), 1.0, 1e-6);
  EXPECT_LT((grads.flat() - before / 13.0).norm(), 1e-6);
  // Below the bound nothing changes.
  const Vector<double> small = grads.flat();
  clip_gradient_norm(grads, 5.0);
  EXPECT_EQ(grads.flat(), small);
}

}  // namespace
}  // namespace jl2p::nn
