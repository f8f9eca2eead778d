#include "jl2p/model/trainer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <span>
#include <sstream>

#include "jl2p/data/corpus.hpp"
#include "jl2p/data/dataset.hpp"
#include "jl2p/data/meaning.hpp"
#include "jl2p/data/synth.hpp"
#include "jl2p/model/parser_training.hpp"
#include "jl2p/model/training_step.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/nn/kernels.hpp"
#include "jl2p/nn/optimizer.hpp"
#include "jl2p/nn/parameter_io.hpp"
#include "jl2p/text/word_vectors.hpp"
#include "jl2p/util/binary_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::model {

namespace {

constexpr std::string_view kCheckpointMagic = "JL2PCKPT";
constexpr std::uint32_t kCheckpointVersion = 2;  // 2: gradient norms per epoch
// Validation runs on at most this many samples (a fixed, seeded subset), so an epoch's cost is
// dominated by training.
constexpr std::size_t kMaxValidationSamples = 2000;

const char* loss_name(nn::LossKind loss) {
  return loss == nn::LossKind::kL2 ? "l2" : "smooth_l1";
}
const char* schedule_name(TrainingSchedule s) {
  switch (s) {
    case TrainingSchedule::kJoint: return "joint";
    case TrainingSchedule::kSeparate: return "separate";
    case TrainingSchedule::kLinBaseline: return "lin";
  }
  return "?";
}

// One phase of the schedule: which path each batch takes, at which prediction lengths.
struct Phase {
  std::string name;
  std::optional<EncoderPath> path;  // nothing: a seeded coin flip per batch (Algorithm 1)
  EncoderPath validation_path = EncoderPath::kSentence;
  nn::LossKind loss = nn::LossKind::kSmoothL1;
  std::vector<Index> stages;
  std::string update_prefix;  // only these tensors change (empty: all)
};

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

// A training or validation pair: a sentence and one window of its motion.
struct Sample {
  std::int32_t sentence = 0;
  std::int32_t motion = 0;
  std::int32_t first_frame = 0;  // of the window, within the motion
};

// A split's motions as normalised feature matrices (F x frames, column = frame).
struct SplitData {
  std::vector<Matrix<float>> motions;
  std::vector<Eigen::VectorXf> held;      // per motion: its last frame with the root at rest
  std::vector<Matrix<float>> conditions;  // plan model, per motion: C x frames, its plan's
  std::vector<Sentence> sentences;
  std::vector<Sample> samples;
  // Mirroring (plan model): the first `originals` samples are the corpus's; mirror_of[i] is the
  // sample of original i's mirror image, or -1 (none: no mirror, or a held-out one).
  std::size_t originals = 0;
  std::vector<std::int32_t> mirror_of;
};

SplitData prepare_split(const DatasetSplit& split, const FeatureNormaliser& normaliser,
                        const TrainerConfig& config) {
  const Index window = config.window;
  SplitData data;
  for (std::size_t m = 0; m < split.motions.size(); ++m) {
    FeatureMatrix raw = split.motion_features(m).cast<double>();
    if (config.pad_last_window) raw = hold_last_pose_to_whole_windows(raw, window);
    data.motions.push_back(normaliser.normalise(raw).transpose().cast<float>());
    const bool whole_motions =
        config.model == ModelKind::kSequence || config.model == ModelKind::kPlan;
    if (whole_motions && raw.rows() > 0) {
      const FeatureMatrix held = hold_last_pose_to_whole_windows(raw, raw.rows() + 1);
      data.held.push_back(
          normaliser.normalise(held.bottomRows(1)).row(0).transpose().cast<float>());
    }
  }
  if (config.model == ModelKind::kPlan) {
    // One sample per motion that has a performance (its sentences train the parser).
    for (std::size_t m = 0; m < split.motions.size(); ++m) {
      const auto& performance = split.motions[m].performance;
      const Index frames = data.motions[m].cols();
      data.conditions.push_back(
          performance && frames >= 2
              ? plan_conditions(plan_of_performance(*performance, split.fps, frames), split.fps,
                                frames)
              : Matrix<float>());
      if (performance && frames >= 2) data.samples.push_back({-1, static_cast<std::int32_t>(m), 0});
    }
    data.originals = data.samples.size();
    return data;
  }
  for (std::size_t s = 0; s < split.sentences.size(); ++s) {
    const DatasetSentence& sentence = split.sentences[s];
    data.sentences.push_back(sentence.tokens);
    if (sentence.tokens.empty()) continue;
    const Index frames = data.motions[sentence.motion].cols();
    if (config.model == ModelKind::kSequence) {  // the whole motion, from its first frame
      if (frames >= 2) {
        data.samples.push_back(
            {static_cast<std::int32_t>(s), static_cast<std::int32_t>(sentence.motion), 0});
      }
      continue;
    }
    for (Index start = 0; start + window <= frames; start += window) {
      data.samples.push_back({static_cast<std::int32_t>(s),
                              static_cast<std::int32_t>(sentence.motion),
                              static_cast<std::int32_t>(start)});
    }
  }
  data.originals = data.samples.size();
  return data;
}

// Appends the mirror image of each of the first data.originals samples (plan model): its
// features mirrored, its performance's plan mirrored. `hold_out`: no mirror image that shows a
// held-out combination (is_held_out_combination), as in a corpus that holds them out.
void add_mirror_images(SplitData& data, const DatasetSplit& split,
                       const FeatureNormaliser& normaliser, bool hold_out) {
  data.mirror_of.assign(data.originals, -1);
  for (std::size_t i = 0; i < data.originals; ++i) {
    const auto m = static_cast<std::size_t>(data.samples[i].motion);
    const Performance performance = mirrored(*split.motions[m].performance);
    if (hold_out && is_held_out_combination(performance.meaning)) continue;
    const FeatureMatrix raw = mirrored_features(split.motion_features(m).cast<double>());
    data.motions.push_back(normaliser.normalise(raw).transpose().cast<float>());
    const FeatureMatrix held = hold_last_pose_to_whole_windows(raw, raw.rows() + 1);
    data.held.push_back(normaliser.normalise(held.bottomRows(1)).row(0).transpose().cast<float>());
    const Index frames = data.motions.back().cols();
    data.conditions.push_back(
        plan_conditions(plan_of_performance(performance, split.fps, frames), split.fps, frames));
    data.mirror_of[i] = static_cast<std::int32_t>(data.samples.size());
    data.samples.push_back({-1, static_cast<std::int32_t>(data.motions.size() - 1), 0});
  }
}

// Uniform integer in [0, n) from the engine, the same on every platform (std::shuffle and
// the std distributions are implementation-defined).
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t r;
  do r = rng();
  while (r >= limit);
  return r % n;
}

