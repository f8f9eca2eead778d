// Training the command parser on a corpus's labelled sentences (jl2p/model/command_parser.hpp).
//
// Samples: every training sentence with its stated meaning, read by the lexicon; a sentence
// whose stated count or duration no number token holds is left out (counted). Each epoch a
// tenth of them again with one or two <unk> words put in (a word the parser does not know
// beside an action it does, "bow to the audience", still asks for the action). Besides them,
// `negative_share` as many sentences that ask for nothing, made anew each epoch from the
// training sentences so the parser learns to say "no clause": a sentence with every action word
// replaced by <unk>, a few words that name no action ("left three times", "please"), <unk>s
// among them. A word names an action when at least 70% of the training sentences holding it
// ask for one action (the corpus's statistics, not a list).
// Adam with gradient clipping and a learning rate that decays per epoch; the batch is cut
// into `threads` slices summed in slice order (the same weights on every run for a thread count).
// After each epoch the validation sentences are read; the weights of the best epoch (exact
// meanings) are kept.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "jl2p/data/dataset.hpp"
#include "jl2p/model/command_reader.hpp"

namespace jl2p::model {

struct LabelledSentence {
  std::string text;
  Meaning stated;
};

// The split's sentences whose motion has a stated meaning, in order.
std::vector<LabelledSentence> labelled_sentences(const DatasetSplit& split);

struct ParserTrainingOptions {
  CommandParserConfig network;  // vocabulary_size comes from the keys
  int epochs = 12;
  Index batch_size = 64;
  double learning_rate = 2e-3;
  double lr_decay = 0.9;  // per epoch
  double clip_norm = 5;
  double negative_share = 0.2;
  std::size_t min_key_count = 2;  // keys seen fewer times in training are <unk>
  std::uint64_t seed = 11212;
  int threads = 2;

  void validate(const std::string& where) const;
};

// The fields a read clause is compared by, in this order: the clause factors
// (jl2p/model/clause_factors.hpp), then the count and the duration.
inline constexpr std::array<const char*, 9> kParseFieldNames = {
    "action", "direction", "speed", "side", "rotation", "angle", "manner", "count", "duration"};

// How well meanings were read: the whole meaning, and per field among the clauses whose
// number of clauses was read right.
struct ParseAccuracy {
  std::size_t sentences = 0, exact = 0, clause_count = 0;
  std::size_t clauses = 0;                                    // clauses compared field by field
  std::array<std::size_t, kParseFieldNames.size()> fields{};  // right, per kParseFieldNames
  double exact_share() const { return sentences == 0 ? 0 : double(exact) / double(sentences); }
};
void add_to_accuracy(ParseAccuracy& accuracy, const Meaning& read, const Meaning& stated);

struct ParserEpoch {
  int epoch = 0;
  double train_loss = 0;  // mean per sentence
  double validation_exact = 0;
  double seconds = 0;
};

struct TrainedParser {
  text::Vocabulary keys;
  CommandParserConfig config;
  ParameterBuffer<float> params;
  std::vector<ParserEpoch> history;
  std::size_t left_out = 0;  // training sentences whose numbers the words cannot point at
  // The keys that name an action (see above), and the pairs of adjacent keys that do where
  // neither alone does, as "stand up"; sorted. A refusal says so when a sentence has none (not
  // a refusal by itself: "hands up" names an action with no such word).
  std::vector<std::string> action_keys;
};

// InputError if there are no labelled training sentences.
TrainedParser train_parser(const std::vector<LabelledSentence>& train,
                           const std::vector<LabelledSentence>& validation,
                           const ParserTrainingOptions& options, const text::Lexicon& lexicon,
                           const std::function<void(const ParserEpoch&)>& on_epoch = {});

}  // namespace jl2p::model
