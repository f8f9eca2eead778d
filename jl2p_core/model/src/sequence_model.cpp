#include "jl2p/model/sequence_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "jl2p/nn/products.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {

namespace {

// Harmonics of the progress s / D (sin and cos of pi j p, p clamped to 1 so that the features
// hold still once the command is done) and periods of the absolute time (sin and cos of
// 2 pi s / P): 3 scalars + 2 * 4 + 2 * 4 = kTimeFeatures.
constexpr int kProgressHarmonics = 4;
constexpr std::array<double, 4> kTimePeriods_s = {0.5, 1.0, 2.0, 4.0};
static_assert(3 + 2 * kProgressHarmonics + 2 * static_cast<int>(kTimePeriods_s.size()) ==
              kTimeFeatures);

// Folds each sample's word outputs E into the weights that read its context c = E a (see
// SequenceGenerationWorkspace): the query's weight and bias (times the attention's `scale`),
// the cell input's context columns of w_ih and the output's of w_out.
template <typename Scalar>
void fold_word_outputs(const SequenceDecoderCache<Scalar>& d,
                       const nn::ConstMatrixMap<Scalar>& w_query,
                       const nn::ConstMatrixMap<Scalar>& b_query,
                       const nn::ConstMatrixMap<Scalar>& w_ih,
                       const nn::ConstMatrixMap<Scalar>& w_out, Scalar scale,
                       SequenceGenerationWorkspace<Scalar>& ws) {
  const Index H = w_query.rows();
  const Index F = w_out.rows();
  const std::size_t samples = d.word_begin.size();
  ws.keys.resize(samples);
  ws.key_bias.resize(samples);
  ws.cell_values.resize(samples);
  ws.out_values.resize(samples);
  ws.previous_attention.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const auto words = d.words.middleCols(d.word_begin[k], d.word_count[k]);
    // e . (W_q h + b_q) = (W_q^T e) . h + e . b_q
    nn::assign_product(ws.keys[k], words.transpose(), w_query, scale);
    nn::assign_product(ws.key_bias[k], words.transpose(), b_query.col(0), scale);
    nn::assign_product(ws.cell_values[k], w_ih.middleCols(F, H), words);
    nn::assign_product(ws.out_values[k], w_out.rightCols(H), words);
  }
}

// The decoder's backward pass: the gradients kept for the weights (per step, columns t*B + b)
// and those carried from step t+1 back to step t (H or F x B), with scratch.
template <typename Scalar>
struct DecoderGradients {
  DecoderGradients(Index F, Index H, Index B, Index m)
      : d_y_total(F, m),
        d_gi(3 * H, m),
        d_gh(3 * H, m),
        d_query(H, m),
        g_x(Matrix<Scalar>::Zero(F, B)),
        dh(Matrix<Scalar>::Zero(H, B)),
        dc(Matrix<Scalar>::Zero(H, B)),
        d_hc(2 * H, B),
        du(F + H + kTimeFeatures, B),
        dh_prev(H, B) {}
  Matrix<Scalar> d_y_total, d_gi, d_gh, d_query;
  Matrix<Scalar> g_x;  // d loss / d x_{t+1}, from step t+1
  Matrix<Scalar> dh;   // d loss / d h_{t+1}, from step t+1
  Matrix<Scalar> dc;   // d loss / d c_{t+1}, from step t+1
  Matrix<Scalar> d_hc, du, dh_prev;
  Vector<Scalar> d_weights;
};

// Step t's context gradient g.dc back through each sample's attention c = words a,
// a = softmax(scale words^T q): into g.d_query (step t's columns) and added to d_words.
template <typename Scalar>
void attention_backward(const SequenceDecoderCache<Scalar>& d, Index t, Scalar scale,
                        DecoderGradients<Scalar>& g, Matrix<Scalar>& d_words) {
  const Index B = d.batch;
  for (Index b = 0; b < B; ++b) {
    // c = words a, a = softmax(scale words^T q).
    const Index n = d.word_count[static_cast<std::size_t>(b)];
    const auto words = d.words.middleCols(d.word_begin[static_cast<std::size_t>(b)], n);
    auto d_words_b = d_words.middleCols(d.word_begin[static_cast<std::size_t>(b)], n);
    const auto weights = d.attention.col(t * B + b).head(n);
    nn::assign_product(g.d_weights, words.transpose(), g.dc.col(b));
    nn::add_product(d_words_b, g.dc.col(b), weights.transpose());
    const Scalar mean = weights.dot(g.d_weights);
    const Vector<Scalar> d_scores =
        scale * (weights.array() * (g.d_weights.array() - mean)).matrix();
    nn::assign_product(g.d_query.col(t * B + b), words, d_scores);
    nn::add_product(d_words_b, d.query.col(t * B + b), d_scores.transpose());
  }
}