template <typename T>
void seeded_shuffle(std::vector<T>& values, std::mt19937_64& rng) {
  for (std::size_t i = values.size(); i > 1; --i)
    std::swap(values[i - 1], values[uniform_below(rng, i)]);
}

// The sequence model's batch: each sample's whole motion from frame 0, decoded for the batch's
// longest motion (at most `max_steps` frames after the first); frames past a motion's end hold
// its last pose (standing still, as after the command).
void fill_sequence_batch(const SplitData& data, std::span<const std::int32_t> order,
                         Index max_steps, double fps, TrainingBatch<float>& batch) {
  const Index B = static_cast<Index>(order.size());
  const Index F = data.motions.front().rows();
  Index longest = 1;
  for (std::int32_t i : order) {
    const Sample& s = data.samples[static_cast<std::size_t>(i)];
    longest = std::max(longest, data.motions[static_cast<std::size_t>(s.motion)].cols() - 1);
  }
  const Index steps = std::min(max_steps, longest);
  batch.steps = steps;
  batch.fps = fps;
  batch.sentences.clear();
  batch.durations_s.clear();
  batch.poses.resize(F, (steps + 1) * B);
  for (Index b = 0; b < B; ++b) {
    const Sample& s = data.samples[static_cast<std::size_t>(order[static_cast<std::size_t>(b)])];
    batch.sentences.push_back(s.sentence >= 0 ? data.sentences[static_cast<std::size_t>(s.sentence)]
                                              : Sentence());
    const Matrix<float>& motion = data.motions[static_cast<std::size_t>(s.motion)];
    batch.durations_s.push_back(static_cast<double>(motion.cols()) / fps);
    for (Index t = 0; t <= steps; ++t) {
      batch.poses.col(t * B + b) =
          t < motion.cols() ? motion.col(t) : data.held[static_cast<std::size_t>(s.motion)];
    }
  }
}

// The plan model's batch: the sequence model's poses (no sentences: empty ones, one per
// sample) and each motion's conditions of frames 1..steps (past its end, its last column's).
void fill_plan_batch(const SplitData& data, std::span<const std::int32_t> order, Index max_steps,
                     double fps, TrainingBatch<float>& batch) {
  fill_sequence_batch(data, order, max_steps, fps, batch);
  const Index B = static_cast<Index>(order.size());
  batch.conditions.resize(kPlanConditions, batch.steps * B);
  for (Index b = 0; b < B; ++b) {
    const Sample& s = data.samples[static_cast<std::size_t>(order[static_cast<std::size_t>(b)])];
    const Matrix<float>& u = data.conditions[static_cast<std::size_t>(s.motion)];
    for (Index t = 0; t < batch.steps; ++t)
      batch.conditions.col(t * B + b) = u.col(std::min<Index>(t + 1, u.cols() - 1));
  }
}

// Sequence model: the shuffled order regrouped so that each batch holds motions of similar
// length (less decoding past the motions' ends): chunks of kLengthSortBatches batches are
// sorted by length, then the batches of the epoch are shuffled again.
constexpr std::size_t kLengthSortBatches = 20;

void group_by_length(const SplitData& data, std::size_t batch_size, std::mt19937_64& rng,
                     std::vector<std::int32_t>& order);

void fill_batch(const SplitData& data, std::span<const std::int32_t> order, Index steps,
                TrainingBatch<float>& batch) {
  const Index B = static_cast<Index>(order.size());
  const Index F = data.motions.front().rows();
  batch.steps = steps;
  batch.sentences.clear();
  batch.poses.resize(F, steps * B);
  for (Index b = 0; b < B; ++b) {
    const Sample& s = data.samples[static_cast<std::size_t>(order[static_cast<std::size_t>(b)])];
    batch.sentences.push_back(data.sentences[static_cast<std::size_t>(s.sentence)]);
    const Matrix<float>& motion = data.motions[static_cast<std::size_t>(s.motion)];
    for (Index t = 0; t < steps; ++t) batch.poses.col(t * B + b) = motion.col(s.first_frame + t);
  }
}

void group_by_length(const SplitData& data, std::size_t batch_size, std::mt19937_64& rng,
                     std::vector<std::int32_t>& order) {
  const auto frames = [&](std::int32_t i) {
    const Sample& s = data.samples[static_cast<std::size_t>(i)];
    return data.motions[static_cast<std::size_t>(s.motion)].cols();
  };
  const std::size_t chunk = batch_size * kLengthSortBatches;
  for (std::size_t begin = 0; begin < order.size(); begin += chunk) {
    const auto first = order.begin() + static_cast<std::ptrdiff_t>(begin);
    const auto last =
        order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), begin + chunk));
    std::stable_sort(first, last,
                     [&](std::int32_t a, std::int32_t b) { return frames(a) < frames(b); });
  }
  std::vector<std::vector<std::int32_t>> batches;
  for (std::size_t begin = 0; begin < order.size(); begin += batch_size) {
    batches.emplace_back(
        order.begin() + static_cast<std::ptrdiff_t>(begin),
        order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), begin + batch_size)));
  }
  seeded_shuffle(batches, rng);
  order.clear();
  for (const std::vector<std::int32_t>& b : batches) order.insert(order.end(), b.begin(), b.end());
}

