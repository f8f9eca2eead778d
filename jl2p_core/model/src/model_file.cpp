#include "jl2p/model/model_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/nn/parameter_io.hpp"
#include "jl2p/util/binary_file.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {

namespace {

// Trained weights stay far below this (the shipped model's largest is 4.1); a weight this
// large is a damaged file, which would otherwise surface as "a value is not a finite number"
// deep in generation.
constexpr double kMaxWeightMagnitude = 1e4;

// Sizes far beyond any real model are treated as corruption before anything is allocated.
constexpr std::uint64_t kMaxDimension = 1u << 20;

Index read_dimension(BinaryReader& reader, const std::string& field) {
  const auto value = reader.get<std::uint64_t>(field);
  if (value == 0 || value > kMaxDimension) {
    reader.fail(field + " is " + std::to_string(value) + ", expected 1.." +
                std::to_string(kMaxDimension));
  }
  return static_cast<Index>(value);
}

}  // namespace

std::string_view model_kind_name(ModelKind kind) {
  return kind == ModelKind::kSequence ? "sequence" : kind == ModelKind::kPlan ? "plan" : "jl2p";
}

std::optional<ModelKind> parse_model_kind(std::string_view name) {
  if (name == "jl2p") return ModelKind::kJl2p;
  if (name == "sequence") return ModelKind::kSequence;
  if (name == "plan") return ModelKind::kPlan;
  return std::nullopt;
}

const Eigen::VectorXf& TrainedModel::start_pose_for(const Meaning& meaning) const {
  const auto low = low_start_poses.find(start_posture(meaning));
  return low != low_start_poses.end() ? low->second : start_pose;
}

const Jl2pConfig& TrainedModel::config() const {
  if (kind == ModelKind::kPlan) return plan_config;
  return kind == ModelKind::kSequence ? sequence->config() : network->config();
}

const std::shared_ptr<const ParameterLayout>& TrainedModel::layout() const {
  if (kind == ModelKind::kPlan) return plan->layout();
  return kind == ModelKind::kSequence ? sequence->layout() : network->layout();
}

void TrainedModel::save(const std::filesystem::path& path, Overwrite overwrite) const {
  const Jl2pConfig& c = config();
  if (weights.size() != layout()->buffer_size()) {
    throw std::logic_error("TrainedModel::save: weights do not match the network");
  }
  if (start_pose.size() != c.feature_dim)
    throw std::logic_error("TrainedModel::save: start pose size");
  for (const auto& [posture, pose] : low_start_poses)
    if (posture == Posture::kStanding || pose.size() != c.feature_dim)
      throw std::logic_error("TrainedModel::save: a low start pose's posture or size");
  BinaryWriter writer;
  writer.put_string(std::string(model_kind_name(kind)));
  writer.put<std::uint64_t>(static_cast<std::uint64_t>(c.vocabulary_size));
  writer.put<std::uint64_t>(static_cast<std::uint64_t>(c.embedding_dim));
  writer.put<std::uint64_t>(static_cast<std::uint64_t>(c.hidden_size));
  writer.put<std::uint32_t>(static_cast<std::uint32_t>(c.sentence_layers));
  writer.put<std::uint64_t>(static_cast<std::uint64_t>(c.feature_dim));
  writer.put<std::uint8_t>(c.train_embedding ? 1 : 0);
  writer.put<double>(fps);
  writer.put<std::uint64_t>(static_cast<std::uint64_t>(window));
  writer.put<double>(facing_sigma_frames);
  if (kind == ModelKind::kSequence) {
    writer.put<double>(min_duration_s);
    writer.put<double>(max_duration_s);
  }
  writer.put_array<float>(
      std::span<const float>(start_pose.data(), static_cast<std::size_t>(start_pose.size())));
  vocabulary.write(writer);
  normaliser.write(writer);
  writer.put_string(training_json);
  if (kind == ModelKind::kPlan) {
    writer.put<std::uint32_t>(static_cast<std::uint32_t>(kClauseFactorCount));
    for (const int classes : kFactorClasses)
      writer.put<std::uint32_t>(static_cast<std::uint32_t>(classes));
    writer.put<std::uint32_t>(plan_conditioning);
    writer.put<std::uint32_t>(static_cast<std::uint32_t>(low_start_poses.size()));
    for (const auto& [posture, pose] : low_start_poses) {
      writer.put<std::uint32_t>(static_cast<std::uint32_t>(posture));
      writer.put_array<float>(
          std::span<const float>(pose.data(), static_cast<std::size_t>(pose.size())));
    }
    const CommandParserConfig& p = parser->config();
    writer.put<std::uint64_t>(static_cast<std::uint64_t>(p.embedding_dim));
    writer.put<std::uint64_t>(static_cast<std::uint64_t>(p.hidden_size));
    writer.put<std::uint64_t>(static_cast<std::uint64_t>(p.slot_size));
    writer.put<double>(refusal_confidence);
    writer.put<std::uint64_t>(action_keys.size());
    for (const std::string& key : action_keys) writer.put_string(key);
    plan_tables.write(writer);
    nn::write_parameters(writer, parser_weights);
  }
  nn::write_parameters(writer, weights);
  writer.write_file(path, kModelFileMagic, kModelFileVersion, overwrite);
}

