// The command parser: a learned reading of a sentence into up to three clauses, each with its
// action and attributes as separate factors, trained on the corpus's labels. What the plan
// model understood, before anything moves.
//
//   words   key ids (jl2p/text/lexicon.hpp) -> embedding (E) -> a forward and a backward LSTM
//           (H each): e_w = [f_w; b_w] (2H) per word; the sentence s = [f_last; b_first] (2H)
//   slot k  (k = 0, 1, 2: the clauses in the order they are done)
//           q_k = Q_k s (the slot's query), a_k = softmax_w(e_w . q_k / sqrt(2H)),
//           c_k = sum_w a_kw e_w, g_k = tanh(G [c_k; s; onehot(k)])        (S)
//   heads   from g_k, one softmax per factor of clause_factors.hpp: action (kActionCount +
//           "no clause"), direction (none + 8), speed (none + 3), side (none + 3), rotation
//           (none + 2), angle (none, 90, 180, 360), manner (none + 6)
//   numbers two pointers from g_k, the count and the duration: softmax over {none} and the
//           sentence's number tokens, score_w = e_w . U_p g_k, none = V_p g_k; the value comes
//           from the pointed token, so any number the sentence says can be read.
// A slot past the last clause says "no clause"; a sentence with no action says it in slot 0.
// Loss: the sum of each head's cross-entropy (a slot with no clause trains its action head
// only; a pointer whose value several tokens hold counts them all as right).
// Tensor names: "parser.embedding.weight", "parser.forward.*", "parser.backward.*" (LSTMs),
// "parser.query.*", "parser.slot.*", "parser.heads.*", "parser.pointer.*", "parser.none.*".
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "jl2p/model/clause_factors.hpp"
#include "jl2p/nn/embedding.hpp"
#include "jl2p/nn/linear.hpp"
#include "jl2p/nn/lstm.hpp"
#include "jl2p/nn/parameters.hpp"

namespace jl2p::model {

using nn::Index;
using nn::Matrix;
using nn::ParameterBuffer;
using nn::ParameterLayout;
using nn::Vector;

struct CommandParserConfig {
  Index vocabulary_size = 0;  // keys, <pad> and <unk> included
  Index embedding_dim = 64;
  Index hidden_size = 96;  // each direction's LSTM
  Index slot_size = 128;   // g_k
};

inline constexpr Index kParserSlots = 3;
// The heads' segments of the slot's logits, in order: one per clause factor, each a class per
// value of its factor; the action head has one more, "no clause".
using ParserHead = ClauseFactor;
inline constexpr std::size_t kParserHeads = kClauseFactorCount;
inline constexpr int kNoClause = kActionCount;  // the action head's extra class
inline constexpr std::array<Index, kParserHeads> kHeadClasses = [] {
  std::array<Index, kParserHeads> classes{};
  for (std::size_t h = 0; h < kParserHeads; ++h) classes[h] = kFactorClasses[h];
  classes[static_cast<std::size_t>(ParserHead::kAction)] += 1;
  return classes;
}();
// Where each head's segment starts in the logits, and their total.
inline constexpr std::array<Index, kParserHeads> kHeadOffsets = [] {
  std::array<Index, kParserHeads> offsets{};
  for (std::size_t h = 1; h < kParserHeads; ++h) offsets[h] = offsets[h - 1] + kHeadClasses[h - 1];
  return offsets;
}();
inline constexpr Index kHeadLogits = kHeadOffsets.back() + kHeadClasses.back();
enum class ParserPointer { kCount, kDuration };

// One sentence: its key ids and each word's number value (NaN for a word).
struct ParserInput {
  std::vector<std::int32_t> ids;
  std::vector<double> values;
};

// What one slot should say. A class of -1 is not trained (a slot with no clause).
struct SlotTarget {
  std::array<int, kParserHeads> classes = [] {
    std::array<int, kParserHeads> untrained{};
    untrained.fill(-1);
    untrained[static_cast<std::size_t>(ParserHead::kAction)] = kNoClause;
    return untrained;
  }();
  // Per pointer: the word positions whose value is the stated one; empty: none stated.
  std::array<std::vector<int>, 2> positions;
};
using ParserTarget = std::array<SlotTarget, kParserSlots>;

// What the parser says of one slot.
struct SlotOutput {
  std::array<std::vector<double>, kParserHeads> probabilities;  // per head, per class
  // Per pointer: the probability of "none" and of each word (0 for a word that is no number).
  std::array<double, 2> none_probability = {1, 1};
  std::array<std::vector<double>, 2> word_probabilities;
};
using ParserOutput = std::array<SlotOutput, kParserSlots>;

template <typename Scalar>
struct ParserWorkspace {
  std::vector<std::int32_t> forward_ids, backward_ids;  // packed
  Matrix<Scalar> forward_embedded, backward_embedded;
  nn::LstmCache<Scalar> forward_lstm, backward_lstm;
  Matrix<Scalar> sentence;                // 2H x B
  Matrix<Scalar> queries;                 // K*2H x B
  std::vector<Matrix<Scalar>> words;      // per sample: 2H x n
  std::vector<Matrix<Scalar>> attention;  // per sample: n x K
  Matrix<Scalar> slot_input;              // (4H + K) x K*B, column k*B + b
  Matrix<Scalar> slot;                    // S x K*B (tanh)
  Matrix<Scalar> logits;                  // kHeadLogits x K*B
  Matrix<Scalar> pointer_queries;         // 2*2H x K*B (count, duration)
  Matrix<Scalar> none_logits;             // 2 x K*B
};

class CommandParser {
 public:
  explicit CommandParser(const CommandParserConfig& config);

  const CommandParserConfig& config() const { return config_; }
  const std::shared_ptr<const ParameterLayout>& layout() const { return layout_; }

  template <typename Scalar>
  ParameterBuffer<Scalar> initial_parameters(std::uint64_t seed) const;

  // The summed loss of the batch; if grads is not null it is SET to its gradient. InputError
  // for an empty sentence, an id outside the vocabulary or values not one per word.
  template <typename Scalar>
  Scalar loss(const ParameterBuffer<Scalar>& params, std::span<const ParserInput> inputs,
              std::span<const ParserTarget> targets, ParserWorkspace<Scalar>& workspace,
              ParameterBuffer<Scalar>* grads) const;
  // The heads' probabilities for each sentence.
  template <typename Scalar>
  std::vector<ParserOutput> predict(const ParameterBuffer<Scalar>& params,
                                    std::span<const ParserInput> inputs,
                                    ParserWorkspace<Scalar>& workspace) const;

 private:
  template <typename Scalar>
  void forward(const ParameterBuffer<Scalar>& params, std::span<const ParserInput> inputs,
               ParserWorkspace<Scalar>& workspace) const;

  CommandParserConfig config_;
  nn::Embedding embedding_;
  nn::Lstm forward_, backward_;
  nn::Linear query_;    // 2H -> K*2H
  nn::Linear slot_;     // 4H + K -> S
  nn::Linear heads_;    // S -> kHeadLogits
  nn::Linear pointer_;  // S -> 2*2H
  nn::Linear none_;     // S -> 2
  std::shared_ptr<const ParameterLayout> layout_;
};

}  // namespace jl2p::model