std::string config_fingerprint(const TrainerConfig& c) {
  std::ostringstream out;
  out << c.hidden_size << ' ' << c.embedding_dim << ' ' << c.sentence_layers << ' '
      << c.word_vectors.string() << ' ' << c.freeze_word_vectors << ' ' << c.batch_size << ' '
      << c.learning_rate << ' ' << c.lr_decay << ' ' << c.clip_norm << ' ' << loss_name(c.loss)
      << ' ' << schedule_name(c.schedule) << ' ' << c.window << ' ' << c.curriculum << ' '
      << c.patience << ' ' << c.max_stage_epochs << ' ' << c.max_train_samples << ' ' << c.seed
      << ' ' << c.threads;
  for (Index s : c.stage_lengths()) out << ' ' << s;
  if (c.pad_last_window)
    out << " pad_last_window";  // only when set: older checkpoints stay resumable
  if (c.model == ModelKind::kSequence) out << " sequence " << c.duration_weight;
  if (c.model == ModelKind::kPlan) {
    out << " plan " << c.parser_epochs << ' ' << c.parser_lr_decay << ' ' << c.parser_hidden_size
        << ' ' << c.parser_embedding_dim << ' ' << c.parser_slot_size;
    if (c.mirror) out << " mirror";
  }
  return out.str();
}

// CRC-32 of `values`' bytes, as decimal text.
template <typename Values>
std::string checksum_of(const Values& values) {
  return std::to_string(crc32_of(std::string_view(reinterpret_cast<const char*>(values.data()),
                                                  values.size() * sizeof(values[0]))));
}

// Every setting of the run, labelled (the checkpoint's config_fingerprint leaves out the ones a
// resumed run may change): what ranks of one data-parallel run must share.
std::string describe_config(const TrainerConfig& c) {
  std::ostringstream out;
  out << "model " << model_kind_name(c.model) << ", duration_weight " << c.duration_weight
      << ", hidden_size " << c.hidden_size << ", embedding_dim " << c.embedding_dim
      << ", sentence_layers " << c.sentence_layers << ", word_vectors '" << c.word_vectors.string()
      << "', freeze_word_vectors " << c.freeze_word_vectors << ", batch_size " << c.batch_size
      << ", learning_rate " << c.learning_rate << ", lr_decay " << c.lr_decay << ", clip_norm "
      << c.clip_norm << ", loss " << loss_name(c.loss) << ", schedule " << schedule_name(c.schedule)
      << ", window " << c.window << ", pad_last_window " << c.pad_last_window << ", curriculum "
      << c.curriculum << ", stages";
  for (Index stage : c.stage_lengths()) out << ' ' << stage;
  out << ", patience " << c.patience << ", max_stage_epochs " << c.max_stage_epochs
      << ", max_epochs " << c.max_epochs << ", time_budget_s " << c.time_budget_s
      << ", max_train_samples " << c.max_train_samples << ", seed " << c.seed << ", threads "
      << c.threads << ", parser_epochs " << c.parser_epochs << ", parser_lr_decay "
      << c.parser_lr_decay << ", parser_hidden_size " << c.parser_hidden_size
      << ", parser_embedding_dim " << c.parser_embedding_dim << ", parser_slot_size "
      << c.parser_slot_size << ", mirror " << c.mirror;
  return out.str();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Config

std::vector<Index> TrainerConfig::stage_lengths() const {
  if (!curriculum) return {window};
  if (!stages.empty()) return stages;
  std::vector<Index> lengths;
  for (Index t = 2; t < window; t *= 2) lengths.push_back(t);
  lengths.push_back(window);
  return lengths;
}

void TrainerConfig::validate(const std::string& where) const {
  const auto need = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(where, what);
  };
  need(hidden_size >= 1 && hidden_size <= 8192, "hidden_size must be in 1..8192");
  need(embedding_dim >= 1 && embedding_dim <= 4096, "embedding_dim must be in 1..4096");
  need(sentence_layers >= 1 && sentence_layers <= 8, "sentence_layers must be in 1..8");
  need(batch_size >= 1 && batch_size <= 100000, "batch_size must be in 1..100000");
  need(learning_rate > 0 && std::isfinite(learning_rate),
       "learning_rate must be a positive number");
  need(lr_decay > 0 && lr_decay <= 1, "lr_decay must be in (0, 1]");
  need(clip_norm >= 0 && std::isfinite(clip_norm), "clip_norm must be >= 0 (0 = off)");
  need(window >= 1 && window <= 4096, "window must be in 1..4096 frames");
  need(patience >= 1, "patience must be at least 1 epoch");
  need(max_stage_epochs >= 0, "max_stage_epochs must be >= 0 (0 = no limit)");
  need(max_epochs >= 1, "max_epochs must be at least 1");
  need(time_budget_s >= 0 && std::isfinite(time_budget_s), "time_budget_s must be >= 0 (0 = none)");
  need(max_train_samples >= 0, "max_train_samples must be >= 0 (0 = all)");
  need(threads >= 1 && threads <= 256, "threads must be in 1..256");
  need(parser_epochs >= 1 && parser_epochs <= 1000, "parser_epochs must be in 1..1000");
  need(parser_lr_decay > 0 && parser_lr_decay <= 1, "parser_lr_decay must be in (0, 1]");
  need(parser_hidden_size >= 1 && parser_hidden_size <= 4096,
       "parser_hidden_size must be in 1..4096");
  need(parser_embedding_dim >= 1 && parser_embedding_dim <= 4096,
       "parser_embedding_dim must be in 1..4096");
  need(parser_slot_size >= 1 && parser_slot_size <= 4096, "parser_slot_size must be in 1..4096");
  need(model != ModelKind::kPlan || word_vectors.empty(),
       "word_vectors apply to the jl2p and sequence models (the plan model reads keys)");
  const std::vector<Index> lengths = stage_lengths();
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    need(lengths[i] >= 1 && lengths[i] <= window, "curriculum stages must be in 1..window");
    need(i == 0 || lengths[i] > lengths[i - 1], "curriculum stages must increase");
  }
  need(lengths.back() == window, "the last curriculum stage must be the window length");
  need(duration_weight >= 0 && std::isfinite(duration_weight),
       "duration_weight must be a number >= 0");
  need(model == ModelKind::kJl2p || schedule == TrainingSchedule::kJoint,
       "schedule applies to the jl2p model only (the sequence model has one path)");
  need(model == ModelKind::kJl2p || !pad_last_window,
       "pad_last_window applies to the jl2p model only (the sequence model trains whole motions)");
  need(model == ModelKind::kPlan || !mirror, "mirror applies to the plan model only");
}