namespace {

// The network's sizes, as the file states them (the first fields after the model kind).
Jl2pConfig read_network_config(BinaryReader& reader) {
  Jl2pConfig config;
  config.vocabulary_size = read_dimension(reader, "vocabulary size");
  config.embedding_dim = read_dimension(reader, "embedding dimension");
  config.hidden_size = read_dimension(reader, "hidden size");
  const auto layers = reader.get<std::uint32_t>("sentence encoder layers");
  if (layers == 0 || layers > 16)
    reader.fail("sentence encoder layers is " + std::to_string(layers) + ", expected 1..16");
  config.sentence_layers = static_cast<int>(layers);
  config.feature_dim = read_dimension(reader, "feature dimension");
  if (config.feature_dim != kFeatureDim) {
    reader.fail("feature dimension is " + std::to_string(config.feature_dim) + ", expected " +
                std::to_string(kFeatureDim));
  }
  config.train_embedding = reader.get<std::uint8_t>("train embedding flag") != 0;
  return config;
}

// The frame rate, window and facing smoothing the model was trained at; a sequence model's
// range of trained durations.
void read_timing(BinaryReader& reader, TrainedModel& model) {
  model.fps = reader.get<double>("fps");
  if (!(model.fps > 0 && model.fps <= 1000)) reader.fail("fps is not in (0, 1000]");
  model.window = read_dimension(reader, "window length");
  model.facing_sigma_frames = reader.get<double>("facing sigma");
  if (!(model.facing_sigma_frames >= 0) || !std::isfinite(model.facing_sigma_frames)) {
    reader.fail("facing sigma is not a finite number >= 0");
  }
  if (model.kind == ModelKind::kSequence) {
    model.min_duration_s = reader.get<double>("shortest duration");
    model.max_duration_s = reader.get<double>("longest duration");
    if (!(model.min_duration_s > 0 && model.min_duration_s <= model.max_duration_s &&
          model.max_duration_s <= 3600)) {
      reader.fail("trained durations are not 0 < shortest <= longest <= 3600 s");
    }
  }
}

// The start pose, the vocabulary (as many words as the config says), the normaliser and the
// training record.
void read_start_and_vocabulary(BinaryReader& reader, const Jl2pConfig& config,
                               TrainedModel& model) {
  const std::vector<float> start = reader.get_array<float>("start pose");
  if (static_cast<Index>(start.size()) != config.feature_dim)
    reader.fail("start pose is not 68 values long");
  model.start_pose = Eigen::Map<const Eigen::VectorXf>(start.data(), config.feature_dim);
  if (!model.start_pose.allFinite()) reader.fail("start pose has a value that is not finite");
  model.vocabulary = text::Vocabulary::read(reader);
  if (static_cast<Index>(model.vocabulary.size()) != config.vocabulary_size) {
    reader.fail("vocabulary has " + std::to_string(model.vocabulary.size()) +
                " words, the config says " + std::to_string(config.vocabulary_size));
  }
  model.normaliser = FeatureNormaliser::read(reader);
  model.training_json = reader.get_string("training description");
}

// What a model trained on other clause factors than this jl2p's is told.
constexpr std::string_view kRetrainPlan =
    ": retrain it (jl2p train; the shipped model: scripts/train-shipped-model.sh BUILD plan)";

// The clause factors' class counts a plan model was made for (version 3 on); InputError through
// the reader unless they are this jl2p's (a version 2 file: the 14 actions before issue 30).
void check_plan_layout(BinaryReader& reader) {
  if (reader.version() < 3) {
    constexpr std::array<int, kClauseFactorCount> kVersion2 = {14, 6, 4, 4, 3, 4, 1};
    reader.fail("a plan model of format version 2, for " + factor_counts_difference(kVersion2) +
                std::string(kRetrainPlan));
  }
  const auto factors = reader.get<std::uint32_t>("clause factor count");
  if (factors != kClauseFactorCount) {
    reader.fail("a plan model of " + std::to_string(factors) + " clause factors; this jl2p knows " +
                std::to_string(kClauseFactorCount) + std::string(kRetrainPlan));
  }
  std::array<int, kClauseFactorCount> recorded{};
  for (int& classes : recorded) {
    const auto value = reader.get<std::uint32_t>("clause factor classes");
    classes = static_cast<int>(std::min<std::uint32_t>(value, kMaxDimension));
  }
  const std::string difference = factor_counts_difference(recorded);
  if (!difference.empty())
    reader.fail("a plan model for " + difference + std::string(kRetrainPlan));
}

// The version of the decoder's conditions a plan model was trained with (version 4 on; a
// version 3 file: kFormat3PlanConditioning); InputError through the reader unless it is this
// jl2p's.
std::uint32_t read_plan_conditioning(BinaryReader& reader) {
  constexpr std::uint32_t kFormat3PlanConditioning = 2;  // the shipped model of format 3's
  if (reader.version() < 4) return kFormat3PlanConditioning;
  const auto recorded = reader.get<std::uint32_t>("decoder conditions version");
  if (recorded == kPlanConditioning) return recorded;
  const std::string trained =
      "a plan model trained with decoder conditions of version " + std::to_string(recorded);
  const std::string ours = std::to_string(kPlanConditioning);
  if (recorded > kPlanConditioning)
    reader.fail(trained + ", newer than this jl2p's " + ours +
                ": use the jl2p that trained it, or retrain");
  reader.fail(trained + "; this jl2p's are version " + ours + " (" +
              std::string(kPlanConditioningChange) + ")" + std::string(kRetrainPlan));
}

// A plan model's low start poses: a count, then per pose its posture (seated, kneeling, lying:
// one each at most) and feature_dim finite values.
std::map<Posture, Eigen::VectorXf> read_low_start_poses(BinaryReader& reader,
                                                        const Jl2pConfig& config) {
  const auto count = reader.get<std::uint32_t>("low start pose count");
  if (count >= kPostureCount)
    reader.fail(std::to_string(count) + " low start poses, more than the " +
                std::to_string(kPostureCount - 1) + " postures other than standing");
  std::map<Posture, Eigen::VectorXf> poses;
  for (std::uint32_t i = 0; i < count; ++i) {
    const auto index = reader.get<std::uint32_t>("start posture");
    if (index == 0 || index >= kPostureCount)
      reader.fail("a low start pose of posture " + std::to_string(index) +
                  " (expected 1 seated, 2 kneeling or 3 lying)");
    const auto posture = static_cast<Posture>(index);
    const std::string what = std::string(posture_name(posture)) + " start pose";
    const std::vector<float> values = reader.get_array<float>(what);
    if (static_cast<Index>(values.size()) != config.feature_dim)
      reader.fail(what + " is not 68 values long");
    Eigen::VectorXf pose =
        Eigen::Map<const Eigen::VectorXf>(values.data(), static_cast<Index>(values.size()));
    if (!pose.allFinite()) reader.fail(what + " has a value that is not finite");
    if (!poses.emplace(posture, std::move(pose)).second) reader.fail("a second " + what);
  }
  return poses;
}

// A plan model's parser, refusal threshold, action keys, plan tables and decoder.
void read_plan_parts(BinaryReader& reader, const Jl2pConfig& config, TrainedModel& model) {
  check_plan_layout(reader);
  model.plan_conditioning = read_plan_conditioning(reader);
  // After the factor counts: a plan file of another layout was refused above, before these.
  model.low_start_poses = read_low_start_poses(reader, config);
  CommandParserConfig parser;
  parser.vocabulary_size = config.vocabulary_size;
  parser.embedding_dim = read_dimension(reader, "parser embedding");
  parser.hidden_size = read_dimension(reader, "parser hidden size");
  parser.slot_size = read_dimension(reader, "parser slot size");
  model.refusal_confidence = reader.get<double>("refusal confidence");
  if (!(model.refusal_confidence >= 0 && model.refusal_confidence < 1))
    reader.fail("refusal confidence is not in [0, 1)");
  const auto action_keys = reader.get<std::uint64_t>("action key count");
  if (action_keys > reader.remaining()) reader.fail("action key count is larger than the file");
  for (std::uint64_t i = 0; i < action_keys; ++i)
    model.action_keys.push_back(reader.get_string("action key"));
  if (!std::is_sorted(model.action_keys.begin(), model.action_keys.end()))
    reader.fail("action keys are not sorted");
  model.plan_tables = PlanTables::read(reader);
  try {
    model.parser = std::make_shared<const CommandParser>(parser);
    model.plan = std::make_shared<const PlanDecoder>(
        PlanDecoderConfig{.hidden_size = config.hidden_size, .feature_dim = config.feature_dim});
  } catch (const InputError& e) {
    reader.fail(e.what());
  }
  model.parser_weights = ParameterBuffer<float>(model.parser->layout());
  nn::read_parameters(reader, model.parser_weights, kMaxWeightMagnitude);
  model.plan_config = config;
}

// The JL2P or sequence network of `config` (InputError through the reader where it is not one).
void build_network(BinaryReader& reader, const Jl2pConfig& config,
                   const std::filesystem::path& path, TrainedModel& model) {
  try {
    config.validate(path.string());
    if (model.kind == ModelKind::kSequence) {
      model.sequence = std::make_shared<const SequenceModel>(config);
    } else {
      model.network = std::make_shared<const Jl2pModel>(config);
    }
  } catch (const InputError& e) {
    reader.fail(e.what());
  }
}

}  // namespace

TrainedModel TrainedModel::load(const std::filesystem::path& path) {
  BinaryReader reader = BinaryReader::open(path, kModelFileMagic, kModelFileVersion);
  TrainedModel model;
  if (reader.version() >= 2) {
    const std::string kind = reader.get_string("model kind");
    const std::optional<ModelKind> parsed = parse_model_kind(kind);
    if (!parsed)
      reader.fail("model kind '" + kind + "' is unknown (expected jl2p, sequence or plan)");
    model.kind = *parsed;
  }
  const Jl2pConfig config = read_network_config(reader);
  read_timing(reader, model);
  read_start_and_vocabulary(reader, config, model);
  if (model.kind == ModelKind::kPlan) {
    read_plan_parts(reader, config, model);
  } else {
    build_network(reader, config, path, model);
  }
  model.weights = ParameterBuffer<float>(model.layout());
  nn::read_parameters(reader, model.weights, kMaxWeightMagnitude);
  reader.expect_end();
  return model;
}

}  // namespace jl2p::model
