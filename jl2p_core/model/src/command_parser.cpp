#include "jl2p/model/command_parser.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "jl2p/nn/packed_sequences.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {
namespace {

// Softmax of `logits` into `out`, numerically stable.
template <typename Scalar>
void softmax(const Eigen::Ref<const Vector<Scalar>>& logits, Eigen::Ref<Vector<Scalar>> out) {
  out = (logits.array() - logits.maxCoeff()).exp();
  out /= out.sum();
}

// A pointer's distribution over [none, word 0, ..., word n-1] (n = e.cols()): the softmax of
// the none logit and the scores e_t . query of the words that are numbers (`values` not NaN);
// 0 for the other words.
template <typename Scalar>
Vector<Scalar> pointer_distribution(const Matrix<Scalar>& e, const std::vector<double>& values,
                                    const Eigen::Ref<const Vector<Scalar>>& query,
                                    Scalar none_logit) {
  const Index n = e.cols();
  Vector<Scalar> scores = Vector<Scalar>::Zero(n + 1);
  scores(0) = none_logit;
  Scalar top = none_logit;
  for (Index t = 0; t < n; ++t) {
    if (std::isnan(values[static_cast<std::size_t>(t)])) continue;
    scores(t + 1) = e.col(t).dot(query);
    top = std::max(top, scores(t + 1));
  }
  Vector<Scalar> p = Vector<Scalar>::Zero(n + 1);
  p(0) = std::exp(scores(0) - top);
  for (Index t = 0; t < n; ++t) {
    if (!std::isnan(values[static_cast<std::size_t>(t)])) p(t + 1) = std::exp(scores(t + 1) - top);
  }
  p /= p.sum();
  return p;
}

// Each sentence's word count; InputError for a sentence with no words or not one value per word.
std::vector<Index> sentence_lengths(std::span<const ParserInput> inputs) {
  std::vector<Index> lengths(inputs.size());
  for (std::size_t b = 0; b < inputs.size(); ++b) {
    if (inputs[b].ids.empty()) throw InputError("sentence " + std::to_string(b), "has no words");
    if (inputs[b].values.size() != inputs[b].ids.size())
      throw InputError("sentence " + std::to_string(b), "needs one value per word");
    lengths[b] = static_cast<Index>(inputs[b].ids.size());
  }
  return lengths;
}

// The key ids in packed order, as the forward LSTM reads them and reversed for the backward one.
template <typename Scalar>
void pack_ids(std::span<const ParserInput> inputs, const nn::PackedLayout& layout,
              ParserWorkspace<Scalar>& w) {
  const Index B = static_cast<Index>(inputs.size());
  w.forward_ids.resize(static_cast<std::size_t>(layout.total_steps()));
  w.backward_ids.resize(w.forward_ids.size());
  for (Index b = 0; b < B; ++b) {
    const auto& ids = inputs[static_cast<std::size_t>(b)].ids;
    const Index n = static_cast<Index>(ids.size());
    for (Index t = 0; t < n; ++t) {
      w.forward_ids[static_cast<std::size_t>(layout.column(b, t))] =
          ids[static_cast<std::size_t>(t)];
      w.backward_ids[static_cast<std::size_t>(layout.column(b, t))] =
          ids[static_cast<std::size_t>(n - 1 - t)];
    }
  }
}

// Per sentence the words e_t = [f_t; b_t] and each slot's attention over them, and the slot
// inputs [c_k; s; onehot(k)] (column k*B + b), from the LSTMs' sequences and the queries.
template <typename Scalar>
void attend_slots(const std::vector<Index>& lengths, const nn::PackedLayout& layout, Index H,
                  ParserWorkspace<Scalar>& w) {
  const Index B = static_cast<Index>(lengths.size());
  const Index D = 2 * H;
  const Index K = kParserSlots;
  const Matrix<Scalar>& f_seq = w.forward_lstm.layers.back().h;
  const Matrix<Scalar>& b_seq = w.backward_lstm.layers.back().h;
  w.words.resize(static_cast<std::size_t>(B));
  w.attention.resize(static_cast<std::size_t>(B));
  w.slot_input.setZero(4 * H + K, K * B);
  const Scalar scale = Scalar(1) / std::sqrt(static_cast<Scalar>(D));
  for (Index b = 0; b < B; ++b) {
    const Index n = lengths[static_cast<std::size_t>(b)];
    Matrix<Scalar>& e = w.words[static_cast<std::size_t>(b)];
    e.resize(D, n);
    for (Index t = 0; t < n; ++t) {
      e.col(t).head(H) = f_seq.col(layout.column(b, t));
      e.col(t).tail(H) = b_seq.col(layout.column(b, n - 1 - t));
    }
    Matrix<Scalar>& a = w.attention[static_cast<std::size_t>(b)];
    a.resize(n, K);
    for (Index k = 0; k < K; ++k) {
      const Vector<Scalar> scores = (e.transpose() * w.queries.col(b).segment(k * D, D)) * scale;
      softmax<Scalar>(scores, a.col(k));
      auto x = w.slot_input.col(k * B + b);
      x.head(D) = e * a.col(k);
      x.segment(D, D) = w.sentence.col(b);
      x(2 * D + k) = 1;
    }
  }
}

// The loss's gradients w.r.t. the forward pass's outputs (columns k*B + b), and per sentence
// w.r.t. its words (2H x n).
template <typename Scalar>
struct OutputGradients {
  OutputGradients(Index D, Index K, Index B)
      : logits(Matrix<Scalar>::Zero(kHeadLogits, K * B)),
        pointer(Matrix<Scalar>::Zero(2 * D, K * B)),
        none(Matrix<Scalar>::Zero(2, K * B)),
        words(static_cast<std::size_t>(B)) {}
  Matrix<Scalar> logits;
  Matrix<Scalar> pointer;
  Matrix<Scalar> none;
  std::vector<Matrix<Scalar>> words;
};

// Subtracts from `total` the log-likelihoods of the slot's wanted head classes (in column
// `column` of the logits) and sets their gradients; InputError for a class out of range.
template <typename Scalar>
void add_head_losses(const Matrix<Scalar>& logits, Index column, const SlotTarget& target,
                     Scalar& total, Matrix<Scalar>& d_logits) {
  for (std::size_t head = 0; head < kHeadClasses.size(); ++head) {
    const int wanted = target.classes[head];
    if (wanted < 0) continue;
    if (wanted >= kHeadClasses[head])
      throw InputError("parser target", "class " + std::to_string(wanted) + " out of range");
    const Index offset = kHeadOffsets[head];
    Vector<Scalar> p(kHeadClasses[head]);
    softmax<Scalar>(logits.col(column).segment(offset, kHeadClasses[head]), p);
    total -= std::log(std::max(p(wanted), Scalar(1e-30)));
    p(wanted) -= 1;
    d_logits.col(column).segment(offset, kHeadClasses[head]) = p;
  }
}

// Subtracts from `total` the log of the mass that pointer `pointer` of sentence b's slot in
// `column` puts on the right answers (the positions, or none), and adds its gradients to the
// pointer query, the none logit and the words; InputError for a position that is no number.
template <typename Scalar>
void add_pointer_loss(const ParserWorkspace<Scalar>& w, const std::vector<double>& values, Index b,
                      Index column, int pointer, const std::vector<int>& positions, Scalar& total,
                      OutputGradients<Scalar>& d) {
  const Matrix<Scalar>& e = w.words[static_cast<std::size_t>(b)];
  Matrix<Scalar>& de = d.words[static_cast<std::size_t>(b)];
  const Index n = e.cols();
  const Index D = e.rows();
  const auto query = w.pointer_queries.col(column).segment(pointer * D, D);
  const Vector<Scalar> p =
      pointer_distribution<Scalar>(e, values, query, w.none_logits(pointer, column));
  const auto is_number = [&](Index t) { return !std::isnan(values[static_cast<std::size_t>(t)]); };
  // The right answers: the stated value's positions, or none.
  Vector<Scalar> right = Vector<Scalar>::Zero(n + 1);
  if (positions.empty()) right(0) = 1;
  for (const int position : positions) {
    if (position < 0 || position >= n || !is_number(position))
      throw InputError("parser target", "a pointer to a word that is no number");
    right(position + 1) = 1;
  }
  const Scalar mass = (p.array() * right.array()).sum();
  total -= std::log(std::max(mass, Scalar(1e-30)));
  // d(-log sum_right p) / d score_j = p_j - p_j [j right] / mass.
  const Vector<Scalar> d_scores =
      (p.array() - p.array() * right.array() / std::max(mass, Scalar(1e-30))).matrix();
  d.none(pointer, column) = d_scores(0);
  auto d_query = d.pointer.col(column).segment(pointer * D, D);
  for (Index t = 0; t < n; ++t) {
    if (!is_number(t)) continue;
    d_query += d_scores(t + 1) * e.col(t);
    de.col(t) += d_scores(t + 1) * query;
  }
}

// The summed loss of the heads and pointers of every slot after forward(), with its gradients
// w.r.t. the outputs in `d`.
template <typename Scalar>
Scalar output_losses(std::span<const ParserInput> inputs, std::span<const ParserTarget> targets,
                     const ParserWorkspace<Scalar>& w, OutputGradients<Scalar>& d) {
  const Index B = static_cast<Index>(inputs.size());
  const Index K = kParserSlots;
  Scalar total = 0;
  for (Index b = 0; b < B; ++b) {
    const Matrix<Scalar>& e = w.words[static_cast<std::size_t>(b)];
    d.words[static_cast<std::size_t>(b)].setZero(e.rows(), e.cols());  // 2H x n
    const auto& values = inputs[static_cast<std::size_t>(b)].values;
    for (Index k = 0; k < K; ++k) {
      const Index column = k * B + b;
      const SlotTarget& target = targets[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)];
      add_head_losses<Scalar>(w.logits, column, target, total, d.logits);
      constexpr auto kAction = static_cast<std::size_t>(ParserHead::kAction);
      if (target.classes[kAction] == kNoClause) continue;  // no clause: no numbers to point at
      for (int pointer = 0; pointer < 2; ++pointer) {
        add_pointer_loss<Scalar>(w, values, b, column, pointer,
                                 target.positions[static_cast<std::size_t>(pointer)], total, d);
      }
    }
  }
  return total;
}

