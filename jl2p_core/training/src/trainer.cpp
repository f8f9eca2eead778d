#include "jl2p/training/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "jl2p/data/corpus_files.hpp"
#include "jl2p/data/held_out.hpp"
#include "jl2p/data/meaning.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/nn/kernels.hpp"
#include "jl2p/text/word_vectors.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "trainer_state.hpp"

namespace jl2p::model {

std::vector<Phase> phases_of(const TrainerConfig& c) {
  const std::vector<Index> stages = c.stage_lengths();
  if (c.model == ModelKind::kSequence) {
    return {{"sequence", EncoderPath::kSentence, EncoderPath::kSentence, c.loss, stages, ""}};
  }
  if (c.model == ModelKind::kPlan) {
    return {{"plan", EncoderPath::kSentence, EncoderPath::kSentence, c.loss, stages, ""}};
  }
  switch (c.schedule) {
    case TrainingSchedule::kJoint:
      return {{"joint", std::nullopt, EncoderPath::kSentence, c.loss, stages, ""}};
    case TrainingSchedule::kSeparate:
      return {{"pose", EncoderPath::kPose, EncoderPath::kPose, c.loss, stages, ""},
              {"sentence", EncoderPath::kSentence, EncoderPath::kSentence, c.loss, stages, ""}};
    case TrainingSchedule::kLinBaseline:
      return {
          {"lin-pose", EncoderPath::kPose, EncoderPath::kPose, nn::LossKind::kL2, {c.window}, ""},
          {"lin-sentence",
           EncoderPath::kSentenceToPoseEmbedding,
           EncoderPath::kSentenceToPoseEmbedding,
           nn::LossKind::kL2,
           {c.window},
           "pe."}};
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Construction

Trainer::Trainer(TrainerConfig config, const std::filesystem::path& corpus_dir)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  config.validate("training config");
  s.config = std::move(config);
  s.corpus_dir = corpus_dir;
  s.phases = phases_of(s.config);
  const DatasetSplit validation_split = s.load_corpus(corpus_dir);
  s.describe_corpus(validation_split);
  s.build_network();
  s.start_optimiser();
}

Trainer::~Trainer() = default;

// The train and val splits, their samples (and mirror images), and the plan model's parser
// sentences; returns the val split.
DatasetSplit Trainer::State::load_corpus(const std::filesystem::path& dir) {
  // The same reader as `jl2p data stats`: a manifest one refuses, the other refuses too.
  const CorpusManifest manifest = read_corpus_manifest(dir);
  train_split = manifest.load_split("train");
  DatasetSplit validation_split = manifest.load_split("val");
  normaliser = FeatureNormaliser::load(dir / "normaliser.jl2pnorm");
  train = prepare_split(train_split, normaliser, config);
  validation = prepare_split(validation_split, normaliser, config);
  if (train.samples.empty() && config.model == ModelKind::kPlan) {
    throw InputError((dir / "train.jl2pds").string(),
                     "no motion with a performance: the plan model trains on a corpus from "
                     "`jl2p data synth` (version 2 files)");
  }
  if (train.samples.empty()) {
    throw InputError((dir / "train.jl2pds").string(),
                     "no training sample: no motion is at least one window (" +
                         std::to_string(config.window) + " frames) long");
  }
  if (validation.samples.empty()) {
    throw InputError((dir / "val.jl2pds").string(),
                     "no validation sample: no motion is at least one window long");
  }
  if (config.max_train_samples > 0 &&
      static_cast<std::size_t>(config.max_train_samples) < train.samples.size()) {
    train.samples.resize(static_cast<std::size_t>(config.max_train_samples));
    train.originals = train.samples.size();
  }
  // A corpus that holds combinations out has a test_compositional split; mirroring keeps them out.
  const bool holds_out = manifest.split_files.count("test_compositional") > 0;
  if (config.mirror) {
    add_mirror_images(train, train_split, normaliser, holds_out);
    log_info("mirroring: ", train.samples.size() - train.originals, " of ", train.originals,
             " training motions have a mirror image", holds_out ? " (none held out)" : "");
  }
  if (config.model != ModelKind::kPlan) return validation_split;
  parser_train = labelled_sentences(train_split);
  parser_validation = labelled_sentences(validation_split);
  if (!config.mirror) return validation_split;
  std::mt19937_64 coin(config.seed ^ 0x6d6972726f72ULL);  // "mirror": its own stream
  for (LabelledSentence& sentence : parser_train) {
    if ((coin() >> 63) == 0) continue;
    const Meaning meaning = mirrored(sentence.stated);
    if (holds_out && is_held_out_combination(meaning)) continue;
    sentence = {mirrored_sentence(sentence.text), meaning};
  }
  return validation_split;
}

// What identifies the corpus: the counts a checkpoint must match, and the counts and checksums
// ranks of one data-parallel run must share.
void Trainer::State::describe_corpus(const DatasetSplit& validation_split) {
  corpus_fingerprint = std::to_string(train_split.motions.size()) + " " +
                       std::to_string(train_split.sentences.size()) + " " +
                       std::to_string(train_split.frame_count()) + " " +
                       std::to_string(train_split.vocabulary.size()) + " " +
                       std::to_string(validation_split.frame_count());
  std::vector<std::int32_t> tokens;  // every sentence's length, then its tokens
  for (const DatasetSplit* split : {&std::as_const(train_split), &validation_split}) {
    for (const DatasetSentence& sentence : split->sentences) {
      tokens.push_back(static_cast<std::int32_t>(sentence.tokens.size()));
      tokens.insert(tokens.end(), sentence.tokens.begin(), sentence.tokens.end());
    }
  }
  std::vector<double> normaliser_values(normaliser.mean().begin(), normaliser.mean().end());
  normaliser_values.insert(normaliser_values.end(), normaliser.variance().begin(),
                           normaliser.variance().end());
  corpus_content = "motions " + std::to_string(train_split.motions.size()) + ", sentences " +
                   std::to_string(train_split.sentences.size()) + ", frames " +
                   std::to_string(train_split.frame_count()) + ", words " +
                   std::to_string(train_split.vocabulary.size()) + ", validation frames " +
                   std::to_string(validation_split.frame_count()) + ", train features " +
                   checksum_of(train_split.features) + ", validation features " +
                   checksum_of(validation_split.features) + ", sentence tokens " +
                   checksum_of(tokens) + ", normaliser " + checksum_of(normaliser_values);
}

// The config's network with its seeded first weights (word vectors in the embedding table
// where the config names them).
void Trainer::State::build_network() {
  Jl2pConfig net;
  net.vocabulary_size = static_cast<Index>(train_split.vocabulary.size());
  net.embedding_dim = config.embedding_dim;
  net.hidden_size = config.hidden_size;
  net.sentence_layers = config.sentence_layers;
  net.train_embedding = !config.freeze_word_vectors;
  if (config.model == ModelKind::kPlan) {
    plan = std::make_shared<const PlanDecoder>(
        PlanDecoderConfig{.hidden_size = config.hidden_size, .feature_dim = kFeatureDim});
    weights = plan->initial_parameters<float>(config.seed);
  } else if (config.model == ModelKind::kSequence) {
    sequence = std::make_shared<const SequenceModel>(net);
    weights = sequence->initial_parameters<float>(config.seed);
    min_duration_s = INFINITY;
    for (const Matrix<float>& motion : train.motions) {
      const double seconds = static_cast<double>(motion.cols()) / train_split.fps;
      min_duration_s = std::min(min_duration_s, seconds);
      max_duration_s = std::max(max_duration_s, seconds);
    }
  } else {
    network = std::make_shared<const Jl2pModel>(net);
    weights = network->initial_parameters<float>(config.seed);
  }
  if (!config.word_vectors.empty()) fill_embedding_from_word_vectors(net.embedding_dim);
}

void Trainer::State::fill_embedding_from_word_vectors(Index embedding_dim) {
  const text::WordVectors vectors =
      text::load_word_vectors(config.word_vectors, text::words_to_load(train_split.vocabulary));
  if (static_cast<Index>(vectors.dim) != embedding_dim) {
    throw InputError(config.word_vectors.string(), "vectors have " + std::to_string(vectors.dim) +
                                                       " dimensions, embedding_dim is " +
                                                       std::to_string(embedding_dim));
  }
  Eigen::MatrixXf table = weights[sentence_encoder().embedding().weight()];
  const text::EmbeddingCoverage coverage =
      text::fill_embedding_table(train_split.vocabulary, vectors, table, config.seed);
  weights[sentence_encoder().embedding().weight()] = table;
  log_info("word vectors ", config.word_vectors.string(), ": ", coverage.summary());
}

// Adam, the training stream and the fixed validation subset (drawn by its own seeded stream).
void Trainer::State::start_optimiser() {
  best_weights = weights;
  if (config.weight_average > 0) averaged = weights;
  grads = ParameterBuffer<float>(layout());
  nn::AdamConfig adam_config;
  adam_config.learning_rate = config.learning_rate;
  adam_config.lr_decay = config.lr_decay;
  adam = std::make_unique<nn::Adam<float>>(layout(), adam_config);
  rng.seed(config.seed);
  validation_order.resize(validation.samples.size());
  for (std::size_t i = 0; i < validation_order.size(); ++i)
    validation_order[i] = static_cast<std::int32_t>(i);
  std::mt19937_64 validation_rng(config.seed ^ 0x9e3779b97f4a7c15ULL);
  seeded_shuffle(validation_order, validation_rng);
  if (validation_order.size() > kMaxValidationSamples)
    validation_order.resize(kMaxValidationSamples);
}

void Trainer::share_work_with(DataParallelGroup* group) {
  if (group != nullptr && group->size() > state_->config.batch_size) {
    throw InputError("jl2p train", std::to_string(group->size()) + " ranks for a batch of " +
                                       std::to_string(state_->config.batch_size) +
                                       " samples: each rank needs at least one (use fewer ranks "
                                       "or a larger batch_size)");
  }
  state_->group = group;
}

std::string Trainer::fingerprint() const {
  const State& s = *state_;
  const auto flat = s.weights.flat();
  return "config: " + describe_config(s.config) + "; corpus: " + s.corpus_content +
         "; state: epochs done " + std::to_string(s.epoch) + ", next sample " +
         std::to_string(s.next_sample) + ", weights " +
         checksum_of(std::span<const float>(flat.data(), static_cast<std::size_t>(flat.size()))) +
         "; kernels: " + nn::kernels::active().name;
}

const std::vector<EpochReport>& Trainer::history() const {
  return state_->history;
}

const TrainerConfig& Trainer::config() const {
  return state_->config;
}

void Trainer::resume(const std::filesystem::path& checkpoint) {
  if (!state_->kept_decoder_from.empty())
    throw InputError(checkpoint.string(), "a run that keeps a decoder has no checkpoint to resume");
  state_->read_checkpoint(checkpoint);
}

void Trainer::keep_decoder(const TrainedModel& from, const std::string& where) {
  State& s = *state_;
  if (!s.plan)
    throw InputError(where, "only a plan run keeps a decoder (the config is not model: plan)");
  if (s.epoch > 0) throw InputError(where, "cannot keep a decoder in a resumed run");
  if (from.kind != ModelKind::kPlan || !from.plan)
    throw InputError(where, "is a " + std::string(model_kind_name(from.kind)) +
                                " model; only a plan model's decoder can be kept");
  if (from.plan->config().hidden_size != s.plan->config().hidden_size ||
      from.weights.flat().size() != s.weights.flat().size()) {
    throw InputError(where, "its decoder has hidden size " +
                                std::to_string(from.plan->config().hidden_size) + ", the config " +
                                std::to_string(s.plan->config().hidden_size));
  }
  if (from.normaliser.mean() != s.normaliser.mean() ||
      from.normaliser.variance() != s.normaliser.variance()) {
    throw InputError(where, "its decoder was trained on other motions than " +
                                s.corpus_dir.string() + "'s (the normalisers differ)");
  }
  s.weights.flat() = from.weights.flat();  // the same tensors: the sizes and conditioning match
  s.best_weights = s.weights;
  s.finished = true;
  s.kept_decoder_from = where;
  s.kept_decoder_record = from.training_json;
}

// ---------------------------------------------------------------------------------------------
// The training loop: epochs of shuffled batches, each followed by validation and the schedule's
// decision (next epoch, next stage, next phase, or done).

std::optional<TrainedModel> Trainer::run(const TrainerCallbacks& callbacks,
                                         const std::filesystem::path& checkpoint,
                                         const std::atomic<bool>* stop) {
  State& s = *state_;
  ParallelGradients<float> gradients = s.make_gradients();
  gradients.share_work_with(s.group);
  TrainingBatch<float> batch;
  // A stop asked of any rank stops every rank at the same batch.
  const auto stopped = [&] {
    const bool mine = stop != nullptr && stop->load();
    return s.group != nullptr ? s.group->any(mine) : mine;
  };
  const auto save = [&] {
    if (!checkpoint.empty() && s.writes()) s.write_checkpoint(checkpoint);
  };
  while (!s.finished) {
    const Phase& phase = s.phases[s.phase];
    const Index steps = phase.stages[s.stage];
    if (s.order.empty()) s.begin_epoch();
    while (s.next_sample < s.order.size()) {
      if (stopped()) {
        save();
        return std::nullopt;
      }
      s.train_batch(gradients, batch, phase, steps);
      if (callbacks.on_batch) callbacks.on_batch(s.batch_progress(steps));
    }
    const double validation_loss = s.validate(gradients, batch, phase, steps);
    const EpochReport report = s.end_epoch(phase, steps, validation_loss);
    save();
    if (callbacks.on_epoch) callbacks.on_epoch(report);
  }
  if (s.plan) s.finish_plan();
  return s.trained_model();
}

ParallelGradients<float> Trainer::State::make_gradients() const {
  if (plan) return ParallelGradients<float>(*plan, config.head_loss_weight, config.threads);
  if (sequence) return ParallelGradients<float>(*sequence, config.duration_weight, config.threads);
  return ParallelGradients<float>(*network, config.threads);
}

void Trainer::State::fill(const SplitData& data, std::span<const std::int32_t> samples, Index steps,
                          TrainingBatch<float>& batch) const {
  if (plan) {
    fill_plan_batch(data, samples, steps, train_split.fps, batch);
  } else if (sequence) {
    fill_sequence_batch(data, samples, steps, train_split.fps, batch);
  } else {
    fill_batch(data, samples, steps, batch);
  }
}

// The epoch's order: each motion or its mirror image (a coin per motion), shuffled, and for the
// whole-motion models grouped by length.
void Trainer::State::begin_epoch() {
  order.resize(train.originals);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const bool mirror = !train.mirror_of.empty() && train.mirror_of[i] >= 0 && (rng() >> 63) != 0;
    order[i] = mirror ? train.mirror_of[i] : static_cast<std::int32_t>(i);
  }
  seeded_shuffle(order, rng);
  if (sequence || plan)
    group_by_length(train, static_cast<std::size_t>(config.batch_size), rng, order);
  next_sample = 0;
  epoch_loss = 0;
  epoch_gradient_norm_sum = 0;
  epoch_gradient_norm_max = 0;
  epoch_seconds = 0;
}

// One batch: the gradient of its loss (RuntimeError when the loss is not finite), clipped, and an
// Adam step.
void Trainer::State::train_batch(ParallelGradients<float>& gradients, TrainingBatch<float>& batch,
                                 const Phase& current, Index steps) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(config.batch_size),
                                                  order.size() - next_sample);
  fill(train, std::span<const std::int32_t>(order).subspan(next_sample, count), steps, batch);
  const EncoderPath path = current.path
                               ? *current.path
                               : ((rng() >> 63) != 0 ? EncoderPath::kSentence : EncoderPath::kPose);
  const float loss = gradients.compute(weights, batch, path, current.loss, grads);
  if (!std::isfinite(loss)) {
    const std::string message = "training: the loss became " + std::to_string(loss) + " in epoch " +
                                std::to_string(epoch + 1) +
                                "; lower learning_rate or set clip_norm";
    // Every rank sums the same loss, so every rank stops here.
    if (group != nullptr) throw GroupError(ExitCode::kRuntimeFailure, message, group->rank() == 0);
    throw RuntimeError(message);
  }
  const double gradient_norm = config.clip_norm > 0
                                   ? nn::clip_gradient_norm(grads, config.clip_norm)
                                   : nn::gradient_norm(grads);
  epoch_gradient_norm_sum += gradient_norm;
  epoch_gradient_norm_max = std::max(epoch_gradient_norm_max, gradient_norm);
  adam->step(weights, grads, current.update_prefix);
  if (config.weight_average > 0) {
    const auto d = static_cast<float>(config.weight_average);
    averaged.flat() = d * averaged.flat() + (1 - d) * weights.flat();
  }
  next_sample += count;
  epoch_loss += loss;
  epoch_seconds += std::chrono::duration<double>(Clock::now() - started).count();
}

