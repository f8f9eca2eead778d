#include "jl2p/training/parser_training.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "jl2p/nn/optimizer.hpp"
#include "jl2p/util/error.hpp"
#include "slice_threads.hpp"

namespace jl2p::model {
namespace {

// The share of sentences with a key that ask for one action, above which the key names it.
constexpr double kActionWordShare = 0.7;
// A pair of keys names an action only when this many sentences or more have it (a rare pair
// would name the action of its few sentences).
constexpr std::size_t kMinActionPairSentences = 20;

// Whether `sentences` sentences, `with_action` of them per action asked, ask for one action in
// kActionWordShare of them or more.
bool names_one_action(const std::map<int, std::size_t>& with_action, std::size_t sentences) {
  std::size_t most = 0;
  for (const auto& [action, n] : with_action) most = std::max(most, n);
  return sentences > 0 && static_cast<double>(most) >= kActionWordShare * double(sentences);
}

struct Sample {
  ParserInput input;
  ParserTarget target;
};

// "No clause" in every slot.
ParserTarget nothing() {
  return ParserTarget{};
}

// What the negatives are made of: per key id, whether it names an action; the ids of the keys
// that do not, with their counts (drawn by frequency).
struct NegativeSource {
  std::vector<bool> names_action;
  std::vector<std::int32_t> plain_ids;
  std::vector<double> plain_weights;
};

NegativeSource negative_source(const std::vector<Sample>& samples,
                               const std::vector<std::vector<int>>& actions, std::size_t keys) {
  std::vector<std::size_t> sentences(keys, 0);
  std::vector<std::map<int, std::size_t>> with_action(keys);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    std::set<std::int32_t> seen(samples[i].input.ids.begin(), samples[i].input.ids.end());
    for (const std::int32_t id : seen) {
      ++sentences[static_cast<std::size_t>(id)];
      for (const int action : actions[i]) ++with_action[static_cast<std::size_t>(id)][action];
    }
  }
  NegativeSource source;
  source.names_action.assign(keys, false);
  for (std::size_t id = 2; id < keys; ++id) {
    source.names_action[id] = names_one_action(with_action[id], sentences[id]);
    if (!source.names_action[id] && sentences[id] > 0) {
      source.plain_ids.push_back(static_cast<std::int32_t>(id));
      source.plain_weights.push_back(static_cast<double>(sentences[id]));
    }
  }
  return source;
}

// One sentence that asks for nothing (see the header).
Sample negative(const std::vector<Sample>& samples, const NegativeSource& source,
                std::mt19937_64& rng) {
  Sample made;
  made.target = nothing();
  const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
  if (kind == 0) {
    const Sample& from =
        samples[std::uniform_int_distribution<std::size_t>(0, samples.size() - 1)(rng)];
    made.input = from.input;
    for (std::int32_t& id : made.input.ids) {
      if (source.names_action[static_cast<std::size_t>(id)]) id = text::Vocabulary::kUnk;
    }
    return made;
  }
  const int length = std::uniform_int_distribution<int>(1, 6)(rng);
  std::discrete_distribution<std::size_t> plain(source.plain_weights.begin(),
                                                source.plain_weights.end());
  for (int i = 0; i < length; ++i) {
    const bool unknown = kind == 2 && std::bernoulli_distribution(0.5)(rng);
    made.input.ids.push_back(unknown || source.plain_ids.empty() ? text::Vocabulary::kUnk
                                                                 : source.plain_ids[plain(rng)]);
    made.input.values.push_back(std::numeric_limits<double>::quiet_NaN());
  }
  return made;
}

// A positive sample with one or two <unk> words put in at random places.
Sample with_unknown_words(const Sample& from, std::mt19937_64& rng) {
  Sample made = from;
  const int extra = std::uniform_int_distribution<int>(1, 2)(rng);
  for (int k = 0; k < extra; ++k) {
    const auto at = static_cast<std::ptrdiff_t>(
        std::uniform_int_distribution<std::size_t>(0, made.input.ids.size())(rng));
    made.input.ids.insert(made.input.ids.begin() + at, text::Vocabulary::kUnk);
    made.input.values.insert(made.input.values.begin() + at,
                             std::numeric_limits<double>::quiet_NaN());
    // The pointers' positions after the new word move by one.
    for (SlotTarget& slot : made.target) {
      for (auto& positions : slot.positions) {
        for (int& p : positions) p += p >= at ? 1 : 0;
      }
    }
  }
  return made;
}

// The loss and gradient of a batch over `threads` slices, summed in slice order.
class ParallelParserGradients {
 public:
  ParallelParserGradients(const CommandParser& parser, int threads) : parser_(parser) {
    for (int t = 0; t < threads; ++t) workers_.push_back(std::make_unique<Worker>(parser));
  }

