// The JL2P network (Ahuja & Morency 2019, Section 4): sentence encoder pe, pose encoder qe and
// pose decoder qd over one shared ParameterLayout.
//
//   pe: token ids -> embedding (E) -> LSTM (H, `sentence_layers` layers, variable lengths)
//       -> z = top layer's hidden state at each sentence's last word          (H x batch)
//   qe: pose window (F x steps*batch) -> GRU (H) -> z = output at the last frame (H x batch)
//   qd: GRU cell with h_0 = z and x_0 = the window's first ground-truth frame; for t = 1..steps
//       h_t = cell(x_{t-1}, h_{t-1}),  y_t = x_{t-1} + Linear(h_t),  x_t = y_t (fed back, no
//       teacher forcing). Every output frame y_1..y_steps is compared with ground truth frames
//       1..steps, the first included (as the authors' code does; docs/DESIGN.md).
// Frames are F = 68 z-normalised "rifke" features (jl2p/motion/features.hpp). Batches are
// column-major with one column per sample; pose sequences are time-major: column t*batch + b is
// frame t of sample b. Tensor names follow PyTorch's modules ("pe.lstm.weight_ih_l0",
// "qd.cell.weight_hh", "qd.out.bias", ...) so weights can be cross-checked against torch. The model
// object is immutable structure (sizes, tensor handles); weights live in a ParameterBuffer and
// scratch space in per-thread caches, so one model serves many threads.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "jl2p/nn/embedding.hpp"
#include "jl2p/nn/gru.hpp"
#include "jl2p/nn/linear.hpp"
#include "jl2p/nn/lstm.hpp"

namespace jl2p::model {

using nn::Index;
using nn::Matrix;
using nn::ParameterBuffer;
using nn::ParameterLayout;
using nn::Vector;

struct Jl2pConfig {
  Index vocabulary_size = 0;    // words of the vocabulary, <pad> and <unk> included
  Index embedding_dim = 300;    // word-vector size E (300 for word2vec GoogleNews)
  Index hidden_size = 1024;     // H: LSTM, GRU and decoder state size, = the size of z
  int sentence_layers = 2;      // LSTM layers of pe
  Index feature_dim = 68;       // F: values per frame
  bool train_embedding = true;  // false: the word vectors are frozen (pre-trained)

  // InputError naming `where` and the field if a size is not positive.
  void validate(const std::string& where) const;
};

// One sentence as token ids (indices into the vocabulary, at least one).
using Sentence = std::vector<std::int32_t>;

template <typename Scalar>
struct SentenceEncoderCache {
  std::vector<std::int32_t> packed_ids;  // token of each packed column
  Matrix<Scalar> embedded;               // E x total words
  nn::LstmCache<Scalar> lstm;
  Matrix<Scalar> d_embedded;
};

class SentenceEncoder {
 public:
  SentenceEncoder() = default;
  SentenceEncoder(ParameterLayout& layout, const Jl2pConfig& config);

  const nn::Embedding& embedding() const { return embedding_; }
  const nn::Lstm& lstm() const { return lstm_; }

  template <typename Scalar>
  void initialize(ParameterBuffer<Scalar>& params, nn::ParameterInitializer& init) const;
  // z (H x sentences.size()). An empty sentence or an unknown token id is an InputError.
  template <typename Scalar>
  Matrix<Scalar> forward(const ParameterBuffer<Scalar>& params, std::span<const Sentence> sentences,
                         SentenceEncoderCache<Scalar>& cache) const;
  // Adds the gradients of the loss given dz = d loss / d z (H x batch) to `grads`; and, if
  // d_words is not null, the gradient w.r.t. every word's output (word_outputs' layout).
  template <typename Scalar>
  void backward(const ParameterBuffer<Scalar>& params, SentenceEncoderCache<Scalar>& cache,
                const Eigen::Ref<const Matrix<Scalar>>& dz, ParameterBuffer<Scalar>& grads,
                const Matrix<Scalar>* d_words = nullptr) const;
  // After forward: the top LSTM layer's output at every word (H x total words, packed: word t of
  // sentence b is column cache.lstm.layout.column(b, t)).
  template <typename Scalar>
  static const Matrix<Scalar>& word_outputs(const SentenceEncoderCache<Scalar>& cache) {
    return cache.lstm.layers.back().h;
  }