FeatureMatrix hold_last_pose_to_whole_windows(const FeatureMatrix& features, Index window) {
  if (window < 1)
    throw InputError("window", "must be at least 1 frame, got " + std::to_string(window));
  const Index frames = features.rows();
  const Index padded = (frames + window - 1) / window * window;
  if (padded == frames || frames == 0) return features;
  FeatureMatrix out(padded, features.cols());
  out.topRows(frames) = features;
  for (Index f = frames; f < padded; ++f) {
    out.row(f) = features.row(frames - 1);
    out(f, kFeatureVelocityX) = 0;
    out(f, kFeatureVelocityZ) = 0;
    out(f, kFeatureYawVelocity) = 0;
  }
  return out;
}

TrainerConfig TrainerConfig::load_yaml(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.is_map()) root.fail("expected a map of training settings");
  root.expect_keys({"model",
                    "duration_weight",
                    "hidden_size",
                    "embedding_dim",
                    "sentence_layers",
                    "word_vectors",
                    "freeze_word_vectors",
                    "batch_size",
                    "learning_rate",
                    "lr_decay",
                    "clip_norm",
                    "loss",
                    "schedule",
                    "window",
                    "pad_last_window",
                    "curriculum",
                    "stages",
                    "patience",
                    "max_stage_epochs",
                    "max_epochs",
                    "time_budget_s",
                    "max_train_samples",
                    "seed",
                    "threads",
                    "parser_epochs",
                    "parser_lr_decay",
                    "parser_hidden_size",
                    "parser_embedding_dim",
                    "parser_slot_size",
                    "mirror"});
  TrainerConfig c;
  if (const auto model = root.find("model")) {
    const auto name = model->as<std::string>();
    const std::optional<ModelKind> kind = parse_model_kind(name);
    if (!kind) model->fail("expected jl2p, sequence or plan, got '" + name + "'");
    c.model = *kind;
  }
  c.duration_weight = root.get_or<double>("duration_weight", c.duration_weight);
  c.hidden_size = root.get_or<std::int64_t>("hidden_size", c.hidden_size);
  c.embedding_dim = root.get_or<std::int64_t>("embedding_dim", c.embedding_dim);
  c.sentence_layers = root.get_or<int>("sentence_layers", c.sentence_layers);
  if (const auto vectors = root.find("word_vectors")) {
    c.word_vectors = vectors->as<std::string>();
    if (c.word_vectors.is_relative()) c.word_vectors = path.parent_path() / c.word_vectors;
  }
  c.freeze_word_vectors = root.get_or<bool>("freeze_word_vectors", c.freeze_word_vectors);
  c.batch_size = root.get_or<std::int64_t>("batch_size", c.batch_size);
  c.learning_rate = root.get_or<double>("learning_rate", c.learning_rate);
  c.lr_decay = root.get_or<double>("lr_decay", c.lr_decay);
  c.clip_norm = root.get_or<double>("clip_norm", c.clip_norm);
  if (const auto loss = root.find("loss")) {
    const auto name = loss->as<std::string>();
    if (name == "smooth_l1")
      c.loss = nn::LossKind::kSmoothL1;
    else if (name == "l2")
      c.loss = nn::LossKind::kL2;
    else
      loss->fail("expected smooth_l1 or l2, got '" + name + "'");
  }
  if (const auto schedule = root.find("schedule")) {
    const auto name = schedule->as<std::string>();
    if (name == "joint")
      c.schedule = TrainingSchedule::kJoint;
    else if (name == "separate")
      c.schedule = TrainingSchedule::kSeparate;
    else if (name == "lin")
      c.schedule = TrainingSchedule::kLinBaseline;
    else
      schedule->fail("expected joint, separate or lin, got '" + name + "'");
  }
  c.window = root.get_or<std::int64_t>("window", c.window);
  c.pad_last_window = root.get_or<bool>("pad_last_window", c.pad_last_window);
  c.curriculum = root.get_or<bool>("curriculum", c.curriculum);
  if (const auto stages = root.find("stages")) {
    for (const YamlNode& s : stages->elements()) c.stages.push_back(s.as<std::int64_t>());
  }
  c.patience = root.get_or<int>("patience", c.patience);
  c.max_stage_epochs = root.get_or<int>("max_stage_epochs", c.max_stage_epochs);
  c.max_epochs = root.get_or<int>("max_epochs", c.max_epochs);
  c.time_budget_s = root.get_or<double>("time_budget_s", c.time_budget_s);
  c.max_train_samples = root.get_or<std::int64_t>("max_train_samples", c.max_train_samples);
  c.seed = root.get_or<std::uint64_t>("seed", c.seed);
  c.threads = root.get_or<int>("threads", c.threads);
  c.parser_epochs = root.get_or<int>("parser_epochs", c.parser_epochs);
  c.parser_lr_decay = root.get_or<double>("parser_lr_decay", c.parser_lr_decay);
  c.parser_hidden_size = root.get_or<std::int64_t>("parser_hidden_size", c.parser_hidden_size);
  c.parser_embedding_dim =
      root.get_or<std::int64_t>("parser_embedding_dim", c.parser_embedding_dim);
  c.parser_slot_size = root.get_or<std::int64_t>("parser_slot_size", c.parser_slot_size);
  c.mirror = root.get_or<bool>("mirror", c.mirror);
  c.validate(path.string());
  return c;
}

// ---------------------------------------------------------------------------------------------
// Trainer state: everything a checkpoint holds, so a resumed run continues bit-for-bit.

struct Trainer::State {
  TrainerConfig config;
  std::filesystem::path corpus_dir;
  std::vector<Phase> phases;
  DatasetSplit train_split;  // vocabulary, fps, sigma
  FeatureNormaliser normaliser;
  SplitData train, validation;
  std::vector<std::int32_t> validation_order;
  std::string corpus_fingerprint;
  std::string corpus_content;          // counts and checksums of the corpus, labelled
  DataParallelGroup* group = nullptr;  // not owned; nullptr: alone
  bool writes() const { return group == nullptr || group->rank() == 0; }
  std::shared_ptr<const Jl2pModel> network;  // the config's model kind: one of the two
  std::shared_ptr<const SequenceModel> sequence;
  std::shared_ptr<const PlanDecoder> plan;
  double min_duration_s = 0, max_duration_s = 0;  // of the training motions
  // kPlan: the parser, tables and refusal trained after the decoder (not checkpointed).
  std::optional<TrainedParser> parser;
  PlanTables plan_tables;
  double refusal_confidence = 0;
  std::vector<LabelledSentence> parser_train, parser_validation;
  // Trains the parser, fits the plan tables and calibrates the refusal (kPlan, after the
  // decoder).
  void finish_plan();
  const std::shared_ptr<const ParameterLayout>& layout() const {
    if (plan) return plan->layout();
    return sequence ? sequence->layout() : network->layout();
  }
  const SentenceEncoder& sentence_encoder() const {
    return sequence ? sequence->sentence_encoder() : network->sentence_encoder();
  }
  ParameterBuffer<float> weights, best_weights, grads;
  std::unique_ptr<nn::Adam<float>> adam;
  std::mt19937_64 rng;