  double compute(const ParameterBuffer<float>& params, const std::vector<const Sample*>& batch,
                 ParameterBuffer<float>& grads) {
    const std::size_t slices = std::min(workers_.size(), batch.size());
    run_slices<float>(
        static_cast<Index>(slices),
        [&](Index k) {
          Worker& w = *workers_[static_cast<std::size_t>(k)];
          const std::size_t begin = batch.size() * static_cast<std::size_t>(k) / slices;
          const std::size_t end = batch.size() * static_cast<std::size_t>(k + 1) / slices;
          w.inputs.clear();
          w.targets.clear();
          for (std::size_t i = begin; i < end; ++i) {
            w.inputs.push_back(batch[i]->input);
            w.targets.push_back(batch[i]->target);
          }
          w.loss = parser_.loss<float>(params, w.inputs, w.targets, w.workspace, &w.grads);
        },
        [&](Index k) -> const ParameterBuffer<float>& {
          return workers_[static_cast<std::size_t>(k)]->grads;
        },
        &grads);
    double loss = 0;
    for (std::size_t k = 0; k < slices; ++k) loss += workers_[k]->loss;
    return loss;
  }

 private:
  struct Worker {
    explicit Worker(const CommandParser& parser) : grads(parser.layout()) {}
    ParserWorkspace<float> workspace;
    ParameterBuffer<float> grads;
    std::vector<ParserInput> inputs;
    std::vector<ParserTarget> targets;
    double loss = 0;
  };
  const CommandParser& parser_;
  std::vector<std::unique_ptr<Worker>> workers_;
};

// Reads every training sentence as is into `read` (nothing is substituted while the
// vocabulary is made) and returns the vocabulary of the keys seen at least min_key_count times.
text::Vocabulary training_keys(const std::vector<LabelledSentence>& train,
                               const text::Lexicon& lexicon, std::size_t min_key_count,
                               std::vector<std::vector<text::ReadWord>>& read) {
  const auto everything = [](std::string_view) { return true; };
  std::vector<std::vector<std::string>> key_sentences;
  for (const LabelledSentence& sentence : train) {
    read.push_back(lexicon.read(sentence.text, "training sentence", kMaxCommandWords, everything));
    std::vector<std::string> keys;
    for (const text::ReadWord& w : read.back()) keys.push_back(w.key);
    key_sentences.push_back(std::move(keys));
  }
  return text::Vocabulary::build(key_sentences, min_key_count);
}

// The training sentences the parser can learn from, and the actions each asks for.
struct LearnableSentences {
  std::vector<Sample> samples;
  std::vector<std::vector<int>> actions;  // per sample, its clauses' actions in order
};

// The training sentences (read as `read`) as samples over `keys`; `left_out` counts those
// whose numbers the words cannot point at.
LearnableSentences learnable_sentences(const std::vector<LabelledSentence>& train,
                                       const std::vector<std::vector<text::ReadWord>>& read,
                                       const text::Vocabulary& keys, std::size_t& left_out) {
  LearnableSentences learnable;
  for (std::size_t i = 0; i < train.size(); ++i) {
    const auto target = parser_target(train[i].stated, read[i]);
    if (!target) {
      ++left_out;
      continue;
    }
    learnable.samples.push_back({parser_input(read[i], keys), *target});
    std::vector<int> asked;
    for (const Clause& clause : train[i].stated.clauses)
      asked.push_back(static_cast<int>(clause.action));
    learnable.actions.push_back(std::move(asked));
  }
  return learnable;
}

// The keys that name an action, and the pairs of adjacent keys that do where neither key alone
// does ("stand up": "stand" is as often standing still), written "stand up"; sorted.
std::vector<std::string> action_keys(const std::vector<Sample>& samples,
                                     const std::vector<std::vector<int>>& actions,
                                     const NegativeSource& source, const text::Vocabulary& keys) {
  std::vector<std::string> names;
  for (std::size_t id = 2; id < keys.size(); ++id) {
    if (source.names_action[id]) names.push_back(keys.word(static_cast<std::int32_t>(id)));
  }
  std::map<std::pair<std::int32_t, std::int32_t>, std::map<int, std::size_t>> with_action;
  std::map<std::pair<std::int32_t, std::int32_t>, std::size_t> sentences;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::vector<std::int32_t>& ids = samples[i].input.ids;
    std::set<std::pair<std::int32_t, std::int32_t>> seen;
    for (std::size_t w = 0; w + 1 < ids.size(); ++w) {
      const auto first = static_cast<std::size_t>(ids[w]),
                 second = static_cast<std::size_t>(ids[w + 1]);
      if (first >= 2 && second >= 2 && !source.names_action[first] && !source.names_action[second])
        seen.insert({ids[w], ids[w + 1]});
    }
    for (const auto& pair : seen) {
      ++sentences[pair];
      for (const int action : actions[i]) ++with_action[pair][action];
    }
  }
  for (const auto& [pair, count] : sentences) {
    if (count >= kMinActionPairSentences && names_one_action(with_action[pair], count))
      names.push_back(keys.word(pair.first) + " " + keys.word(pair.second));
  }
  std::sort(names.begin(), names.end());
  return names;
}