BatchProgress Trainer::State::batch_progress(Index steps) const {
  return {epoch + 1, steps, static_cast<std::int64_t>(next_sample),
          static_cast<std::int64_t>(order.size()), epoch_loss / static_cast<double>(next_sample)};
}

// The validation loss on the fixed subset, the phase's path, the current prediction length;
// its time counts towards the epoch's (rank 0's, so the time budget ends every rank's phase
// alike).
double Trainer::State::validate(ParallelGradients<float>& gradients, TrainingBatch<float>& batch,
                                const Phase& current, Index steps) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const auto batch_size = static_cast<std::size_t>(config.batch_size);
  double loss = 0;
  for (std::size_t begin = 0; begin < validation_order.size(); begin += batch_size) {
    const std::size_t count = std::min(batch_size, validation_order.size() - begin);
    fill(validation, std::span<const std::int32_t>(validation_order).subspan(begin, count), steps,
         batch);
    loss += gradients.evaluate(validated_weights(), batch, current.validation_path, current.loss);
  }
  loss /= static_cast<double>(validation_order.size());
  epoch_seconds += std::chrono::duration<double>(Clock::now() - started).count();
  if (group != nullptr)
    epoch_seconds = group->all_gather(std::span<const double>(&epoch_seconds, 1)).front();
  total_seconds += epoch_seconds;
  return loss;
}