  // Schedule position.
  int epoch = 0;  // completed epochs
  std::size_t phase = 0, stage = 0;
  int stage_epochs = 0, rising = 0;
  double previous_validation = INFINITY, best_validation = INFINITY;
  bool finished = false;
  // Position inside the current epoch (a checkpoint taken on Ctrl-C lands mid-epoch).
  std::vector<std::int32_t> order;  // shuffled sample indices; empty: the epoch has not started
  std::size_t next_sample = 0;
  double epoch_loss = 0, epoch_seconds = 0, total_seconds = 0;
  // The epoch's gradient norms so far, before clipping.
  double epoch_gradient_norm_sum = 0, epoch_gradient_norm_max = 0;
  std::vector<EpochReport> history;

  void write_checkpoint(const std::filesystem::path& path) const;
  void read_checkpoint(const std::filesystem::path& path);
  TrainedModel trained_model() const;
};

Trainer::Trainer(TrainerConfig config, const std::filesystem::path& corpus_dir)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  config.validate("training config");
  s.config = std::move(config);
  s.corpus_dir = corpus_dir;
  s.phases = phases_of(s.config);
  // The same reader as `jl2p data stats`: a manifest one refuses, the other refuses too.
  const CorpusManifest manifest = read_corpus_manifest(corpus_dir);
  s.train_split = manifest.load_split("train");
  const DatasetSplit validation_split = manifest.load_split("val");
  s.normaliser = FeatureNormaliser::load(corpus_dir / "normaliser.jl2pnorm");
  s.train = prepare_split(s.train_split, s.normaliser, s.config);
  s.validation = prepare_split(validation_split, s.normaliser, s.config);
  if (s.train.samples.empty() && s.config.model == ModelKind::kPlan) {
    throw InputError((corpus_dir / "train.jl2pds").string(),
                     "no motion with a performance: the plan model trains on a corpus from "
                     "`jl2p data synth` (version 2 files)");
  }
  if (s.train.samples.empty()) {
    throw InputError((corpus_dir / "train.jl2pds").string(),
                     "no training sample: no motion is at least one window (" +
                         std::to_string(s.config.window) + " frames) long");
  }
  if (s.validation.samples.empty()) {
    throw InputError((corpus_dir / "val.jl2pds").string(),
                     "no validation sample: no motion is at least one window long");
  }
  if (s.config.max_train_samples > 0 &&
      static_cast<std::size_t>(s.config.max_train_samples) < s.train.samples.size()) {
    s.train.samples.resize(static_cast<std::size_t>(s.config.max_train_samples));
    s.train.originals = s.train.samples.size();
  }
  // A corpus that holds combinations out has a test_compositional split; mirroring keeps them out.
  const bool holds_out = manifest.split_files.count("test_compositional") > 0;
  if (s.config.mirror) {
    add_mirror_images(s.train, s.train_split, s.normaliser, holds_out);
    log_info("mirroring: ", s.train.samples.size() - s.train.originals, " of ", s.train.originals,
             " training motions have a mirror image", holds_out ? " (none held out)" : "");
  }
  if (s.config.model == ModelKind::kPlan) {
    s.parser_train = labelled_sentences(s.train_split);
    s.parser_validation = labelled_sentences(validation_split);
    if (s.config.mirror) {
      std::mt19937_64 coin(s.config.seed ^ 0x6d6972726f72ULL);  // "mirror": its own stream
      for (LabelledSentence& sentence : s.parser_train) {
        if ((coin() >> 63) == 0) continue;
        const Meaning meaning = mirrored(sentence.stated);
        if (holds_out && is_held_out_combination(meaning)) continue;
        sentence = {mirrored_sentence(sentence.text), meaning};
      }
    }
  }
  s.corpus_fingerprint = std::to_string(s.train_split.motions.size()) + " " +
                         std::to_string(s.train_split.sentences.size()) + " " +
                         std::to_string(s.train_split.frame_count()) + " " +
                         std::to_string(s.train_split.vocabulary.size()) + " " +
                         std::to_string(validation_split.frame_count());

  std::vector<std::int32_t> tokens;  // every sentence's length, then its tokens
  const std::initializer_list<const DatasetSplit*> splits = {&s.train_split, &validation_split};
  for (const DatasetSplit* split : splits) {
    for (const DatasetSentence& sentence : split->sentences) {
      tokens.push_back(static_cast<std::int32_t>(sentence.tokens.size()));
      tokens.insert(tokens.end(), sentence.tokens.begin(), sentence.tokens.end());
    }
  }
  const auto normaliser_values = [&] {
    std::vector<double> values(s.normaliser.mean().begin(), s.normaliser.mean().end());
    values.insert(values.end(), s.normaliser.variance().begin(), s.normaliser.variance().end());
    return values;
  }();
  s.corpus_content = "motions " + std::to_string(s.train_split.motions.size()) + ", sentences " +
                     std::to_string(s.train_split.sentences.size()) + ", frames " +
                     std::to_string(s.train_split.frame_count()) + ", words " +
                     std::to_string(s.train_split.vocabulary.size()) + ", validation frames " +
                     std::to_string(validation_split.frame_count()) + ", train features " +
                     checksum_of(s.train_split.features) + ", validation features " +
                     checksum_of(validation_split.features) + ", sentence tokens " +
                     checksum_of(tokens) + ", normaliser " + checksum_of(normaliser_values);

  Jl2pConfig net;
  net.vocabulary_size = static_cast<Index>(s.train_split.vocabulary.size());
  net.embedding_dim = s.config.embedding_dim;
  net.hidden_size = s.config.hidden_size;
  net.sentence_layers = s.config.sentence_layers;
  net.train_embedding = !s.config.freeze_word_vectors;
  if (s.config.model == ModelKind::kPlan) {
    s.plan = std::make_shared<const PlanDecoder>(
        PlanDecoderConfig{.hidden_size = s.config.hidden_size, .feature_dim = kFeatureDim});
    s.weights = s.plan->initial_parameters<float>(s.config.seed);
  } else if (s.config.model == ModelKind::kSequence) {
    s.sequence = std::make_shared<const SequenceModel>(net);
    s.weights = s.sequence->initial_parameters<float>(s.config.seed);
    s.min_duration_s = INFINITY;
    for (const Matrix<float>& motion : s.train.motions) {
      const double seconds = static_cast<double>(motion.cols()) / s.train_split.fps;
      s.min_duration_s = std::min(s.min_duration_s, seconds);
      s.max_duration_s = std::max(s.max_duration_s, seconds);
    }
  } else {
    s.network = std::make_shared<const Jl2pModel>(net);
    s.weights = s.network->initial_parameters<float>(s.config.seed);
  }
  if (!s.config.word_vectors.empty()) {
    const text::WordVectors vectors = text::load_word_vectors(
        s.config.word_vectors, text::words_to_load(s.train_split.vocabulary));
    if (static_cast<Index>(vectors.dim) != net.embedding_dim) {
      throw InputError(s.config.word_vectors.string(),
                       "vectors have " + std::to_string(vectors.dim) +
                           " dimensions, embedding_dim is " + std::to_string(net.embedding_dim));
    }
    Eigen::MatrixXf table = s.weights[s.sentence_encoder().embedding().weight()];
    const text::EmbeddingCoverage coverage =
        text::fill_embedding_table(s.train_split.vocabulary, vectors, table, s.config.seed);
    s.weights[s.sentence_encoder().embedding().weight()] = table;
    log_info("word vectors ", s.config.word_vectors.string(), ": ", coverage.summary());
  }
  s.best_weights = s.weights;
  s.grads = ParameterBuffer<float>(s.layout());
  nn::AdamConfig adam;
  adam.learning_rate = s.config.learning_rate;
  adam.lr_decay = s.config.lr_decay;
  s.adam = std::make_unique<nn::Adam<float>>(s.layout(), adam);
  s.rng.seed(s.config.seed);

  // A fixed validation subset, drawn by its own seeded generator.
  s.validation_order.resize(s.validation.samples.size());
  for (std::size_t i = 0; i < s.validation_order.size(); ++i)
    s.validation_order[i] = static_cast<std::int32_t>(i);
  std::mt19937_64 validation_rng(s.config.seed ^ 0x9e3779b97f4a7c15ULL);
  seeded_shuffle(s.validation_order, validation_rng);
  if (s.validation_order.size() > kMaxValidationSamples)
    s.validation_order.resize(kMaxValidationSamples);
}

