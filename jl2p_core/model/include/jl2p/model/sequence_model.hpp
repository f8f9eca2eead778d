// The sequence model: a second model kind beside JL2P that decodes a whole motion at once.
// JL2P squeezes the sentence into one vector z and restarts every 2.56 s window from it, so
// its decoder cannot know how many steps it has taken or which clause it is in. This model
// removes those limits and keeps everything else (the sentence encoder pe, the residual
// GRU decoder, the 68 z-normalised features, the trainer's curriculum):
//
//   pe: token ids -> embedding (E) -> LSTM (H, `sentence_layers` layers)
//       -> words e_1..e_n = the top layer's output at every word              (H x n)
//       -> z = the output at the last word                                    (H)
//   duration: u = Linear(z), the motion's length as ln(seconds / kDurationReference)
//   qd: for step t = 0..steps-1 (step t decodes frame t+1 from frame t):
//       input  [x_t; c_t; tau(t+1)]   x_0 = the first frame, x_t = y_{t-1}; c_0 = 0
//       h_{t+1} = GRUCell(input, h_t),  h_0 = z
//       attention over the words: q = Linear(h_{t+1}), a_w = softmax_w(e_w . q / sqrt(H)),
//       c_{t+1} = sum_w a_w e_w
//       y_t = x_t + Linear([h_{t+1}; c_{t+1}])   (frame t+1, fed back: no teacher forcing)
//   tau(k): kTimeFeatures fixed functions of the frame's time s = k / fps and of the motion's
//       duration D (time_features below): progress s / D, ln D, whether s is past D, and
//       sinusoids of the progress and of s. They are inputs, not weights.
// Unlike JL2P, output y_t is compared with ground-truth frame t+1 (the first frame is given).
// The decoder state carries across the whole motion (no window reset), the context c lets a
// later clause take over later in the motion, tau tells the decoder where in the command it is,
// and the duration head says how long the command takes when the user does not.
// Tensor names follow PyTorch's modules, as JL2P's: "pe.embedding.weight", "pe.lstm.*",
// "pe.duration.{weight,bias}", "qd.cell.*", "qd.query.{weight,bias}", "qd.out.{weight,bias}".
#pragma once

#include <span>
#include <vector>

#include "jl2p/model/jl2p_model.hpp"

namespace jl2p::model {

// Values of tau per frame.
inline constexpr Index kTimeFeatures = 19;
// The duration head's unit: u = ln(D / kDurationReference).
inline constexpr double kDurationReference = 5.0;  // seconds

// tau(k) for frame k of a motion that lasts `duration_s` seconds at `fps` (column of 19).
template <typename Scalar>
void time_features(Index frame, double fps, double duration_s, Eigen::Ref<Vector<Scalar>> out);

template <typename Scalar>
struct SequenceDecoderCache {
  Index steps = 0;
  Index batch = 0;
  // The sentences' word outputs gathered per sample: words.middleCols(word_begin[b], n_b).
  Matrix<Scalar> words;  // H x total words
  std::vector<Index> word_begin, word_count;
  Matrix<Scalar> inputs;     // (F + H + K) x steps*batch: [x_t; c_t; tau] of each step
  Matrix<Scalar> gates;      // 3H x steps*batch
  Matrix<Scalar> hidden_n;   // H x steps*batch
  Matrix<Scalar> h;          // H x (steps+1)*batch: block 0 = z, block t+1 = h_{t+1}
  Matrix<Scalar> query;      // H x steps*batch
  Matrix<Scalar> attention;  // max words x steps*batch (0 past a sentence's length)
  Matrix<Scalar> hc;         // 2H x steps*batch: [h_{t+1}; c_{t+1}], the output layer's input
  Matrix<Scalar> outputs;    // F x steps*batch: y_0 .. y_{steps-1} (frames 1..steps)
  Matrix<Scalar> gh;         // scratch
};

template <typename Scalar>
struct SequenceModelCache {
  SentenceEncoderCache<Scalar> sentence;
  SequenceDecoderCache<Scalar> decoder;
  Matrix<Scalar> z;         // H x batch
  Matrix<Scalar> duration;  // 1 x batch: the duration head's u
};

// Scratch space of SequenceModel::generate (one per thread).
template <typename Scalar>
struct SequenceGenerationWorkspace {
  // Per sample, the word outputs E folded into the weights that read the context c = E a:
  // scores = keys h + key_bias, the GRU input's context part = cell_values a, the output's
  // context part = out_values a.
  std::vector<Matrix<Scalar>> keys, cell_values, out_values;
  std::vector<Vector<Scalar>> key_bias, previous_attention;
  Matrix<Scalar> x, h, h_next, gates, hidden_n, gh, tau;
  Vector<Scalar> attention;
};

// Gradients a backward pass starts from.
template <typename Scalar>
struct SequenceOutputGradients {
  Matrix<Scalar> d_outputs;   // F x steps*batch (may be empty: no pose loss)
  Matrix<Scalar> d_duration;  // 1 x batch (may be empty: no duration loss)
};

class SequenceModel {
 public:
  explicit SequenceModel(const Jl2pConfig& config);