// The gathered word gradients (H x total words) back in the sentence LSTM's packed order.
template <typename Scalar>
Matrix<Scalar> packed_word_gradients(const SequenceDecoderCache<Scalar>& d,
                                     const nn::PackedLayout& layout,
                                     const Matrix<Scalar>& d_words) {
  const Index B = static_cast<Index>(d.word_count.size());
  Matrix<Scalar> d_packed(d_words.rows(), layout.total_steps());
  for (Index b = 0; b < B; ++b) {
    for (Index t = 0; t < d.word_count[static_cast<std::size_t>(b)]; ++t) {
      d_packed.col(layout.column(b, t)) =
          d_words.col(d.word_begin[static_cast<std::size_t>(b)] + t);
    }
  }
  return d_packed;
}

}  // namespace

template <typename Scalar>
void time_features(Index frame, double fps, double duration_s, Eigen::Ref<Vector<Scalar>> out) {
  const double s = static_cast<double>(frame) / fps;
  const double progress = s / duration_s;
  const double done = std::min(progress, 1.0);
  out(0) = static_cast<Scalar>(std::min(progress, 2.0));
  out(1) = static_cast<Scalar>(std::log(duration_s / kDurationReference));
  out(2) = progress >= 1.0 ? Scalar(1) : Scalar(0);
  Index k = 3;
  for (int j = 1; j <= kProgressHarmonics; ++j) {
    out(k++) = static_cast<Scalar>(std::sin(std::numbers::pi * j * done));
    out(k++) = static_cast<Scalar>(std::cos(std::numbers::pi * j * done));
  }
  for (double period : kTimePeriods_s) {
    out(k++) = static_cast<Scalar>(std::sin(2 * std::numbers::pi * s / period));
    out(k++) = static_cast<Scalar>(std::cos(2 * std::numbers::pi * s / period));
  }
}

SequenceModel::SequenceModel(const Jl2pConfig& config) : config_(config) {
  config.validate("model config");
  const Index H = config.hidden_size;
  const Index F = config.feature_dim;
  ParameterLayout layout;
  sentence_encoder_ = SentenceEncoder(layout, config);
  duration_ = nn::Linear(layout, "pe.duration", H, 1);
  cell_ = nn::GruCell(layout, "qd.cell", "", F + H + kTimeFeatures, H);
  query_ = nn::Linear(layout, "qd.query", H, H);
  output_ = nn::Linear(layout, "qd.out", 2 * H, F);
  layout_ = std::make_shared<const ParameterLayout>(std::move(layout));
}

template <typename Scalar>
ParameterBuffer<Scalar> SequenceModel::initial_parameters(std::uint64_t seed) const {
  ParameterBuffer<Scalar> params(layout_);
  nn::ParameterInitializer init(seed);
  sentence_encoder_.initialize(params, init);
  duration_.initialize(params, init);
  cell_.initialize(params, init);
  query_.initialize(params, init);
  output_.initialize(params, init);
  return params;
}

template <typename Scalar>
void SequenceModel::encode(const ParameterBuffer<Scalar>& params,
                           std::span<const Sentence> sentences,
                           SequenceModelCache<Scalar>& cache) const {
  cache.z = sentence_encoder_.forward(params, sentences, cache.sentence);
  cache.duration.resize(1, cache.z.cols());
  duration_.forward<Scalar>(params, cache.z, cache.duration);
  // Gather each sentence's word outputs into one contiguous block for the attention.
  SequenceDecoderCache<Scalar>& d = cache.decoder;
  const Matrix<Scalar>& packed = SentenceEncoder::word_outputs(cache.sentence);
  const nn::PackedLayout& layout = cache.sentence.lstm.layout;
  d.words.resize(config_.hidden_size, packed.cols());
  d.word_begin.assign(sentences.size(), 0);
  d.word_count.assign(sentences.size(), 0);
  Index next = 0;
  for (std::size_t b = 0; b < sentences.size(); ++b) {
    const Index n = static_cast<Index>(sentences[b].size());
    d.word_begin[b] = next;
    d.word_count[b] = n;
    for (Index t = 0; t < n; ++t)
      d.words.col(next + t) = packed.col(layout.column(static_cast<Index>(b), t));
    next += n;
  }
}