// The slot inputs' gradient (column k*B + b: [c_k; s; onehot]) back through the attention:
// added to the words' gradients, the sentences' (2H x B) and the queries' (K*2H x B).
template <typename Scalar>
void attention_backward(const ParserWorkspace<Scalar>& w, const Matrix<Scalar>& d_slot_input,
                        std::vector<Matrix<Scalar>>& d_words, Matrix<Scalar>& d_sentence,
                        Matrix<Scalar>& d_queries) {
  const Index B = d_sentence.cols();
  const Index D = d_sentence.rows();
  const Index K = kParserSlots;
  const Scalar scale = Scalar(1) / std::sqrt(static_cast<Scalar>(D));
  for (Index b = 0; b < B; ++b) {
    const Matrix<Scalar>& e = w.words[static_cast<std::size_t>(b)];
    const Matrix<Scalar>& a = w.attention[static_cast<std::size_t>(b)];
    Matrix<Scalar>& de = d_words[static_cast<std::size_t>(b)];
    for (Index k = 0; k < K; ++k) {
      const auto dx = d_slot_input.col(k * B + b);
      const auto dc = dx.head(D);
      d_sentence.col(b) += dx.segment(D, D);
      de += dc * a.col(k).transpose();
      const Vector<Scalar> da = e.transpose() * dc;
      const Vector<Scalar> d_scores =
          (a.col(k).array() * (da.array() - a.col(k).dot(da))).matrix() * scale;
      const auto query = w.queries.col(b).segment(k * D, D);
      de += query * d_scores.transpose();
      d_queries.col(b).segment(k * D, D) += e * d_scores;
    }
  }
}