// One epoch's extra samples, drawn from rng in this order: negative_share of the sample count
// in negatives, then a tenth of the samples again with unknown words.
std::vector<Sample> epoch_negatives(const std::vector<Sample>& samples,
                                    const NegativeSource& source, double negative_share,
                                    std::mt19937_64& rng) {
  std::vector<Sample> negatives;  // and positives with unknown words
  const auto negative_count = static_cast<std::size_t>(negative_share * double(samples.size()));
  for (std::size_t i = 0; i < negative_count; ++i)
    negatives.push_back(negative(samples, source, rng));
  for (std::size_t i = 0; i < samples.size() / 10; ++i) {
    negatives.push_back(with_unknown_words(
        samples[std::uniform_int_distribution<std::size_t>(0, samples.size() - 1)(rng)], rng));
  }
  return negatives;
}

// One pass over `order` in batches of options.batch_size, an Adam step on each batch's mean
// (clipped) gradient. Returns the summed loss.
double train_epoch(const std::vector<const Sample*>& order, const ParserTrainingOptions& options,
                   ParallelParserGradients& gradients, nn::Adam<float>& adam,
                   ParameterBuffer<float>& params, ParameterBuffer<float>& grads) {
  double total = 0;
  for (std::size_t first = 0; first < order.size();
       first += static_cast<std::size_t>(options.batch_size)) {
    const std::vector<const Sample*> batch(
        order.begin() + static_cast<std::ptrdiff_t>(first),
        order.begin() + static_cast<std::ptrdiff_t>(std::min(
                            order.size(), first + static_cast<std::size_t>(options.batch_size))));
    total += gradients.compute(params, batch, grads);
    grads.flat() /= static_cast<float>(batch.size());
    if (options.clip_norm > 0) nn::clip_gradient_norm(grads, options.clip_norm);
    adam.step(params, grads);
  }
  return total;
}

// How well `reader` reads the validation sentences (`texts`, their texts) against their labels.
ParseAccuracy validation_accuracy(const CommandReader& reader,
                                  const std::vector<std::string>& texts,
                                  const std::vector<LabelledSentence>& validation) {
  ParseAccuracy accuracy;
  if (!validation.empty()) {
    const std::vector<ParsedCommand> parsed = reader.read(texts, "validation sentence");
    for (std::size_t i = 0; i < validation.size(); ++i)
      add_to_accuracy(accuracy, parsed[i].meaning, validation[i].stated);
  }
  return accuracy;
}

}  // namespace

std::vector<LabelledSentence> labelled_sentences(const DatasetSplit& split) {
  std::vector<LabelledSentence> sentences;
  for (const DatasetSentence& sentence : split.sentences) {
    const auto& meaning = split.motions.at(sentence.motion).meaning;
    if (meaning) sentences.push_back({sentence.text, *meaning});
  }
  return sentences;
}