template <typename Scalar>
void SequenceModel::attend(const SequenceDecoderCache<Scalar>& cache, Index b,
                           const Eigen::Ref<const Vector<Scalar>>& query,
                           Eigen::Ref<Vector<Scalar>> weights,
                           Eigen::Ref<Vector<Scalar>> context) const {
  const auto words = cache.words.middleCols(cache.word_begin[static_cast<std::size_t>(b)],
                                            cache.word_count[static_cast<std::size_t>(b)]);
  const Scalar scale = Scalar(1) / std::sqrt(static_cast<Scalar>(config_.hidden_size));
  nn::assign_product(weights, words.transpose(), query, scale);
  weights = (weights.array() - weights.maxCoeff()).exp();
  weights /= weights.sum();
  nn::assign_product(context, words, weights);
}

void SequenceModel::check_decode_arguments(Index batch, Index first_rows, Index first_cols,
                                           std::span<const double> durations_s, double fps,
                                           Index steps) const {
  const Index F = config_.feature_dim;
  if (first_rows != F || first_cols != batch || steps < 1 ||
      static_cast<Index>(durations_s.size()) != batch) {
    throw InputError("sequence decoder",
                     "the first frames are " + std::to_string(first_rows) + " x " +
                         std::to_string(first_cols) + " and there are " +
                         std::to_string(durations_s.size()) + " durations for " +
                         std::to_string(batch) + " sentences; expected " + std::to_string(F) +
                         " x B, B durations and at least one step");
  }
  for (double d : durations_s) {
    if (!(d > 0) || !std::isfinite(d))
      throw InputError("sequence decoder", "a motion duration is not a positive number");
  }
  if (!(fps > 0) || !std::isfinite(fps))
    throw InputError("sequence decoder", "the frame rate is not a positive number");
}

template <typename Scalar>
const Matrix<Scalar>& SequenceModel::decode(const ParameterBuffer<Scalar>& params,
                                            const Eigen::Ref<const Matrix<Scalar>>& first_frame,
                                            std::span<const double> durations_s, double fps,
                                            Index steps, SequenceModelCache<Scalar>& cache) const {
  const Index H = config_.hidden_size;
  const Index F = config_.feature_dim;
  const Index B = cache.z.cols();
  check_decode_arguments(B, first_frame.rows(), first_frame.cols(), durations_s, fps, steps);
  SequenceDecoderCache<Scalar>& d = cache.decoder;
  const Index max_words = *std::max_element(d.word_count.begin(), d.word_count.end());
  const Index m = steps * B;
  d.steps = steps;
  d.batch = B;
  d.inputs.resize(F + H + kTimeFeatures, m);
  d.gates.resize(3 * H, m);
  d.hidden_n.resize(H, m);
  d.h.resize(H, (steps + 1) * B);
  d.query.resize(H, m);
  d.attention.setZero(max_words, m);
  d.hc.resize(2 * H, m);
  d.outputs.resize(F, m);
  d.h.leftCols(B) = cache.z;
  d.inputs.leftCols(B).topRows(F) = first_frame;
  d.inputs.leftCols(B).middleRows(F, H).setZero();  // c_0
  for (Index t = 0; t < steps; ++t) {
    auto u = d.inputs.middleCols(t * B, B);
    for (Index b = 0; b < B; ++b) {
      time_features<Scalar>(t + 1, fps, durations_s[static_cast<std::size_t>(b)],
                            u.col(b).tail(kTimeFeatures));
    }
    auto gates = d.gates.middleCols(t * B, B);
    cell_.project_input<Scalar>(params, u, gates);
    auto h_next = d.h.middleCols((t + 1) * B, B);
    cell_.step_forward<Scalar>(params, d.h.middleCols(t * B, B),
                               {gates, d.hidden_n.middleCols(t * B, B), h_next}, d.gh);
    auto q = d.query.middleCols(t * B, B);
    query_.forward<Scalar>(params, h_next, q);
    auto hc = d.hc.middleCols(t * B, B);
    hc.topRows(H) = h_next;
    for (Index b = 0; b < B; ++b) {
      attend<Scalar>(d, b, q.col(b),
                     d.attention.col(t * B + b).head(d.word_count[static_cast<std::size_t>(b)]),
                     hc.col(b).tail(H));
    }
    auto y = d.outputs.middleCols(t * B, B);
    output_.forward<Scalar>(params, hc, y);
    y += u.topRows(F);
    if (t + 1 < steps) {
      auto next = d.inputs.middleCols((t + 1) * B, B);
      next.topRows(F) = y;
      next.middleRows(F, H) = hc.bottomRows(H);
    }
  }
  return d.outputs;
}