// The words' gradients added to the two LSTMs' packed sequences' (H x total steps; the
// backward LSTM reads the words in reverse).
template <typename Scalar>
void scatter_word_gradients(const std::vector<Matrix<Scalar>>& d_words,
                            const nn::PackedLayout& layout, Index H, Matrix<Scalar>& d_forward_seq,
                            Matrix<Scalar>& d_backward_seq) {
  const Index B = static_cast<Index>(d_words.size());
  for (Index b = 0; b < B; ++b) {
    const Matrix<Scalar>& de = d_words[static_cast<std::size_t>(b)];
    const Index n = de.cols();
    for (Index t = 0; t < n; ++t) {
      d_forward_seq.col(layout.column(b, t)) += de.col(t).head(H);
      d_backward_seq.col(layout.column(b, n - 1 - t)) += de.col(t).tail(H);
    }
  }
}

}  // namespace

CommandParser::CommandParser(const CommandParserConfig& config) : config_(config) {
  if (config.vocabulary_size < 3 || config.embedding_dim < 1 || config.hidden_size < 1 ||
      config.slot_size < 1)
    throw InputError("parser config", "sizes must be positive (vocabulary at least 3)");
  const Index H = config.hidden_size;
  ParameterLayout layout;
  embedding_ =
      nn::Embedding(layout, "parser.embedding", config.vocabulary_size, config.embedding_dim);
  forward_ = nn::Lstm(layout, "parser.forward", config.embedding_dim, H, 1);
  backward_ = nn::Lstm(layout, "parser.backward", config.embedding_dim, H, 1);
  query_ = nn::Linear(layout, "parser.query", 2 * H, kParserSlots * 2 * H);
  slot_ = nn::Linear(layout, "parser.slot", 4 * H + kParserSlots, config.slot_size);
  heads_ = nn::Linear(layout, "parser.heads", config.slot_size, kHeadLogits);
  pointer_ = nn::Linear(layout, "parser.pointer", config.slot_size, 2 * 2 * H);
  none_ = nn::Linear(layout, "parser.none", config.slot_size, 2);
  layout_ = std::make_shared<const ParameterLayout>(std::move(layout));
}

