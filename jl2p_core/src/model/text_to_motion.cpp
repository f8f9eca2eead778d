#include "jl2p/model/text_to_motion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "jl2p/text/tokenizer.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"

namespace jl2p::model {

namespace {

// Seconds in a message, to the centisecond.
std::string seconds_text(double seconds) {
  return format_number(std::round(seconds * 100) / 100);
}

}  // namespace

SentenceTokens encode_sentence(const TrainedModel& model, std::string_view sentence,
                               const std::string& where) {
  const std::vector<std::string> words = text::tokenize(sentence, where);  // 1..kMaxWords words
  SentenceTokens tokens;
  tokens.ids = model.vocabulary.encode(words);
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (tokens.ids[i] == text::Vocabulary::kUnk) tokens.unknown_words.push_back(words[i]);
  }
  return tokens;
}

namespace {

// The sequence model's encoding of `sentences` in workspace.sequence, computed unless it holds
// them already (predict_durations then model_features encode a batch once).
void encode_once(const TrainedModel& model, std::span<const Sentence> sentences,
                 InferenceWorkspace& workspace) {
  if (std::equal(sentences.begin(), sentences.end(), workspace.encoded.begin(),
                 workspace.encoded.end())) {
    return;
  }
  workspace.encoded.clear();
  model.sequence->encode(model.weights, sentences, workspace.sequence);
  workspace.encoded.assign(sentences.begin(), sentences.end());
}

}  // namespace

std::vector<double> predict_durations(const TrainedModel& model,
                                      std::span<const Sentence> sentences,
                                      InferenceWorkspace& workspace) {
  if (model.kind != ModelKind::kSequence) return {};
  encode_once(model, sentences, workspace);
  std::vector<double> seconds(sentences.size());
  for (std::size_t b = 0; b < sentences.size(); ++b) {
    seconds[b] =
        kDurationReference *
        std::exp(static_cast<double>(workspace.sequence.duration(0, static_cast<Index>(b))));
  }
  return seconds;
}

DurationPlan plan_duration(const TrainedModel& model, double predicted_s,
                           std::optional<double> requested_s, const std::string& where) {
  DurationPlan plan;
  plan.predicted_s = predicted_s;
  const double wanted = requested_s.value_or(predicted_s);
  plan.planned_s = std::clamp(wanted, model.min_duration_s, model.max_duration_s);
  plan.clamped = plan.planned_s != wanted;
  if (plan.clamped) {
    log_warn(where, ": ", requested_s ? "the requested " : "the predicted ", seconds_text(wanted),
             " s is outside the ", seconds_text(model.min_duration_s), "-",
             seconds_text(model.max_duration_s),
             " s the model was trained on; the command is planned over ",
             seconds_text(plan.planned_s), " s");
  }
  return plan;
}

std::string duration_plan_text(const DurationPlan& plan) {
  if (plan.planned_s == plan.predicted_s) {
    return "the command takes " + seconds_text(plan.predicted_s) + " s (predicted)";
  }
  return "the command is planned over " + seconds_text(plan.planned_s) + " s (predicted " +
         seconds_text(plan.predicted_s) + " s)";
}

void log_duration_plans(std::span<const DurationPlan> plans) {
  for (std::size_t i = 0; i < plans.size(); ++i)
    log_info("sentence ", i + 1, ": ", duration_plan_text(plans[i]));
}

namespace {

// Frame `from` on of `features` (F x frames) become frame from-1 with the root at rest: the
// subject stands where the command ended (as the trainer pads motions past their end).
void hold_pose_from(Matrix<float>& features, Index from, const FeatureNormaliser& normaliser) {
  if (from >= features.cols()) return;
  const FeatureMatrix rest = normaliser.normalise(FeatureMatrix::Zero(1, kFeatureDim));
  Eigen::VectorXf held = features.col(from - 1);
  for (int k : {kFeatureVelocityX, kFeatureVelocityZ, kFeatureYawVelocity})
    held(k) = static_cast<float>(rest(0, k));
  for (Index f = from; f < features.cols(); ++f) features.col(f) = held;
}

}  // namespace