template <typename Scalar>
void SequenceModel::generate(const ParameterBuffer<Scalar>& params,
                             const SequenceModelCache<Scalar>& encoded,
                             const Eigen::Ref<const Matrix<Scalar>>& first_frame,
                             std::span<const double> durations_s, double fps, Index steps,
                             SequenceGenerationWorkspace<Scalar>& ws,
                             Matrix<Scalar>& outputs) const {
  const Index H = config_.hidden_size;
  const Index F = config_.feature_dim;
  const Index K = kTimeFeatures;
  const Index B = encoded.z.cols();
  check_decode_arguments(B, first_frame.rows(), first_frame.cols(), durations_s, fps, steps);
  const SequenceDecoderCache<Scalar>& d = encoded.decoder;
  const auto w_ih = params[cell_.weight_ih()];  // 3H x (F + H + K): [x | c | tau] columns
  const auto w_out = params[output_.weight()];  // F x 2H: [h | c] columns
  const Scalar scale = Scalar(1) / std::sqrt(static_cast<Scalar>(H));
  const auto samples = static_cast<std::size_t>(B);
  fold_word_outputs<Scalar>(d, params[query_.weight()], params[query_.bias()], w_ih, w_out, scale,
                            ws);
  outputs.resize(F, steps * B);
  ws.x = first_frame;
  ws.h = encoded.z;
  ws.tau.resize(K, B);
  ws.gates.resize(3 * H, B);
  ws.hidden_n.resize(H, B);
  ws.h_next.resize(H, B);
  for (Index t = 0; t < steps; ++t) {
    for (Index b = 0; b < B; ++b) {
      time_features<Scalar>(t + 1, fps, durations_s[static_cast<std::size_t>(b)], ws.tau.col(b));
    }
    nn::assign_product(ws.gates, w_ih.leftCols(F), ws.x);
    nn::add_product(ws.gates, w_ih.rightCols(K), ws.tau);
    ws.gates.colwise() += params[cell_.bias_ih()].col(0);
    if (t > 0) {  // c_0 = 0
      for (std::size_t k = 0; k < samples; ++k) {
        nn::add_product(ws.gates.col(static_cast<Index>(k)), ws.cell_values[k],
                        ws.previous_attention[k]);
      }
    }
    cell_.step_forward<Scalar>(params, ws.h, {ws.gates, ws.hidden_n, ws.h_next}, ws.gh);
    ws.h.swap(ws.h_next);
    auto y = outputs.middleCols(t * B, B);
    nn::assign_product(y, w_out.leftCols(H), ws.h);
    y.colwise() += params[output_.bias()].col(0);
    y += ws.x;
    for (std::size_t k = 0; k < samples; ++k) {
      const auto b = static_cast<Index>(k);
      nn::assign_product(ws.attention, ws.keys[k], ws.h.col(b));
      ws.attention += ws.key_bias[k];
      ws.attention = (ws.attention.array() - ws.attention.maxCoeff()).exp();
      ws.attention /= ws.attention.sum();
      nn::add_product(y.col(b), ws.out_values[k], ws.attention);
      ws.previous_attention[k] = ws.attention;
    }
    ws.x = y;
  }
}