template <typename Scalar>
ParameterBuffer<Scalar> CommandParser::initial_parameters(std::uint64_t seed) const {
  ParameterBuffer<Scalar> params(layout_);
  nn::ParameterInitializer init(seed);
  embedding_.initialize(params, init);
  forward_.initialize(params, init);
  backward_.initialize(params, init);
  query_.initialize(params, init);
  slot_.initialize(params, init);
  heads_.initialize(params, init);
  pointer_.initialize(params, init);
  none_.initialize(params, init);
  return params;
}

template <typename Scalar>
void CommandParser::forward(const ParameterBuffer<Scalar>& params,
                            std::span<const ParserInput> inputs, ParserWorkspace<Scalar>& w) const {
  const Index B = static_cast<Index>(inputs.size());
  const Index H = config_.hidden_size;
  const Index D = 2 * H;
  const Index K = kParserSlots;
  const std::vector<Index> lengths = sentence_lengths(inputs);
  const nn::PackedLayout layout = nn::PackedLayout::from_lengths(lengths);
  pack_ids(inputs, layout, w);
  embedding_.forward(params, w.forward_ids, w.forward_embedded);
  embedding_.forward(params, w.backward_ids, w.backward_embedded);
  const Matrix<Scalar> f_last =
      forward_.forward<Scalar>(params, layout, w.forward_embedded, w.forward_lstm);
  const Matrix<Scalar> b_last =
      backward_.forward<Scalar>(params, layout, w.backward_embedded, w.backward_lstm);
  w.sentence.resize(D, B);
  w.sentence.topRows(H) = f_last;
  w.sentence.bottomRows(H) = b_last;
  w.queries.resize(K * D, B);
  query_.forward<Scalar>(params, w.sentence, w.queries);
  attend_slots(lengths, layout, H, w);
  w.slot.resize(config_.slot_size, K * B);
  slot_.forward<Scalar>(params, w.slot_input, w.slot);
  w.slot = w.slot.array().tanh().matrix();
  w.logits.resize(kHeadLogits, K * B);
  heads_.forward<Scalar>(params, w.slot, w.logits);
  w.pointer_queries.resize(2 * D, K * B);
  pointer_.forward<Scalar>(params, w.slot, w.pointer_queries);
  w.none_logits.resize(2, K * B);
  none_.forward<Scalar>(params, w.slot, w.none_logits);
}