std::vector<Matrix<float>> model_features(const TrainedModel& model,
                                          std::span<const Sentence> sentences,
                                          const Eigen::Ref<const Matrix<float>>& first_frames,
                                          Index frames, std::span<const double> planned_s,
                                          InferenceWorkspace& workspace) {
  if (model.kind == ModelKind::kJl2p) {
    return model::generate<float>(*model.network, model.weights, sentences, first_frames, frames,
                                  model.window, workspace.jl2p);
  }
  const Index B = static_cast<Index>(sentences.size());
  if (frames < 1) throw InputError("generate", "the number of frames must be at least 1");
  if (static_cast<Index>(planned_s.size()) != B) {
    throw InputError("generate", std::to_string(planned_s.size()) + " durations for " +
                                     std::to_string(B) + " sentences");
  }
  std::vector<Index> command_frames(planned_s.size());
  Index longest = 1;
  for (std::size_t b = 0; b < planned_s.size(); ++b) {
    if (!(planned_s[b] > 0) || !std::isfinite(planned_s[b]))
      throw InputError("generate", "a planned duration is not a positive number of seconds");
    command_frames[b] = std::min(frames_for_seconds(planned_s[b], model.fps), frames);
    longest = std::max(longest, command_frames[b]);
  }
  encode_once(model, sentences, workspace);
  if (first_frames.rows() != model.config().feature_dim || first_frames.cols() != B) {
    throw InputError("generate", "first frames are " + std::to_string(first_frames.rows()) + " x " +
                                     std::to_string(first_frames.cols()) + ", expected " +
                                     std::to_string(model.config().feature_dim) + " x " +
                                     std::to_string(B));
  }
  std::vector<Matrix<float>> motions(planned_s.size(), Matrix<float>(first_frames.rows(), frames));
  for (Index b = 0; b < B; ++b) motions[static_cast<std::size_t>(b)].col(0) = first_frames.col(b);
  if (longest > 1) {
    Matrix<float>& outputs = workspace.sequence_outputs;
    model.sequence->generate<float>(model.weights, workspace.sequence, first_frames, planned_s,
                                    model.fps, longest - 1, workspace.sequence_generation, outputs);
    for (Index b = 0; b < B; ++b) {
      Matrix<float>& motion = motions[static_cast<std::size_t>(b)];
      for (Index k = 1; k < command_frames[static_cast<std::size_t>(b)]; ++k)
        motion.col(k) = outputs.col((k - 1) * B + b);
    }
  }
  for (Index b = 0; b < B; ++b) {
    hold_pose_from(motions[static_cast<std::size_t>(b)],
                   command_frames[static_cast<std::size_t>(b)], model.normaliser);
  }
  return motions;
}

std::vector<Matrix<float>> TextToMotion::generate_features(std::span<const Sentence> sentences,
                                                           Index frames) {
  const Index count = static_cast<Index>(sentences.size());
  const Matrix<float> first_frames = model_->start_pose.replicate(1, count);
  std::vector<double> planned = predict_durations(*model_, sentences, workspace_);
  for (double& seconds : planned)
    seconds = std::clamp(seconds, model_->min_duration_s, model_->max_duration_s);
  return model_features(*model_, sentences, first_frames, frames, planned, workspace_);
}

void check_motion_seconds(std::optional<double> seconds, const std::string& where) {
  if (seconds && !(*seconds > 0 && *seconds <= kMaxMotionSeconds)) {
    throw InputError(where, "the duration must be in (0, " + format_number(kMaxMotionSeconds) +
                                "] seconds, got " + format_number(*seconds));
  }
}

std::vector<Motion> TextToMotion::generate(std::span<const std::string> sentences,
                                           std::optional<double> seconds,
                                           std::span<const std::string> names) {
  check_motion_seconds(seconds, "seconds");
  if (sentences.empty()) throw InputError("sentence", "no sentence given");
  if (!names.empty() && names.size() != sentences.size()) {
    throw InputError("sentence names", "one per sentence");
  }
  const auto name_of = [&](std::size_t i) {
    return names.empty() ? "sentence " + std::to_string(i + 1) : names[i];
  };
  std::vector<Sentence> ids;
  ids.reserve(sentences.size());
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    ids.push_back(encode_sentence(*model_, sentences[i], name_of(i)).ids);
  }
  const Matrix<float> first_frames =
      model_->start_pose.replicate(1, static_cast<Index>(ids.size()));
  std::vector<Motion> motions;
  plans_.clear();
  if (model_->kind == ModelKind::kJl2p) {
    for (const Matrix<float>& features :
         model_features(*model_, ids, first_frames,
                        frames_for_seconds(seconds.value_or(kDefaultJl2pSeconds), model_->fps), {},
                        workspace_)) {
      motions.push_back(motion_from_model_features(*model_, features));
    }
    return motions;
  }
  // One sentence at a time: each motion is as long as its own command.
  const std::vector<double> predicted = predict_durations(*model_, ids, workspace_);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    plans_.push_back(
        plan_duration(*model_, predicted[i], seconds, name_of(i) + " \"" + sentences[i] + "\""));
    const double planned = plans_.back().planned_s;
    const Index frames = frames_for_seconds(seconds.value_or(planned), model_->fps);
    const std::vector<Matrix<float>> features = model_features(
        *model_, std::span<const Sentence>(&ids[i], 1), first_frames.col(static_cast<Index>(i)),
        frames, std::span<const double>(&planned, 1), workspace_);
    motions.push_back(motion_from_model_features(*model_, features.front()));
  }
  return motions;
}

Motion motion_from_model_features(const TrainedModel& model, const Matrix<float>& features) {
  if (features.rows() != kFeatureDim || features.cols() < 1) {
    throw InputError("generated features", "expected 68 x frames, got " +
                                               std::to_string(features.rows()) + " x " +
                                               std::to_string(features.cols()));
  }
  const FeatureMatrix normalised = features.transpose().cast<double>();
  return features_to_motion(model.normaliser.denormalise(normalised), model.fps);
}

}  // namespace jl2p::model