template <typename Scalar>
void SequenceModel::backward(const ParameterBuffer<Scalar>& params,
                             SequenceModelCache<Scalar>& cache,
                             const SequenceOutputGradients<Scalar>& grad_in,
                             ParameterBuffer<Scalar>& grads, Matrix<Scalar>* d_first_frame) const {
  const Index H = config_.hidden_size;
  const Index F = config_.feature_dim;
  const Index B = cache.z.cols();
  const SequenceDecoderCache<Scalar>& d = cache.decoder;
  Matrix<Scalar> dz = Matrix<Scalar>::Zero(H, B);
  Matrix<Scalar> d_words = Matrix<Scalar>::Zero(H, d.words.cols());
  if (grad_in.d_outputs.size() > 0) {
    const Index steps = d.steps;
    const Index m = steps * B;
    if (d.batch != B || grad_in.d_outputs.rows() != F || grad_in.d_outputs.cols() != m) {
      throw std::logic_error("SequenceModel::backward: d_outputs does not match the decode");
    }
    DecoderGradients<Scalar> g(F, H, B, m);
    const auto w_out = params[output_.weight()];
    const auto w_query = params[query_.weight()];
    const Scalar scale = Scalar(1) / std::sqrt(static_cast<Scalar>(H));
    for (Index t = steps; t-- > 0;) {
      auto d_y = g.d_y_total.middleCols(t * B, B);
      d_y = grad_in.d_outputs.middleCols(t * B, B) + g.g_x;
      nn::assign_product(g.d_hc, w_out.transpose(), d_y);
      g.dh += g.d_hc.topRows(H);
      g.dc += g.d_hc.bottomRows(H);
      attention_backward<Scalar>(d, t, scale, g, d_words);
      nn::add_product(g.dh, w_query.transpose(), g.d_query.middleCols(t * B, B));
      cell_.step_backward<Scalar>(params, d.gates.middleCols(t * B, B),
                                  d.hidden_n.middleCols(t * B, B), d.h.middleCols(t * B, B), g.dh,
                                  g.d_gi.middleCols(t * B, B), g.d_gh.middleCols(t * B, B),
                                  g.dh_prev);
      g.dh.swap(g.dh_prev);
      cell_.input_gradient<Scalar>(params, g.d_gi.middleCols(t * B, B), g.du);
      g.g_x = g.du.topRows(F) + d_y;  // x_t fed the cell and the residual of y_t
      g.dc = g.du.middleRows(F, H);   // c_t fed the cell (c_0 = 0: dropped after t = 0)
    }
    dz = g.dh;
    if (d_first_frame != nullptr) *d_first_frame = g.g_x;
    output_.backward<Scalar>(params, d.hc, g.d_y_total, grads, nullptr);
    query_.backward<Scalar>(params, d.h.rightCols(m), g.d_query, grads, nullptr);
    cell_.accumulate_weight_gradients<Scalar>(d.inputs, d.h.leftCols(m), g.d_gi, g.d_gh, grads);
  } else if (d_first_frame != nullptr) {
    d_first_frame->setZero(F, B);
  }
  if (grad_in.d_duration.size() > 0) {
    Matrix<Scalar> dz_duration;
    duration_.backward<Scalar>(params, cache.z, grad_in.d_duration, grads, &dz_duration);
    dz += dz_duration;
  }
  // The word gradients back into the LSTM's packed order.
  Matrix<Scalar> d_packed = packed_word_gradients<Scalar>(d, cache.sentence.lstm.layout, d_words);
  sentence_encoder_.backward<Scalar>(params, cache.sentence, dz, grads, &d_packed);
}

#define JL2P_INSTANTIATE_SEQUENCE_MODEL(S)                                                         \
  template void time_features<S>(Index, double, double, Eigen::Ref<Vector<S>>);                    \
  template ParameterBuffer<S> SequenceModel::initial_parameters<S>(std::uint64_t) const;           \
  template void SequenceModel::encode<S>(const ParameterBuffer<S>&, std::span<const Sentence>,     \
                                         SequenceModelCache<S>&) const;                            \
  template const Matrix<S>& SequenceModel::decode<S>(                                              \
      const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&, std::span<const double>,      \
      double, Index, SequenceModelCache<S>&) const;                                                \
  template void SequenceModel::generate<S>(                                                        \
      const ParameterBuffer<S>&, const SequenceModelCache<S>&, const Eigen::Ref<const Matrix<S>>&, \
      std::span<const double>, double, Index, SequenceGenerationWorkspace<S>&, Matrix<S>&) const;  \
  template void SequenceModel::backward<S>(const ParameterBuffer<S>&, SequenceModelCache<S>&,      \
                                           const SequenceOutputGradients<S>&, ParameterBuffer<S>&, \
                                           Matrix<S>*) const;
JL2P_INSTANTIATE_SEQUENCE_MODEL(float)
JL2P_INSTANTIATE_SEQUENCE_MODEL(double)
#undef JL2P_INSTANTIATE_SEQUENCE_MODEL

}  // namespace jl2p::model