  const Jl2pConfig& config() const { return config_; }
  const std::shared_ptr<const ParameterLayout>& layout() const { return layout_; }
  const SentenceEncoder& sentence_encoder() const { return sentence_encoder_; }
  Index trainable_parameter_count() const { return layout_->trainable_size(); }

  template <typename Scalar>
  ParameterBuffer<Scalar> initial_parameters(std::uint64_t seed) const;

  // Encodes the sentences: cache.z, cache.duration and the decoder's word outputs.
  template <typename Scalar>
  void encode(const ParameterBuffer<Scalar>& params, std::span<const Sentence> sentences,
              SequenceModelCache<Scalar>& cache) const;
  // Decodes `steps` frames after first_frame (F x batch) for motions of durations_s (one per
  // sample, > 0) at `fps`, after encode(). Returns cache.decoder.outputs (F x steps*batch,
  // time-major: column t*batch + b is frame t+1 of sample b).
  template <typename Scalar>
  const Matrix<Scalar>& decode(const ParameterBuffer<Scalar>& params,
                               const Eigen::Ref<const Matrix<Scalar>>& first_frame,
                               std::span<const double> durations_s, double fps, Index steps,
                               SequenceModelCache<Scalar>& cache) const;
  // The same frames as decode() (equal up to float rounding) after encode() into `encoded`,
  // for inference: nothing is kept for a backward pass, and each sentence's word outputs are
  // folded into the query, cell-input and output weights once, so a step costs about what a
  // JL2P decoder step costs. Sets outputs (F x steps*batch, time-major as decode's).
  template <typename Scalar>
  void generate(const ParameterBuffer<Scalar>& params, const SequenceModelCache<Scalar>& encoded,
                const Eigen::Ref<const Matrix<Scalar>>& first_frame,
                std::span<const double> durations_s, double fps, Index steps,
                SequenceGenerationWorkspace<Scalar>& workspace, Matrix<Scalar>& outputs) const;
  // Adds the weight gradients to `grads` given the gradients of the outputs and/or of the
  // duration head; sets d_first_frame if not null.
  template <typename Scalar>
  void backward(const ParameterBuffer<Scalar>& params, SequenceModelCache<Scalar>& cache,
                const SequenceOutputGradients<Scalar>& d, ParameterBuffer<Scalar>& grads,
                Matrix<Scalar>* d_first_frame) const;

 private:
  // InputError unless first_frame is F x batch, one positive duration per sample, fps > 0 and
  // steps >= 1.
  void check_decode_arguments(Index batch, Index first_rows, Index first_cols,
                              std::span<const double> durations_s, double fps, Index steps) const;
  template <typename Scalar>
  void attend(const SequenceDecoderCache<Scalar>& cache, Index b,
              const Eigen::Ref<const Vector<Scalar>>& query, Eigen::Ref<Vector<Scalar>> weights,
              Eigen::Ref<Vector<Scalar>> context) const;

  Jl2pConfig config_;
  SentenceEncoder sentence_encoder_;
  nn::Linear duration_;
  nn::GruCell cell_;
  nn::Linear query_;
  nn::Linear output_;
  std::shared_ptr<const ParameterLayout> layout_;
};

}  // namespace jl2p::model
