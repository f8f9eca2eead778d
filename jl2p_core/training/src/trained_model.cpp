// What training leaves: the plan model's parser, tables and refusal threshold (trained after
// its decoder), and the trained model with its training record.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "jl2p/nn/kernels.hpp"
#include "jl2p/text/lexicon.hpp"
#include "jl2p/util/log.hpp"
#include "trainer_state.hpp"

namespace jl2p::model {

void Trainer::State::finish_plan() {
  ParserTrainingOptions options;
  options.network = {.embedding_dim = config.parser_embedding_dim,
                     .hidden_size = config.parser_hidden_size,
                     .slot_size = config.parser_slot_size};
  options.epochs = config.parser_epochs;
  options.lr_decay = config.parser_lr_decay;
  options.seed = config.parser_seed.value_or(config.seed);
  options.threads = config.threads;
  const text::Lexicon& lexicon = text::Lexicon::installed();
  parser =
      train_parser(parser_train, parser_validation, options, lexicon, [](const ParserEpoch& e) {
        log_info("parser epoch ", e.epoch, ": loss ", e.train_loss,
                 ", validation meanings read exactly ", 100 * e.validation_exact, "%");
      });
  std::vector<Performance> performances;
  for (const DatasetMotion& motion : train_split.motions) {
    if (motion.performance) performances.push_back(*motion.performance);
  }
  plan_tables = PlanTables::fit(performances, train_split.fps);
  // The refusal: below the confidence of all but the least sure 1% of the validation
  // sentences (all of which ask for something), and never above 0.5.
  const CommandParser parser_network(parser->config);
  const CommandReader reader(parser_network, parser->params, parser->keys, lexicon);
  std::vector<std::string> texts;
  for (const LabelledSentence& sentence : parser_validation) texts.push_back(sentence.text);
  std::vector<double> confidences;
  if (!texts.empty()) {
    for (const ParsedCommand& parsed : reader.read(texts, "validation sentence"))
      confidences.push_back(parsed.meaning.clauses.empty() ? 0.0 : parsed.confidence);
    std::sort(confidences.begin(), confidences.end());
    refusal_confidence =
        std::min(0.5, confidences[static_cast<std::size_t>(0.01 * double(confidences.size()))]);
  }
  log_info("plan: refusing parses less sure than ", refusal_confidence);
}

TrainedModel Trainer::State::trained_model() const {
  TrainedModel model;
  model.kind = config.model;
  model.network = network;
  model.sequence = sequence;
  if (plan) {
    model.plan = plan;
    model.parser = std::make_shared<const CommandParser>(parser->config);
    model.parser_weights = parser->params;
    model.plan_tables = plan_tables;
    model.refusal_confidence = refusal_confidence;
    model.action_keys = parser->action_keys;
    model.plan_config.vocabulary_size = static_cast<Index>(parser->keys.size());
    model.plan_config.embedding_dim = parser->config.embedding_dim;
    model.plan_config.hidden_size = config.hidden_size;
    model.plan_config.sentence_layers = 1;
    model.plan_config.feature_dim = kFeatureDim;
  }
  model.min_duration_s = min_duration_s;
  model.max_duration_s = max_duration_s;
  model.weights = best_weights;
  model.vocabulary = plan ? parser->keys : train_split.vocabulary;
  model.normaliser = normaliser;
  model.fps = train_split.fps;
  model.window = config.window;
  model.facing_sigma_frames = train_split.facing_sigma_frames;
  // The mean first frame of the motions that begin standing, and (plan model) of those that
  // begin in each other posture.
  std::array<Eigen::VectorXf, kPostureCount> sums;
  sums.fill(Eigen::VectorXf::Zero(kFeatureDim));
  std::array<int, kPostureCount> counts{};
  for (std::size_t m = 0; m < train.motions.size(); ++m) {
    const auto posture = static_cast<std::size_t>(train.start_posture[m]);
    sums[posture] += train.motions[m].col(0);
    ++counts[posture];
  }
  const auto mean = [&](Posture posture) -> Eigen::VectorXf {
    const auto p = static_cast<std::size_t>(posture);
    return counts[p] > 0 ? Eigen::VectorXf(sums[p] / static_cast<float>(counts[p]))
                         : Eigen::VectorXf();
  };
  for (int p = 0; p < kPostureCount && model.start_pose.size() == 0; ++p)
    model.start_pose = mean(static_cast<Posture>(p));  // standing, unless none began so
  for (int p = 1; plan && p < kPostureCount; ++p)
    if (counts[static_cast<std::size_t>(p)] > 0)
      model.low_start_poses[static_cast<Posture>(p)] = mean(static_cast<Posture>(p));
  model.training_json = training_info();
  return model;
}

// The model file's training record (jl2p-training JSON): how the weights were made.
std::string Trainer::State::training_info() const {
  nlohmann::json info;
  info["format"] = "jl2p-training";
  info["model"] = model_kind_name(config.model);
  if (sequence) info["duration_weight"] = config.duration_weight;
  info["corpus"] = corpus_dir.string();
  info["schedule"] = schedule_name(config.schedule);
  info["loss"] = loss_name(config.loss);
  info["hidden_size"] = config.hidden_size;
  info["embedding_dim"] = config.embedding_dim;
  info["sentence_layers"] = config.sentence_layers;
  info["batch_size"] = config.batch_size;
  info["learning_rate"] = config.learning_rate;
  info["lr_decay"] = config.lr_decay;
  if (config.clip_norm > 0) info["clip_norm"] = config.clip_norm;
  if (config.weight_average > 0) info["weight_average"] = config.weight_average;
  info["window"] = config.window;
  info["pad_last_window"] = config.pad_last_window;
  info["stages"] = config.stage_lengths();
  info["patience"] = config.patience;
  info["seed"] = config.seed;
  if (config.parser_seed) info["parser_seed"] = *config.parser_seed;
  if (config.head_loss_weight != 1) info["head_loss_weight"] = config.head_loss_weight;
  if (parser && !parser->history.empty()) {
    // The share of the validation sentences the kept parser reads exactly (its best epoch's).
    double best = 0;
    for (const ParserEpoch& e : parser->history) best = std::max(best, e.validation_exact);
    info["parser_validation_exact"] = best;
  }
  info["threads"] = config.threads;
  // The kernel set and the L1 its products are blocked for: with the seed and threads, what
  // makes a run's weights the same bit for bit.
  const nn::kernels::KernelSet& kernels = nn::kernels::active();
  info["kernels"] = kernels.name;
  info["blocking_l1_bytes"] = kernels.blocking_l1_bytes();
  info["epochs"] = epoch;
  info["seconds"] = total_seconds;
  // The best validation loss of the last completed stage (the weights returned).
  double final_validation = INFINITY;
  for (auto it = history.rbegin(); it != history.rend(); ++it) {
    if (it != history.rbegin() && it->stage_ended) break;
    final_validation = std::min(final_validation, it->validation_loss);
  }
  if (std::isfinite(final_validation)) info["validation_loss"] = final_validation;
  if (!kept_decoder_from.empty()) {
    info["decoder_from"] = kept_decoder_from;
    info["decoder"] = nlohmann::json::parse(kept_decoder_record, nullptr, false);
  }
  info["train_samples"] = train.originals;
  if (config.mirror) {
    info["mirror_images"] = std::count_if(train.mirror_of.begin(), train.mirror_of.end(),
                                          [](auto i) { return i >= 0; });
  }
  return info.dump();
}

}  // namespace jl2p::model
