#include "jl2p/nn/gru.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "jl2p/testing/gradient_check.hpp"

namespace jl2p::nn {
namespace {

using testing::random_matrix;

constexpr Index kInput = 3;
constexpr Index kHidden = 4;
constexpr Index kBatch = 3;
constexpr Index kSteps = 4;

double sigmoid(double x) {
  return 1 / (1 + std::exp(-x));
}

struct GruFixture {
  ParameterLayout layout;
  Gru gru;
  ParameterBuffer<double> params;
  GruFixture() : gru(layout, "gru", kInput, kHidden) {
    params = ParameterBuffer<double>(std::make_shared<const ParameterLayout>(layout));
    ParameterInitializer init(21);
    gru.initialize(params, init);
    params.flat() *= 2.0;
  }
  Matrix<double> weight(const std::string& name) const {
    return params[*layout.find("gru." + name + "_l0")];
  }
};

TEST(Gru, MatchesPyTorchsEquationsWrittenOut) {
  GruFixture f;
  const Matrix<double> input = random_matrix(kInput, kSteps * kBatch, 1);
  GruCache<double> cache;
  const Matrix<double> last = f.gru.forward<double>(f.params, input, kSteps, cache);
  const Matrix<double> w_ih = f.weight("weight_ih"), w_hh = f.weight("weight_hh");
  const Vector<double> b_ih = f.weight("bias_ih"), b_hh = f.weight("bias_hh");
  for (Index b = 0; b < kBatch; ++b) {
    Vector<double> h = Vector<double>::Zero(kHidden);
    for (Index t = 0; t < kSteps; ++t) {
      const Vector<double> gi = w_ih * input.col(t * kBatch + b) + b_ih;
      const Vector<double> gh = w_hh * h + b_hh;
      Vector<double> next(kHidden);
      for (Index k = 0; k < kHidden; ++k) {
        const double r = sigmoid(gi(k) + gh(k));
        const double z = sigmoid(gi(kHidden + k) + gh(kHidden + k));
        const double n = std::tanh(gi(2 * kHidden + k) + r * gh(2 * kHidden + k));
        next(k) = (1 - z) * n + z * h(k);
      }
      h = next;
    }
    EXPECT_LT((last.col(b) - h).norm(), 1e-14) << "sample " << b;
  }
}

TEST(Gru, GradientsMatchFiniteDifferences) {
  GruFixture f;
  Matrix<double> input = random_matrix(kInput, kSteps * kBatch, 2);
  const Matrix<double> weights = random_matrix(kHidden, kBatch, 3);
  const auto loss = [&] {
    GruCache<double> cache;
    return f.gru.forward<double>(f.params, input, kSteps, cache).cwiseProduct(weights).sum();
  };
  GruCache<double> cache;
  f.gru.forward<double>(f.params, input, kSteps, cache);
  ParameterBuffer<double> grads(f.params.shared_layout());
  Matrix<double> d_input;
  f.gru.backward<double>(f.params, cache, weights, grads, &d_input);
  testing::expect_gradients_match(f.params, grads, input, d_input, loss);
}

// One GruCell step from a non-zero hidden state: gradients w.r.t. weights, x and h_prev.
TEST(GruCell, StepGradientsMatchFiniteDifferences) {
  ParameterLayout layout;
  const GruCell cell(layout, "cell", "", kInput, kHidden);
  ParameterBuffer<double> params(std::make_shared<const ParameterLayout>(layout));
  ParameterInitializer init(5);
  cell.initialize(params, init);
  Matrix<double> x = random_matrix(kInput, kBatch, 6);
  Matrix<double> h_prev = random_matrix(kHidden, kBatch, 7);
  const Matrix<double> weights = random_matrix(kHidden, kBatch, 8);
  Matrix<double> gates(3 * kHidden, kBatch), hidden_n(kHidden, kBatch), h(kHidden, kBatch), gh;
  const auto run = [&] {
    cell.project_input<double>(params, x, gates);
    cell.step_forward<double>(params, h_prev, {gates, hidden_n, h}, gh);
  };
  const auto loss = [&] {
    run();
    return h.cwiseProduct(weights).sum();
  };
  run();
  Matrix<double> d_gi(3 * kHidden, kBatch), d_gh(3 * kHidden, kBatch), dh_prev(kHidden, kBatch),
      dx(kInput, kBatch);
  cell.step_backward<double>(params, gates, hidden_n, h_prev, weights, d_gi, d_gh, dh_prev);
  cell.input_gradient<double>(params, d_gi, dx);
  ParameterBuffer<double> grads(params.shared_layout());
  cell.accumulate_weight_gradients<double>(x, h_prev, d_gi, d_gh, grads);
  testing::expect_gradients_match(params, grads, x, dx, loss);
  EXPECT_LT(testing::relative_error(dh_prev, testing::numerical_gradient(h_prev, loss)),
            testing::kMaxRelativeError);
}

TEST(GruCell, TensorNamesFollowPyTorch) {
  ParameterLayout layout;
  const GruCell cell(layout, "qd.cell", "", 68, 8);
  const Gru gru(layout, "qe.gru", 68, 8);
  for (const char* name : {"qd.cell.weight_ih", "qd.cell.weight_hh", "qd.cell.bias_ih",
                           "qd.cell.bias_hh", "qe.gru.weight_ih_l0", "qe.gru.bias_hh_l0"}) {
    EXPECT_TRUE(layout.find(name)) << name;
  }
  EXPECT_EQ(layout.entry(*layout.find("qd.cell.weight_ih")).rows, 24);
  EXPECT_EQ(layout.entry(*layout.find("qd.cell.weight_ih")).cols, 68);
}

}  // namespace
}  // namespace jl2p::nn
