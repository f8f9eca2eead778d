#include "jl2p/nn/lstm.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "jl2p/testing/gradient_check.hpp"

namespace jl2p::nn {
namespace {

using testing::random_matrix;

constexpr Index kInput = 3;
constexpr Index kHidden = 4;

struct LstmFixture {
  ParameterLayout layout;
  Lstm lstm;
  ParameterBuffer<double> params;
  explicit LstmFixture(int layers) : lstm(layout, "lstm", kInput, kHidden, layers) {
    params = ParameterBuffer<double>(std::make_shared<const ParameterLayout>(layout));
    ParameterInitializer init(11);
    lstm.initialize(params, init);
    params.flat() *= 2.0;  // larger weights: gates away from 0.5, a stricter check
  }
  Matrix<double> weight(const std::string& name) const {
    return params[*layout.find("lstm." + name)];
  }
};

double sigmoid(double x) {
  return 1 / (1 + std::exp(-x));
}

// PyTorch's equations for one sample, written out step by step (independent of the packed,
// batched implementation). sequence: (input x length). Returns the top layer's last h.
Vector<double> reference_lstm(const LstmFixture& f, int layers, const Matrix<double>& sequence) {
  Matrix<double> x = sequence;
  for (int l = 0; l < layers; ++l) {
    const std::string s = "_l" + std::to_string(l);
    const Matrix<double> w_ih = f.weight("weight_ih" + s), w_hh = f.weight("weight_hh" + s);
    const Vector<double> b = f.weight("bias_ih" + s) + f.weight("bias_hh" + s);
    Vector<double> h = Vector<double>::Zero(kHidden), c = Vector<double>::Zero(kHidden);
    Matrix<double> out(kHidden, x.cols());
    for (Index t = 0; t < x.cols(); ++t) {
      const Vector<double> a = w_ih * x.col(t) + w_hh * h + b;
      for (Index k = 0; k < kHidden; ++k) {
        const double i = sigmoid(a(k)), fg = sigmoid(a(kHidden + k));
        const double g = std::tanh(a(2 * kHidden + k)), o = sigmoid(a(3 * kHidden + k));
        c(k) = fg * c(k) + i * g;
        h(k) = o * std::tanh(c(k));
      }
      out.col(t) = h;
    }
    x = out;
  }
  return x.col(x.cols() - 1);
}

// Packs per-sample sequences (input x length_b) into the layout's columns.
Matrix<double> pack(const PackedLayout& layout, const std::vector<Matrix<double>>& sequences) {
  Matrix<double> packed(kInput, layout.total_steps());
  for (Index b = 0; b < layout.batch_size(); ++b) {
    for (Index t = 0; t < layout.length(b); ++t) {
      packed.col(layout.column(b, t)) = sequences[static_cast<std::size_t>(b)].col(t);
    }
  }
  return packed;
}

const std::vector<Index> kLengths = {3, 5, 1, 5, 2};

std::vector<Matrix<double>> random_sequences() {
  std::vector<Matrix<double>> sequences;
  for (std::size_t b = 0; b < kLengths.size(); ++b) {
    sequences.push_back(random_matrix(kInput, kLengths[b], 100 + b));
  }
  return sequences;
}

TEST(Lstm, VariableLengthBatchMatchesTheReferenceEquationsPerSample) {
  for (int layers : {1, 2, 3}) {
    LstmFixture f(layers);
    const std::vector<Matrix<double>> sequences = random_sequences();
    const PackedLayout layout = PackedLayout::from_lengths(kLengths);
    LstmCache<double> cache;
    const Matrix<double> last =
        f.lstm.forward<double>(f.params, layout, pack(layout, sequences), cache);
    ASSERT_EQ(last.cols(), 5);
    for (std::size_t b = 0; b < sequences.size(); ++b) {
      const Vector<double> expected = reference_lstm(f, layers, sequences[b]);
      EXPECT_LT((last.col(static_cast<Index>(b)) - expected).norm(), 1e-14)
          << "layers " << layers << " sample " << b;
    }
  }
}

TEST(Lstm, BatchGivesTheSameOutputAndGradientsAsEachSampleAlone) {
  LstmFixture f(2);
  const std::vector<Matrix<double>> sequences = random_sequences();
  const PackedLayout layout = PackedLayout::from_lengths(kLengths);
  const Matrix<double> d_last = random_matrix(kHidden, 5, 7);
  LstmCache<double> cache;
  const Matrix<double> last =
      f.lstm.forward<double>(f.params, layout, pack(layout, sequences), cache);
  ParameterBuffer<double> batch_grads(f.params.shared_layout());
  f.lstm.backward<double>(f.params, cache, d_last, batch_grads, nullptr);

  ParameterBuffer<double> summed(f.params.shared_layout());
  for (std::size_t b = 0; b < sequences.size(); ++b) {
    const std::vector<Index> one = {kLengths[b]};
    const PackedLayout alone = PackedLayout::from_lengths(one);
    LstmCache<double> c;
    const Matrix<double> h = f.lstm.forward<double>(f.params, alone, sequences[b], c);
    EXPECT_LT((h.col(0) - last.col(static_cast<Index>(b))).norm(), 1e-15);
    f.lstm.backward<double>(f.params, c, d_last.col(static_cast<Index>(b)), summed, nullptr);
  }
  EXPECT_LT((batch_grads.flat() - summed.flat()).norm(), 1e-13 * summed.flat().norm());
}

TEST(Lstm, GradientsMatchFiniteDifferencesOverVariableLengths) {
  LstmFixture f(2);
  const PackedLayout layout = PackedLayout::from_lengths(kLengths);
  Matrix<double> input = pack(layout, random_sequences());
  const Matrix<double> weights = random_matrix(kHidden, 5, 8);
  const auto loss = [&] {
    LstmCache<double> cache;
    return f.lstm.forward<double>(f.params, layout, input, cache).cwiseProduct(weights).sum();
  };
  LstmCache<double> cache;
  f.lstm.forward<double>(f.params, layout, input, cache);
  ParameterBuffer<double> grads(f.params.shared_layout());
  Matrix<double> d_input;
  f.lstm.backward<double>(f.params, cache, weights, grads, &d_input);
  testing::expect_gradients_match(f.params, grads, input, d_input, loss);
}

}  // namespace
}  // namespace jl2p::nn
