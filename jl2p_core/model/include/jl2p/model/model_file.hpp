// A trained JL2P model as one file: what `jl2p train` writes and `jl2p generate`, `jl2p eval`,
// `jl2p run` and the ROS node read.
//
// File: BinaryWriter container (util/binary_file.hpp), magic "JL2PMODL", version 4; payload,
// little-endian, in this order:
//   kind       string: "jl2p", "sequence" or "plan" (version 2 on; a version 1 file is JL2P)
//   config     u64 vocabulary_size, u64 embedding_dim, u64 hidden_size, u32 sentence_layers,
//              u64 feature_dim (68), u8 train_embedding
//   motion     f64 fps (frames per second of the features), u64 window (frames per decoded
//              window, the T of training), f64 facing_sigma_frames
//   durations  sequence model only: f64 shortest, f64 longest motion of training (seconds)
//   start pose f32 array (feature_dim): the z-normalised first frame generation starts from
//              (the mean first frame of the training motions that begin standing)
//   vocabulary text::Vocabulary::write (u64 count + strings; 0 "<pad>", 1 "<unk>")
//   normaliser FeatureNormaliser::write (u32 dim, f64 means, f64 variances)
//   training   string: JSON describing how it was made (data, config, command, epochs, losses)
//   plan       plan model only: u32 clause factor count (7), u32 per factor its class count
//              (clause_factors.hpp: actions, directions, speeds, sides, rotations, angles,
//              manners; version 3 on), u32 the version of the decoder's conditions it was
//              trained with (kPlanConditioning, motion_plan.hpp; version 4 on: a version 3
//              file is read as of conditions 2), u32 count then per low start pose u32 posture and
//              f32 array (feature_dim): the mean first frame of the motions that begin by
//              standing up from it (seated, kneeling, lying), u64 parser
//              embedding, u64 parser hidden, u64 parser slot size, f64 refusal confidence, u64
//              count + strings: the keys that name an action, the plan tables (PlanTables::write:
//              keys of 7 i32), the parser's weights (nn::write_parameters); `vocabulary` is then
//              the parser's keys and config.hidden_size the decoder's
//   weights    nn::write_parameters (u64 tensor count; per tensor: name, u64 rows, u64 cols,
//              f32 array column-major; see parameter_io.hpp)
// A truncated or corrupted file, an unknown kind, a newer version, or weights that do not fit
// the kind and config is one InputError naming the file; so is a plan model made for other
// clause factors (a version 2 plan model: 14 actions, no manner), saying what differs, and one
// trained with other decoder conditions than this jl2p's, saying to retrain. Versions 3 and 4
// changed only the plan models: a JL2P or sequence model of version 1 to 3 reads as before.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/model/command_parser.hpp"
#include "jl2p/model/jl2p_model.hpp"
#include "jl2p/model/motion_plan.hpp"
#include "jl2p/model/plan_decoder.hpp"
#include "jl2p/model/sequence_model.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/motion/normaliser.hpp"
#include "jl2p/text/vocabulary.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p::model {

inline constexpr std::string_view kModelFileMagic = "JL2PMODL";
inline constexpr std::uint32_t kModelFileVersion = 4;

enum class ModelKind {
  kJl2p,      // the paper's model (jl2p_model.hpp)
  kSequence,  // whole-motion decoding with time, attention and duration (sequence_model.hpp)
  kPlan,      // a parsed plan, decoded clause by clause (command_parser.hpp, plan_decoder.hpp)
};
// "jl2p", "sequence", "plan".
std::string_view model_kind_name(ModelKind kind);
std::optional<ModelKind> parse_model_kind(std::string_view name);

struct TrainedModel {
  ModelKind kind = ModelKind::kJl2p;
  std::shared_ptr<const Jl2pModel> network;       // kJl2p: structure from the config
  std::shared_ptr<const SequenceModel> sequence;  // kSequence
  std::shared_ptr<const PlanDecoder> plan;        // kPlan: the decoder (weights: `weights`)
  std::shared_ptr<const CommandParser> parser;    // kPlan: the parser (keys: `vocabulary`)
  ParameterBuffer<float> parser_weights;
  PlanTables plan_tables;
  double refusal_confidence = 0;  // kPlan: a parse less sure than this is refused
  // kPlan: the version of plan_conditions the decoder was trained with; load refuses a file of
  // another than kPlanConditioning.
  std::uint32_t plan_conditioning = kPlanConditioning;
  // kPlan: keys that name an action, and pairs of adjacent keys as "stand up" (sorted): a
  // refusal says when a sentence has none.
  std::vector<std::string> action_keys;
  Jl2pConfig plan_config;          // kPlan: what config() says (keys, parser embedding, decoder)
  ParameterBuffer<float> weights;  // of layout()
  text::Vocabulary vocabulary;
  FeatureNormaliser normaliser;
  double fps = 12.5;               // frame rate of generated features
  Index window = 16;               // frames per decoded window
  double facing_sigma_frames = 0;  // the features' facing smoothing (provenance)
  Eigen::VectorXf start_pose;      // feature_dim, z-normalised: the first frame standing
  // kPlan: per posture other than standing, the mean first frame of the trained motions that
  // begin in it (their first clause stands up: seated, kneeling from=knees, lying from=floor); a
  // posture no
  // trained motion began in has none (then start_pose).
  std::map<Posture, Eigen::VectorXf> low_start_poses;
  std::string training_json = "{}";  // provenance
  // kSequence: the shortest and longest motion it was trained on; a duration it is asked to
  // plan is clamped to these.
  double min_duration_s = 0, max_duration_s = 0;

  // The first frame a motion of `meaning` is generated from: seated, kneeling or lying when it
  // begins by standing up from there (start_posture; and the model was trained on such), else
  // start_pose.
  const Eigen::VectorXf& start_pose_for(const Meaning& meaning) const;
  const Jl2pConfig& config() const;
  const std::shared_ptr<const ParameterLayout>& layout() const;
  Index trainable_parameter_count() const { return layout()->trainable_size(); }

  void save(const std::filesystem::path& path, Overwrite overwrite) const;
  static TrainedModel load(const std::filesystem::path& path);
};

}  // namespace jl2p::model