template <typename Scalar>
Scalar CommandParser::loss(const ParameterBuffer<Scalar>& params,
                           std::span<const ParserInput> inputs,
                           std::span<const ParserTarget> targets, ParserWorkspace<Scalar>& w,
                           ParameterBuffer<Scalar>* grads) const {
  if (targets.size() != inputs.size())
    throw InputError("parser batch", "needs one target per sentence");
  forward(params, inputs, w);
  const Index B = static_cast<Index>(inputs.size());
  const Index H = config_.hidden_size;
  const Index D = 2 * H;
  const Index K = kParserSlots;
  OutputGradients<Scalar> d(D, K, B);
  const Scalar total = output_losses<Scalar>(inputs, targets, w, d);
  if (grads == nullptr) return total;
  grads->set_zero();
  // Heads and pointers -> the slot vectors.
  Matrix<Scalar> d_slot;
  heads_.backward<Scalar>(params, w.slot, d.logits, *grads, &d_slot);
  Matrix<Scalar> d_from;
  pointer_.backward<Scalar>(params, w.slot, d.pointer, *grads, &d_from);
  d_slot += d_from;
  none_.backward<Scalar>(params, w.slot, d.none, *grads, &d_from);
  d_slot += d_from;
  const Matrix<Scalar> d_slot_z = (d_slot.array() * (1 - w.slot.array().square())).matrix();
  Matrix<Scalar> d_slot_input;
  slot_.backward<Scalar>(params, w.slot_input, d_slot_z, *grads, &d_slot_input);
  // The slot inputs [c; s; onehot] -> the attention, the words and the sentence.
  Matrix<Scalar> d_sentence = Matrix<Scalar>::Zero(D, B);
  Matrix<Scalar> d_queries = Matrix<Scalar>::Zero(K * D, B);
  attention_backward<Scalar>(w, d_slot_input, d.words, d_sentence, d_queries);
  Matrix<Scalar> d_from_queries;
  query_.backward<Scalar>(params, w.sentence, d_queries, *grads, &d_from_queries);
  d_sentence += d_from_queries;
  // The words and the sentence -> the two LSTMs' sequences and last states.
  const nn::PackedLayout& layout = w.forward_lstm.layout;
  Matrix<Scalar> d_forward_seq = Matrix<Scalar>::Zero(H, layout.total_steps());
  Matrix<Scalar> d_backward_seq = Matrix<Scalar>::Zero(H, layout.total_steps());
  scatter_word_gradients<Scalar>(d.words, layout, H, d_forward_seq, d_backward_seq);
  Matrix<Scalar> d_embedded;
  forward_.backward<Scalar>(params, w.forward_lstm, d_sentence.topRows(H), *grads, &d_embedded,
                            &d_forward_seq);
  embedding_.backward<Scalar>(w.forward_ids, d_embedded, *grads);
  backward_.backward<Scalar>(params, w.backward_lstm, d_sentence.bottomRows(H), *grads, &d_embedded,
                             &d_backward_seq);
  embedding_.backward<Scalar>(w.backward_ids, d_embedded, *grads);
  return total;
}

template <typename Scalar>
std::vector<ParserOutput> CommandParser::predict(const ParameterBuffer<Scalar>& params,
                                                 std::span<const ParserInput> inputs,
                                                 ParserWorkspace<Scalar>& w) const {
  forward(params, inputs, w);
  const Index B = static_cast<Index>(inputs.size());
  const Index D = 2 * config_.hidden_size;
  std::vector<ParserOutput> outputs(inputs.size());
  for (Index b = 0; b < B; ++b) {
    const Matrix<Scalar>& e = w.words[static_cast<std::size_t>(b)];
    const auto& values = inputs[static_cast<std::size_t>(b)].values;
    for (Index k = 0; k < kParserSlots; ++k) {
      const Index column = k * B + b;
      SlotOutput& out = outputs[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)];
      for (std::size_t head = 0; head < kHeadClasses.size(); ++head) {
        Vector<Scalar> p(kHeadClasses[head]);
        softmax<Scalar>(w.logits.col(column).segment(kHeadOffsets[head], kHeadClasses[head]), p);
        out.probabilities[head].assign(p.data(), p.data() + p.size());
      }
      for (int pointer = 0; pointer < 2; ++pointer) {
        const auto query = w.pointer_queries.col(column).segment(pointer * D, D);
        const Vector<Scalar> p =
            pointer_distribution<Scalar>(e, values, query, w.none_logits(pointer, column));
        const std::vector<double> scores(p.data(), p.data() + p.size());
        out.none_probability[static_cast<std::size_t>(pointer)] = scores[0];
        out.word_probabilities[static_cast<std::size_t>(pointer)].assign(scores.begin() + 1,
                                                                         scores.end());
      }
    }
  }
  return outputs;
}

#define JL2P_INSTANTIATE_PARSER(S)                                                           \
  template ParameterBuffer<S> CommandParser::initial_parameters<S>(std::uint64_t) const;     \
  template S CommandParser::loss<S>(const ParameterBuffer<S>&, std::span<const ParserInput>, \
                                    std::span<const ParserTarget>, ParserWorkspace<S>&,      \
                                    ParameterBuffer<S>*) const;                              \
  template std::vector<ParserOutput> CommandParser::predict<S>(                              \
      const ParameterBuffer<S>&, std::span<const ParserInput>, ParserWorkspace<S>&) const;
JL2P_INSTANTIATE_PARSER(float)
JL2P_INSTANTIATE_PARSER(double)
#undef JL2P_INSTANTIATE_PARSER

}  // namespace jl2p::model