Trainer::~Trainer() = default;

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
  const auto weights = s.weights.flat();
  return "config: " + describe_config(s.config) + "; corpus: " + s.corpus_content +
         "; state: epochs done " + std::to_string(s.epoch) + ", next sample " +
         std::to_string(s.next_sample) + ", weights " +
         checksum_of(
             std::span<const float>(weights.data(), static_cast<std::size_t>(weights.size()))) +
         "; kernels: " + nn::kernels::active().name;
}

const std::vector<EpochReport>& Trainer::history() const {
  return state_->history;
}

const TrainerConfig& Trainer::config() const {
  return state_->config;
}

void Trainer::State::write_checkpoint(const std::filesystem::path& path) const {
  BinaryWriter w;
  w.put_string(config_fingerprint(config));
  w.put_string(corpus_fingerprint);
  w.put<std::int32_t>(epoch);
  w.put<std::uint64_t>(phase);
  w.put<std::uint64_t>(stage);
  w.put<std::int32_t>(stage_epochs);
  w.put<std::int32_t>(rising);
  w.put<double>(previous_validation);
  w.put<double>(best_validation);
  w.put<std::uint8_t>(finished ? 1 : 0);
  w.put_array<std::int32_t>(order);
  w.put<std::uint64_t>(next_sample);
  w.put<double>(epoch_loss);
  w.put<double>(epoch_gradient_norm_sum);
  w.put<double>(epoch_gradient_norm_max);
  w.put<double>(epoch_seconds);
  w.put<double>(total_seconds);
  std::ostringstream engine;
  engine << rng;
  w.put_string(engine.str());
  w.put<std::int64_t>(adam->steps());
  w.put<double>(adam->learning_rate());
  w.put<std::uint64_t>(history.size());
  for (const EpochReport& r : history) {
    w.put<std::int32_t>(r.epoch);
    w.put_string(r.phase);
    w.put<std::int64_t>(r.stage_frames);
    w.put<double>(r.train_loss);
    w.put<double>(r.validation_loss);
    w.put<double>(r.gradient_norm_mean);
    w.put<double>(r.gradient_norm_max);
    w.put<double>(r.samples_per_s);
    w.put<double>(r.seconds);
    w.put<double>(r.learning_rate);
    w.put<std::uint8_t>(r.stage_ended ? 1 : 0);
  }
  nn::write_parameters(w, weights);
  nn::write_parameters(w, best_weights);
  nn::write_parameters(w, adam->first_moment());
  nn::write_parameters(w, adam->second_moment());
  w.write_file(path, kCheckpointMagic, kCheckpointVersion, Overwrite::kReplace);
}

