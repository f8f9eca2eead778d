#include "jl2p/model/jl2p_model.hpp"

#include <string>

#include "jl2p/nn/products.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {

void Jl2pConfig::validate(const std::string& where) const {
  const auto require_positive = [&](Index value, const char* field) {
    if (value < 1) {
      throw InputError(where + ": " + field,
                       "must be at least 1 (got " + std::to_string(value) + ")");
    }
  };
  require_positive(vocabulary_size, "vocabulary_size");
  require_positive(embedding_dim, "embedding_dim");
  require_positive(hidden_size, "hidden_size");
  require_positive(sentence_layers, "sentence_layers");
  require_positive(feature_dim, "feature_dim");
}

SentenceEncoder::SentenceEncoder(ParameterLayout& layout, const Jl2pConfig& config)
    : embedding_(layout, "pe.embedding", config.vocabulary_size, config.embedding_dim,
                 config.train_embedding),
      lstm_(layout, "pe.lstm", config.embedding_dim, config.hidden_size, config.sentence_layers) {}

template <typename Scalar>
void SentenceEncoder::initialize(ParameterBuffer<Scalar>& params,
                                 nn::ParameterInitializer& init) const {
  embedding_.initialize(params, init);
  lstm_.initialize(params, init);
}

template <typename Scalar>
Matrix<Scalar> SentenceEncoder::forward(const ParameterBuffer<Scalar>& params,
                                        std::span<const Sentence> sentences,
                                        SentenceEncoderCache<Scalar>& cache) const {
  std::vector<Index> lengths(sentences.size());
  for (std::size_t b = 0; b < sentences.size(); ++b) {
    if (sentences[b].empty()) {
      throw InputError("sentence " + std::to_string(b), "has no words");
    }
    lengths[b] = static_cast<Index>(sentences[b].size());
  }
  const nn::PackedLayout layout = nn::PackedLayout::from_lengths(lengths);
  cache.packed_ids.resize(static_cast<std::size_t>(layout.total_steps()));
  for (std::size_t b = 0; b < sentences.size(); ++b) {
    for (std::size_t t = 0; t < sentences[b].size(); ++t) {
      cache.packed_ids[static_cast<std::size_t>(
          layout.column(static_cast<Index>(b), static_cast<Index>(t)))] = sentences[b][t];
    }
  }
  embedding_.forward(params, cache.packed_ids, cache.embedded);
  return lstm_.forward<Scalar>(params, layout, cache.embedded, cache.lstm);
}

template <typename Scalar>
void SentenceEncoder::backward(const ParameterBuffer<Scalar>& params,
                               SentenceEncoderCache<Scalar>& cache,
                               const Eigen::Ref<const Matrix<Scalar>>& dz,
                               ParameterBuffer<Scalar>& grads,
                               const Matrix<Scalar>* d_words) const {
  const bool train_embedding = grads.layout().entry(embedding_.weight()).trainable;
  lstm_.backward<Scalar>(params, cache.lstm, dz, grads,
                         train_embedding ? &cache.d_embedded : nullptr, d_words);
  if (train_embedding) embedding_.backward<Scalar>(cache.packed_ids, cache.d_embedded, grads);
}

PoseEncoder::PoseEncoder(ParameterLayout& layout, const Jl2pConfig& config)
    : gru_(layout, "qe.gru", config.feature_dim, config.hidden_size) {}

PoseDecoder::PoseDecoder(ParameterLayout& layout, const Jl2pConfig& config)
    : cell_(layout, "qd.cell", "", config.feature_dim, config.hidden_size),
      output_(layout, "qd.out", config.hidden_size, config.feature_dim) {}

template <typename Scalar>
void PoseDecoder::initialize(ParameterBuffer<Scalar>& params,
                             nn::ParameterInitializer& init) const {
  cell_.initialize(params, init);
  output_.initialize(params, init);
}

template <typename Scalar>
const Matrix<Scalar>& PoseDecoder::forward(const ParameterBuffer<Scalar>& params,
                                           const Eigen::Ref<const Matrix<Scalar>>& z,
                                           const Eigen::Ref<const Matrix<Scalar>>& first_frame,
                                           Index steps, PoseDecoderCache<Scalar>& cache) const {
  const Index H = cell_.hidden_size();
  const Index F = cell_.input_size();
  const Index B = z.cols();
  if (z.rows() != H || first_frame.rows() != F || first_frame.cols() != B || steps < 1) {
    throw InputError("pose decoder",
                     "z is " + std::to_string(z.rows()) + " x " + std::to_string(B) +
                         " and the first frame " + std::to_string(first_frame.rows()) + " x " +
                         std::to_string(first_frame.cols()) + "; expected " + std::to_string(H) +
                         " x B and " + std::to_string(F) + " x B, and at least one step");
  }
  cache.steps = steps;
  cache.batch = B;
  cache.inputs.resize(F, steps * B);
  cache.gates.resize(3 * H, steps * B);
  cache.hidden_n.resize(H, steps * B);
  cache.h.resize(H, (steps + 1) * B);
  cache.outputs.resize(F, steps * B);
  cache.inputs.leftCols(B) = first_frame;
  cache.h.leftCols(B) = z;
  for (Index t = 0; t < steps; ++t) {
    const auto x = cache.inputs.middleCols(t * B, B);
    cell_.project_input<Scalar>(params, x, cache.gates.middleCols(t * B, B));
    cell_.step_forward<Scalar>(
        params, cache.h.middleCols(t * B, B),
        {cache.gates.middleCols(t * B, B), cache.hidden_n.middleCols(t * B, B),
         cache.h.middleCols((t + 1) * B, B)},
        cache.gh);
    auto y = cache.outputs.middleCols(t * B, B);
    output_.forward<Scalar>(params, cache.h.middleCols((t + 1) * B, B), y);
    y += x;
    if (t + 1 < steps) cache.inputs.middleCols((t + 1) * B, B) = y;
  }
  return cache.outputs;
}