EpochReport Trainer::State::end_epoch(const Phase& current, Index steps, double validation_loss) {
  ++epoch;
  ++stage_epochs;
  EpochReport report;
  report.epoch = epoch;
  report.phase = current.name;
  report.stage_frames = steps;
  report.train_loss = epoch_loss / static_cast<double>(order.size());
  const auto batch_size = static_cast<std::size_t>(config.batch_size);
  const auto batches = (order.size() + batch_size - 1) / batch_size;
  report.gradient_norm_mean = epoch_gradient_norm_sum / static_cast<double>(batches);
  report.gradient_norm_max = epoch_gradient_norm_max;
  report.validation_loss = validation_loss;
  report.seconds = epoch_seconds;
  report.samples_per_s = static_cast<double>(order.size()) / std::max(epoch_seconds, 1e-9);
  report.learning_rate = adam->learning_rate();
  adam->end_epoch();
  if (validation_loss < best_validation) {
    best_validation = validation_loss;
    best_weights = validated_weights();
  }
  rising = validation_loss > previous_validation ? rising + 1 : 0;
  previous_validation = validation_loss;
  report.stage_ended = advance_schedule(current, report.seconds);
  order.clear();  // between epochs: the next one shuffles anew
  next_sample = 0;
  history.push_back(report);
  return report;
}