void Trainer::State::read_checkpoint(const std::filesystem::path& path) {
  BinaryReader r = BinaryReader::open(path, kCheckpointMagic, kCheckpointVersion);
  if (r.version() < kCheckpointVersion) {
    // Version 1 lacks the gradient norms; a checkpoint only bridges one run, so start over.
    throw InputError(path.string(), "checkpoint format version " + std::to_string(r.version()) +
                                        " was written by an older jl2p; start the training over "
                                        "(without resuming)");
  }
  if (r.get_string("config") != config_fingerprint(config)) {
    r.fail("was written with another training config; resume with the same config and flags");
  }
  if (r.get_string("corpus") != corpus_fingerprint) r.fail("was written for another corpus");
  epoch = r.get<std::int32_t>("epoch");
  phase = r.get<std::uint64_t>("phase");
  stage = r.get<std::uint64_t>("stage");
  stage_epochs = r.get<std::int32_t>("stage epochs");
  rising = r.get<std::int32_t>("rising epochs");
  previous_validation = r.get<double>("previous validation loss");
  best_validation = r.get<double>("best validation loss");
  finished = r.get<std::uint8_t>("finished") != 0;
  order = r.get_array<std::int32_t>("sample order");
  next_sample = r.get<std::uint64_t>("next sample");
  // Written between epochs (no order yet), earlier versions kept the last epoch's count here.
  if (order.empty()) next_sample = 0;
  epoch_loss = r.get<double>("epoch loss");
  epoch_gradient_norm_sum = r.get<double>("epoch gradient norm sum");
  epoch_gradient_norm_max = r.get<double>("epoch gradient norm max");
  epoch_seconds = r.get<double>("epoch seconds");
  total_seconds = r.get<double>("total seconds");
  if (phase >= phases.size() || stage >= phases[phase].stages.size() ||
      next_sample > order.size()) {
    r.fail("schedule position is out of range");
  }
  for (std::int32_t i : order) {
    if (i < 0 || static_cast<std::size_t>(i) >= train.samples.size())
      r.fail("sample order is out of range");
  }
  std::istringstream engine(r.get_string("random engine"));
  engine >> rng;
  if (!engine) r.fail("random engine state is damaged");
  const auto steps = r.get<std::int64_t>("optimizer steps");
  const double learning_rate = r.get<double>("learning rate");
  const auto reports = r.get<std::uint64_t>("history length");
  if (reports != static_cast<std::uint64_t>(epoch))
    r.fail("history does not match the epoch count");
  history.clear();
  for (std::uint64_t k = 0; k < reports; ++k) {
    EpochReport e;
    e.epoch = r.get<std::int32_t>("history epoch");
    e.phase = r.get_string("history phase");
    e.stage_frames = r.get<std::int64_t>("history stage");
    e.train_loss = r.get<double>("history train loss");
    e.validation_loss = r.get<double>("history validation loss");
    e.gradient_norm_mean = r.get<double>("history gradient norm mean");
    e.gradient_norm_max = r.get<double>("history gradient norm max");
    e.samples_per_s = r.get<double>("history samples/s");
    e.seconds = r.get<double>("history seconds");
    e.learning_rate = r.get<double>("history learning rate");
    e.stage_ended = r.get<std::uint8_t>("history stage end") != 0;
    history.push_back(std::move(e));
  }
  nn::read_parameters(r, weights);
  nn::read_parameters(r, best_weights);
  ParameterBuffer<float> m(layout()), v(layout());
  nn::read_parameters(r, m);
  nn::read_parameters(r, v);
  r.expect_end();
  if (!(learning_rate > 0) || steps < 0) r.fail("optimizer state is damaged");
  adam->restore(steps, learning_rate, m, v);
}

void Trainer::resume(const std::filesystem::path& checkpoint) {
  state_->read_checkpoint(checkpoint);
}