 private:
  nn::Embedding embedding_;
  nn::Lstm lstm_;
};

class PoseEncoder {
 public:
  PoseEncoder() = default;
  PoseEncoder(ParameterLayout& layout, const Jl2pConfig& config);

  const nn::Gru& gru() const { return gru_; }

  template <typename Scalar>
  void initialize(ParameterBuffer<Scalar>& params, nn::ParameterInitializer& init) const {
    gru_.initialize(params, init);
  }
  // poses: (F x steps*batch) time-major. Returns z (H x batch).
  template <typename Scalar>
  Matrix<Scalar> forward(const ParameterBuffer<Scalar>& params,
                         const Eigen::Ref<const Matrix<Scalar>>& poses, Index steps,
                         nn::GruCache<Scalar>& cache) const {
    return gru_.forward<Scalar>(params, poses, steps, cache);
  }
  template <typename Scalar>
  void backward(const ParameterBuffer<Scalar>& params, const nn::GruCache<Scalar>& cache,
                const Eigen::Ref<const Matrix<Scalar>>& dz, ParameterBuffer<Scalar>& grads) const {
    gru_.backward<Scalar>(params, cache, dz, grads, nullptr);
  }

 private:
  nn::Gru gru_;
};

template <typename Scalar>
struct PoseDecoderCache {
  Index steps = 0;
  Index batch = 0;
  Matrix<Scalar> inputs;    // F x steps*batch: x_0 .. x_{steps-1}
  Matrix<Scalar> gates;     // 3H x steps*batch: r, z, n of each step
  Matrix<Scalar> hidden_n;  // H x steps*batch
  Matrix<Scalar> h;         // H x (steps+1)*batch: block 0 = z, block t = h_t
  Matrix<Scalar> outputs;   // F x steps*batch: y_1 .. y_steps
  Matrix<Scalar> gh;        // scratch
};

class PoseDecoder {
 public:
  PoseDecoder() = default;
  PoseDecoder(ParameterLayout& layout, const Jl2pConfig& config);

  const nn::GruCell& cell() const { return cell_; }
  const nn::Linear& output() const { return output_; }

  template <typename Scalar>
  void initialize(ParameterBuffer<Scalar>& params, nn::ParameterInitializer& init) const;

  // Decodes `steps` frames from z (H x batch) and x_0 = first_frame (F x batch). Returns
  // cache.outputs (F x steps*batch, time-major).
  template <typename Scalar>
  const Matrix<Scalar>& forward(const ParameterBuffer<Scalar>& params,
                                const Eigen::Ref<const Matrix<Scalar>>& z,
                                const Eigen::Ref<const Matrix<Scalar>>& first_frame, Index steps,
                                PoseDecoderCache<Scalar>& cache) const;

  // d_outputs: d loss / d outputs. Adds the weight gradients to `grads`, sets dz (H x batch)
  // and, if not null, d_first_frame (F x batch).
  template <typename Scalar>
  void backward(const ParameterBuffer<Scalar>& params, const PoseDecoderCache<Scalar>& cache,
                const Eigen::Ref<const Matrix<Scalar>>& d_outputs, ParameterBuffer<Scalar>& grads,
                Matrix<Scalar>& dz, Matrix<Scalar>* d_first_frame) const;

 private:
  nn::GruCell cell_;
  nn::Linear output_;
};

class Jl2pModel {
 public:
  explicit Jl2pModel(const Jl2pConfig& config);

  const Jl2pConfig& config() const { return config_; }
  const std::shared_ptr<const ParameterLayout>& layout() const { return layout_; }
  const SentenceEncoder& sentence_encoder() const { return sentence_encoder_; }
  const PoseEncoder& pose_encoder() const { return pose_encoder_; }
  const PoseDecoder& pose_decoder() const { return pose_decoder_; }
  // Number of trainable scalars (frozen word vectors excluded).
  Index trainable_parameter_count() const { return layout_->trainable_size(); }

  // Fresh weights with PyTorch's default initialisation, deterministic for a seed.
  template <typename Scalar>
  ParameterBuffer<Scalar> initial_parameters(std::uint64_t seed) const;

 private:
  Jl2pConfig config_;
  SentenceEncoder sentence_encoder_;
  PoseEncoder pose_encoder_;
  PoseDecoder pose_decoder_;
  std::shared_ptr<const ParameterLayout> layout_;
};

}  // namespace jl2p::model