void ParserTrainingOptions::validate(const std::string& where) const {
  if (epochs < 1 || batch_size < 1 || !(learning_rate > 0) || !(lr_decay > 0 && lr_decay <= 1) ||
      !(clip_norm >= 0) || !(negative_share >= 0 && negative_share <= 1) || threads < 1 ||
      network.embedding_dim < 1 || network.hidden_size < 1 || network.slot_size < 1)
    throw InputError(where, "parser training settings out of range");
}

void add_to_accuracy(ParseAccuracy& accuracy, const Meaning& read, const Meaning& stated) {
  ++accuracy.sentences;
  accuracy.exact += read == stated;
  if (read.clauses.size() != stated.clauses.size()) return;
  ++accuracy.clause_count;
  for (std::size_t c = 0; c < stated.clauses.size(); ++c) {
    const Clause& r = read.clauses[c];
    const Clause& s = stated.clauses[c];
    ++accuracy.clauses;
    const std::array<bool, kParseFieldNames.size()> right = {
        r.action == s.action, r.direction == s.direction, r.speed == s.speed,
        r.side == s.side,     r.rotation == s.rotation,   r.angle_deg == s.angle_deg,
        r.manner == s.manner, r.count == s.count,         r.duration_s == s.duration_s};
    for (std::size_t f = 0; f < right.size(); ++f) accuracy.fields[f] += right[f];
  }
}

TrainedParser train_parser(const std::vector<LabelledSentence>& train,
                           const std::vector<LabelledSentence>& validation,
                           const ParserTrainingOptions& options, const text::Lexicon& lexicon,
                           const std::function<void(const ParserEpoch&)>& on_epoch) {
  options.validate("parser training");
  if (train.empty()) throw InputError("parser training", "no labelled training sentence");
  TrainedParser trained;
  std::vector<std::vector<text::ReadWord>> read;
  trained.keys = training_keys(train, lexicon, options.min_key_count, read);
  trained.config = options.network;
  trained.config.vocabulary_size = static_cast<Index>(trained.keys.size());
  const CommandParser parser(trained.config);
  const LearnableSentences learnable =
      learnable_sentences(train, read, trained.keys, trained.left_out);
  const std::vector<Sample>& samples = learnable.samples;
  if (samples.empty()) throw InputError("parser training", "no sentence the parser can learn from");
  const NegativeSource source = negative_source(samples, learnable.actions, trained.keys.size());
  trained.action_keys = action_keys(samples, learnable.actions, source, trained.keys);

  ParameterBuffer<float> params = parser.initial_parameters<float>(options.seed);
  ParameterBuffer<float> grads(parser.layout());
  nn::Adam<float> adam(parser.layout(),
                       {.learning_rate = options.learning_rate, .lr_decay = options.lr_decay});
  ParallelParserGradients gradients(parser, options.threads);
  const CommandReader reader(parser, params, trained.keys, lexicon);
  std::vector<std::string> validation_texts;
  for (const LabelledSentence& s : validation) validation_texts.push_back(s.text);
  std::mt19937_64 rng(options.seed ^ 0x5041525345520000ull);  // "PARSER"
  double best = -1;
  for (int epoch = 1; epoch <= options.epochs; ++epoch) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Sample> negatives =
        epoch_negatives(samples, source, options.negative_share, rng);
    std::vector<const Sample*> order;
    for (const Sample& s : samples) order.push_back(&s);
    for (const Sample& s : negatives) order.push_back(&s);
    std::shuffle(order.begin(), order.end(), rng);
    const double total = train_epoch(order, options, gradients, adam, params, grads);
    adam.end_epoch();
    const ParseAccuracy accuracy = validation_accuracy(reader, validation_texts, validation);
    ParserEpoch report;
    report.epoch = epoch;
    report.train_loss = total / double(order.size());
    report.validation_exact = accuracy.exact_share();
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    trained.history.push_back(report);
    if (on_epoch) on_epoch(report);
    if (report.validation_exact > best || validation.empty()) {
      best = report.validation_exact;
      trained.params = params;
    }
  }
  return trained;
}

}  // namespace jl2p::model