template <typename Scalar>
void PoseDecoder::backward(const ParameterBuffer<Scalar>& params,
                           const PoseDecoderCache<Scalar>& cache,
                           const Eigen::Ref<const Matrix<Scalar>>& d_outputs,
                           ParameterBuffer<Scalar>& grads, Matrix<Scalar>& dz,
                           Matrix<Scalar>* d_first_frame) const {
  const Index H = cell_.hidden_size();
  const Index F = cell_.input_size();
  const Index B = cache.batch;
  const Index m = cache.steps * B;
  Matrix<Scalar> d_y_total(F, m);  // loss gradient + gradient through the fed-back input
  Matrix<Scalar> d_gi(3 * H, m), d_gh(3 * H, m);
  Matrix<Scalar> d_x = Matrix<Scalar>::Zero(F, B);  // d loss / d x_t, from step t+1
  Matrix<Scalar> dh = Matrix<Scalar>::Zero(H, B);   // d loss / d h_t, from step t+1
  Matrix<Scalar> dh_prev(H, B);
  const auto w_out = params[output_.weight()];
  for (Index t = cache.steps; t-- > 0;) {
    auto d_y = d_y_total.middleCols(t * B, B);
    d_y = d_outputs.middleCols(t * B, B) + d_x;
    nn::add_product(dh, w_out.transpose(), d_y);
    cell_.step_backward<Scalar>(params, cache.gates.middleCols(t * B, B),
                                cache.hidden_n.middleCols(t * B, B), cache.h.middleCols(t * B, B),
                                dh, d_gi.middleCols(t * B, B), d_gh.middleCols(t * B, B), dh_prev);
    dh.swap(dh_prev);
    // x_t fed the cell's input and the residual of y_t.
    cell_.input_gradient<Scalar>(params, d_gi.middleCols(t * B, B), d_x);
    d_x += d_y;
  }
  dz = dh;
  if (d_first_frame != nullptr) *d_first_frame = d_x;
  output_.backward<Scalar>(params, cache.h.rightCols(m), d_y_total, grads, nullptr);
  cell_.accumulate_weight_gradients<Scalar>(cache.inputs, cache.h.leftCols(m), d_gi, d_gh, grads);
}

Jl2pModel::Jl2pModel(const Jl2pConfig& config) : config_(config) {
  config.validate("model config");
  ParameterLayout layout;
  sentence_encoder_ = SentenceEncoder(layout, config);
  pose_encoder_ = PoseEncoder(layout, config);
  pose_decoder_ = PoseDecoder(layout, config);
  layout_ = std::make_shared<const ParameterLayout>(std::move(layout));
}

template <typename Scalar>
ParameterBuffer<Scalar> Jl2pModel::initial_parameters(std::uint64_t seed) const {
  ParameterBuffer<Scalar> params(layout_);
  nn::ParameterInitializer init(seed);
  sentence_encoder_.initialize(params, init);
  pose_encoder_.initialize(params, init);
  pose_decoder_.initialize(params, init);
  return params;
}

#define JL2P_INSTANTIATE_MODEL(S)                                                                 \
  template void SentenceEncoder::initialize<S>(ParameterBuffer<S>&, nn::ParameterInitializer&)    \
      const;                                                                                      \
  template Matrix<S> SentenceEncoder::forward<S>(                                                 \
      const ParameterBuffer<S>&, std::span<const Sentence>, SentenceEncoderCache<S>&) const;      \
  template void SentenceEncoder::backward<S>(const ParameterBuffer<S>&, SentenceEncoderCache<S>&, \
                                             const Eigen::Ref<const Matrix<S>>&,                  \
                                             ParameterBuffer<S>&, const Matrix<S>*) const;        \
  template void PoseDecoder::initialize<S>(ParameterBuffer<S>&, nn::ParameterInitializer&) const; \
  template const Matrix<S>& PoseDecoder::forward<S>(                                              \
      const ParameterBuffer<S>&, const Eigen::Ref<const Matrix<S>>&,                              \
      const Eigen::Ref<const Matrix<S>>&, Index, PoseDecoderCache<S>&) const;                     \
  template void PoseDecoder::backward<S>(const ParameterBuffer<S>&, const PoseDecoderCache<S>&,   \
                                         const Eigen::Ref<const Matrix<S>>&, ParameterBuffer<S>&, \
                                         Matrix<S>&, Matrix<S>*) const;                           \
  template ParameterBuffer<S> Jl2pModel::initial_parameters<S>(std::uint64_t) const;
JL2P_INSTANTIATE_MODEL(float)
JL2P_INSTANTIATE_MODEL(double)
#undef JL2P_INSTANTIATE_MODEL

}  // namespace jl2p::model