std::optional<TrainedModel> Trainer::run(const TrainerCallbacks& callbacks,
                                         const std::filesystem::path& checkpoint,
                                         const std::atomic<bool>* stop) {
  State& s = *state_;
  const TrainerConfig& c = s.config;
  ParallelGradients<float> gradients =
      s.plan       ? ParallelGradients<float>(*s.plan, c.threads)
      : s.sequence ? ParallelGradients<float>(*s.sequence, c.duration_weight, c.threads)
                   : ParallelGradients<float>(*s.network, c.threads);
  TrainingBatch<float> batch;
  const auto fill = [&](const SplitData& data, std::span<const std::int32_t> order, Index steps) {
    if (s.plan) {
      fill_plan_batch(data, order, steps, s.train_split.fps, batch);
    } else if (s.sequence) {
      fill_sequence_batch(data, order, steps, s.train_split.fps, batch);
    } else {
      fill_batch(data, order, steps, batch);
    }
  };
  gradients.share_work_with(s.group);
  // A stop asked of any rank stops every rank at the same batch.
  const auto stopped = [&] {
    const bool mine = stop != nullptr && stop->load();
    return s.group != nullptr ? s.group->any(mine) : mine;
  };
  const auto save = [&] {
    if (!checkpoint.empty() && s.writes()) s.write_checkpoint(checkpoint);
  };
  using Clock = std::chrono::steady_clock;

  while (!s.finished) {
    const Phase& phase = s.phases[s.phase];
    const Index steps = phase.stages[s.stage];
    if (s.order.empty()) {  // a new epoch
      s.order.resize(s.train.originals);
      for (std::size_t i = 0; i < s.order.size(); ++i) {
        const bool mirror = !s.train.mirror_of.empty() && s.train.mirror_of[i] >= 0 &&
                            (s.rng() >> 63) != 0;  // a coin per motion per epoch
        s.order[i] = mirror ? s.train.mirror_of[i] : static_cast<std::int32_t>(i);
      }
      seeded_shuffle(s.order, s.rng);
      if (s.sequence || s.plan)
        group_by_length(s.train, static_cast<std::size_t>(c.batch_size), s.rng, s.order);
      s.next_sample = 0;
      s.epoch_loss = 0;
      s.epoch_gradient_norm_sum = 0;
      s.epoch_gradient_norm_max = 0;
      s.epoch_seconds = 0;
    }
    // Training batches.
    while (s.next_sample < s.order.size()) {
      if (stopped()) {
        save();
        return std::nullopt;
      }
      const auto started = Clock::now();
      const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(c.batch_size),
                                                      s.order.size() - s.next_sample);
      fill(s.train, std::span<const std::int32_t>(s.order).subspan(s.next_sample, count), steps);
      const EncoderPath path =
          phase.path ? *phase.path
                     : ((s.rng() >> 63) != 0 ? EncoderPath::kSentence : EncoderPath::kPose);
      const float loss = gradients.compute(s.weights, batch, path, phase.loss, s.grads);
      if (!std::isfinite(loss)) {
        const std::string message = "training: the loss became " + std::to_string(loss) +
                                    " in epoch " + std::to_string(s.epoch + 1) +
                                    "; lower learning_rate or set clip_norm";
        // Every rank sums the same loss, so every rank stops here.
        if (s.group != nullptr)
          throw GroupError(ExitCode::kRuntimeFailure, message, s.group->rank() == 0);
        throw RuntimeError(message);
      }
      const double gradient_norm = c.clip_norm > 0 ? nn::clip_gradient_norm(s.grads, c.clip_norm)
                                                   : nn::gradient_norm(s.grads);
      s.epoch_gradient_norm_sum += gradient_norm;
      s.epoch_gradient_norm_max = std::max(s.epoch_gradient_norm_max, gradient_norm);
      s.adam->step(s.weights, s.grads, phase.update_prefix);
      s.next_sample += count;
      s.epoch_loss += loss;
      s.epoch_seconds += std::chrono::duration<double>(Clock::now() - started).count();
      if (callbacks.on_batch) {
        callbacks.on_batch({s.epoch + 1, steps, static_cast<std::int64_t>(s.next_sample),
                            static_cast<std::int64_t>(s.order.size()),
                            s.epoch_loss / static_cast<double>(s.next_sample)});
      }
    }
    // Validation on the fixed subset, the phase's path, the current prediction length.
    const auto validation_started = Clock::now();
    double validation_loss = 0;
    for (std::size_t begin = 0; begin < s.validation_order.size();
         begin += static_cast<std::size_t>(c.batch_size)) {
      const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(c.batch_size),
                                                      s.validation_order.size() - begin);
      fill(s.validation, std::span<const std::int32_t>(s.validation_order).subspan(begin, count),
           steps);
      validation_loss += gradients.evaluate(s.weights, batch, phase.validation_path, phase.loss);
    }
    validation_loss /= static_cast<double>(s.validation_order.size());
    s.epoch_seconds += std::chrono::duration<double>(Clock::now() - validation_started).count();
    if (s.group != nullptr) {  // rank 0's time, so the time budget ends every rank's phase alike
      s.epoch_seconds = s.group->all_gather(std::span<const double>(&s.epoch_seconds, 1)).front();
    }
    s.total_seconds += s.epoch_seconds;

    ++s.epoch;
    ++s.stage_epochs;
    EpochReport report;
    report.epoch = s.epoch;
    report.phase = phase.name;
    report.stage_frames = steps;
    report.train_loss = s.epoch_loss / static_cast<double>(s.order.size());
    const auto batches = (s.order.size() + static_cast<std::size_t>(c.batch_size) - 1) /
                         static_cast<std::size_t>(c.batch_size);
    report.gradient_norm_mean = s.epoch_gradient_norm_sum / static_cast<double>(batches);
    report.gradient_norm_max = s.epoch_gradient_norm_max;
    report.validation_loss = validation_loss;
    report.seconds = s.epoch_seconds;
    report.samples_per_s = static_cast<double>(s.order.size()) / std::max(s.epoch_seconds, 1e-9);
    report.learning_rate = s.adam->learning_rate();
    s.adam->end_epoch();

    if (validation_loss < s.best_validation) {
      s.best_validation = validation_loss;
      s.best_weights = s.weights;
    }
    s.rising = validation_loss > s.previous_validation ? s.rising + 1 : 0;
    s.previous_validation = validation_loss;
    // The time budget is shared equally by the phases, so a two-phase schedule (--no-joint,
    // Lin et al.) trains both of its encoders; running out ends the phase.
    double phase_seconds = report.seconds;
    for (auto it = s.history.rbegin(); it != s.history.rend() && it->phase == phase.name; ++it) {
      phase_seconds += it->seconds;
    }
    const bool out_of_time =
        c.time_budget_s > 0 &&
        phase_seconds >= c.time_budget_s / static_cast<double>(s.phases.size());
    const bool out_of_epochs = s.epoch >= c.max_epochs;
    const bool final_stage = s.phase + 1 == s.phases.size() && s.stage + 1 == phase.stages.size();
    const bool stage_done = s.rising >= c.patience || (!final_stage && c.max_stage_epochs > 0 &&
                                                       s.stage_epochs >= c.max_stage_epochs);
    if (stage_done || out_of_time || out_of_epochs) {
      report.stage_ended = true;
      s.weights = s.best_weights;  // the stage's best validation epoch
      s.stage_epochs = 0;
      s.rising = 0;
      s.previous_validation = INFINITY;
      s.best_validation = INFINITY;  // the next stage is judged at its own length
      if (out_of_epochs) {
        s.finished = true;
      } else if (out_of_time || ++s.stage == phase.stages.size()) {
        s.stage = 0;
        if (++s.phase == s.phases.size()) s.finished = true;
      }
    }
    s.order.clear();  // between epochs: the next one shuffles anew
    s.next_sample = 0;
    s.history.push_back(report);
    save();
    if (callbacks.on_epoch) callbacks.on_epoch(report);
  }
  if (s.plan) s.finish_plan();
  return s.trained_model();
}

void Trainer::State::finish_plan() {
  ParserTrainingOptions options;
  options.network = {.embedding_dim = config.parser_embedding_dim,
                     .hidden_size = config.parser_hidden_size,
                     .slot_size = config.parser_slot_size};
  options.epochs = config.parser_epochs;
  options.lr_decay = config.parser_lr_decay;
  options.seed = config.seed;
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
  model.start_pose = Eigen::VectorXf::Zero(kFeatureDim);
  for (const Matrix<float>& motion : train.motions) model.start_pose += motion.col(0);
  model.start_pose /= static_cast<float>(train.motions.size());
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
  info["window"] = config.window;
  info["pad_last_window"] = config.pad_last_window;
  info["stages"] = config.stage_lengths();
  info["patience"] = config.patience;
  info["seed"] = config.seed;
  info["threads"] = config.threads;
  info["epochs"] = epoch;
  info["seconds"] = total_seconds;
  // The best validation loss of the last completed stage (the weights returned).
  double final_validation = INFINITY;
  for (auto it = history.rbegin(); it != history.rend(); ++it) {
    if (it != history.rbegin() && it->stage_ended) break;
    final_validation = std::min(final_validation, it->validation_loss);
  }
  if (std::isfinite(final_validation)) info["validation_loss"] = final_validation;
  info["train_samples"] = train.originals;
  if (config.mirror) {
    info["mirror_images"] = std::count_if(train.mirror_of.begin(), train.mirror_of.end(),
                                          [](auto i) { return i >= 0; });
  }
  model.training_json = info.dump();
  return model;
}

}  // namespace jl2p::model