// Ends the stage, restoring the weights of its best validation epoch, when its validation loss
// has risen `patience` epochs in a row, it reached max_stage_epochs (every stage but the run's
// last), the phase used up its share of the time budget, or the run its max_epochs; then moves
// on to the next stage, phase or the end. Returns whether the stage ended.
bool Trainer::State::advance_schedule(const Phase& current, double epoch_seconds_now) {
  // The time budget is shared equally by the phases, so a two-phase schedule (--no-joint,
  // Lin et al.) trains both of its encoders; running out ends the phase.
  double phase_seconds = epoch_seconds_now;
  for (auto it = history.rbegin(); it != history.rend() && it->phase == current.name; ++it)
    phase_seconds += it->seconds;
  const bool out_of_time =
      config.time_budget_s > 0 &&
      phase_seconds >= config.time_budget_s / static_cast<double>(phases.size());
  const bool out_of_epochs = epoch >= config.max_epochs;
  const bool final_stage = phase + 1 == phases.size() && stage + 1 == current.stages.size();
  const bool stage_done =
      rising >= config.patience ||
      (!final_stage && config.max_stage_epochs > 0 && stage_epochs >= config.max_stage_epochs);
  if (!stage_done && !out_of_time && !out_of_epochs) return false;
  weights = best_weights;                             // the stage's best validation epoch
  if (config.weight_average > 0) averaged = weights;  // the next stage averages from there
  stage_epochs = 0;
  rising = 0;
  previous_validation = INFINITY;
  best_validation = INFINITY;  // the next stage is judged at its own length
  if (out_of_epochs) {
    finished = true;
  } else if (out_of_time || ++stage == current.stages.size()) {
    stage = 0;
    if (++phase == phases.size()) finished = true;
  }
  return true;
}

}  // namespace jl2p::model
