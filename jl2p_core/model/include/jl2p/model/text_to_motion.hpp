// Sentences in, motions out: the whole inference path of a trained model.
//
//   text -> tokens (text::tokenize, vocabulary lookup with base-form fallback, <unk> last)
//        -> model::generate (windows chained past T) -> de-normalise -> features_to_motion
//        -> Motion (21 joints, mm, y up, frame 0 at the origin facing +Z, at the model's fps)
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "jl2p/model/command_reader.hpp"
#include "jl2p/model/generate.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/motion/motion.hpp"

namespace jl2p::model {

struct SentenceTokens {
  Sentence ids;
  std::vector<std::string> unknown_words;  // words that fell back to <unk>
};

// Tokenises one sentence for the model. InputError naming `where` for an empty sentence (no
// words) or one longer than text::kMaxWords words.
SentenceTokens encode_sentence(const TrainedModel& model, std::string_view sentence,
                               const std::string& where);

// The default length of a JL2P motion when the caller gives none (JL2P cannot predict one).
inline constexpr double kDefaultJl2pSeconds = 4.0;
// The longest motion a caller may ask for.
inline constexpr double kMaxMotionSeconds = 600.0;
// The one check of a requested motion length: InputError naming `where` ("seconds": the
// library's parameter and the ROS node's) unless nothing or in (0, kMaxMotionSeconds].
void check_motion_seconds(std::optional<double> seconds, const std::string& where);

// The frames a motion of `seconds` takes at `fps`: rounded up, at least 1; a duration of a whole
// number of frames (to within 1e-9 frames) takes exactly that many.
inline Index frames_for_seconds(double seconds, double fps) {
  return std::max<Index>(1, static_cast<Index>(std::ceil(seconds * fps - 1e-9)));
}

// Scratch space of model_features (one per thread).
struct InferenceWorkspace {
  GenerationWorkspace<float> jl2p;
  SequenceModelCache<float> sequence;  // the encoding of `encoded`
  std::vector<Sentence> encoded;       // what `sequence` holds (encoded once per batch)
  SequenceGenerationWorkspace<float> sequence_generation;
  Matrix<float> sequence_outputs;
  PlanGenerationWorkspace<float> plan_generation;
};

// What a plan model understood of a sentence, and what it will do.
struct CommandUnderstanding {
  ParsedCommand parsed;
  MotionPlan plan;      // no clause when nothing was understood
  std::string refusal;  // why the command is refused; empty: accepted
  bool refused() const { return !refusal.empty(); }
};

// Reads and plans each sentence with a plan model. A sentence is refused (refusal says why,
// naming the words not understood and listing the actions the model can do) when the parser
// finds no action in it, is less sure than the model's refusal confidence, or points at a
// number a clause cannot take (a count of 2.5, a duration of 0 or over 600 s, a count over
// kMaxPlannedCount), or asks for a clause its posture does not allow (posture_problem: "sit
// down, then walk" walks while seated; "stand up" after walking). InputError for a sentence
// text::tokenize refuses (empty, only punctuation, over kMaxCommandWords words) or a model that is
// not a plan model. `names` names the sentences in messages (empty: "sentence N").
std::vector<CommandUnderstanding> understand_commands(const TrainedModel& model,
                                                      std::span<const std::string> sentences,
                                                      std::span<const std::string> names = {});
// The plan to play for an understanding: its own, or standing (the tables' plan of one stand
// clause) when nothing was understood. `name` names the sentence in messages.
MotionPlan plan_or_stand(const CommandUnderstanding& understood, const PlanTables& tables,
                         const std::string& name);
// The most steps, jumps, hops, waves, strokes, punches, claps or nods a plan takes.
inline constexpr int kMaxPlannedCount = 100;
// "walk forward, 4 steps, slow; then wave right hand, 3 times; about 7.9 s", "point up with
// the left hand; then wipe in circles with the right hand, 4 strokes; about 9.1 s".
std::string describe_plan(const MotionPlan& plan);
// "stand, walk, jog, ...": what a plan model can be asked.
std::string known_actions_text();
// A plan model's features of a plan from `first_frame` (F, z-normalised): `frames` frames,
// F x frames.
Matrix<float> plan_features(const TrainedModel& model, const MotionPlan& plan,
                            const Eigen::Ref<const Eigen::VectorXf>& first_frame, Index frames,
                            InferenceWorkspace& workspace);
// The understandings as a JSON document (`jl2p generate --plan`, `jl2p run --plan`, the ROS
// node's plan topic): {"format": "jl2p-plan", "version": 1, "commands": [{"sentence",
// "understood" (describe_plan), "confidence", "refused", "refusal", "unknown_words",
// "substitutions": [{"word", "read_as"}], "duration_s", "clauses": [{"action", "direction",
// "speed", "side", "rotation", "angle_deg", "manner", "count", "duration_s" (stated, or null),
// "start_s", "end_s", "stated" (describe() of what the sentence said)}]}]}.
std::string plans_json(std::span<const CommandUnderstanding> understood,
                       std::span<const std::string> sentences);
// "understood: walk forward, 4 steps, normal; about 4.2 s" or "refused: ...".
std::string understanding_text(const CommandUnderstanding& understood);

// The plan with every time scaled so that it lasts `seconds`.
MotionPlan plan_scaled_to(const MotionPlan& plan, double seconds);

// How long a sequence model plans a sentence's command.
struct DurationPlan {
  double predicted_s = 0;  // the duration head's prediction
  double planned_s = 0;    // what the decoder is told: the request or the prediction, clamped
  bool clamped = false;    // planned_s was brought into the trained range
};

// The sequence model's predicted duration of each sentence's command, seconds (not clamped).
std::vector<double> predict_durations(const TrainedModel& model,
                                      std::span<const Sentence> sentences,
                                      InferenceWorkspace& workspace);

// What a trained model makes of sentences: `frames` frames per sentence (F x frames,
// z-normalised), starting from first_frames (F x sentences). JL2P decodes in windows of its T.
// The sequence model decodes frame 0 = the first frame, then the command planned over
// planned_s[b] seconds (one per sentence, > 0), and holds the last pose (standing, root at
// rest) for any frame past the plan.
std::vector<Matrix<float>> model_features(const TrainedModel& model,
                                          std::span<const Sentence> sentences,
                                          const Eigen::Ref<const Matrix<float>>& first_frames,
                                          Index frames, std::span<const double> planned_s,
                                          InferenceWorkspace& workspace);

// A sequence model's plan for one sentence: `requested_s` if given, else the prediction, clamped
// to the trained range with a warning naming `where` when outside it.
DurationPlan plan_duration(const TrainedModel& model, double predicted_s,
                           std::optional<double> requested_s, const std::string& where);

// "the command takes 4.32 s (predicted)" or "... planned over 6 s (predicted 4.32 s)".
std::string duration_plan_text(const DurationPlan& plan);
// A generated motion and, for a sequence model, how long its command was planned (nothing for
// the JL2P model, whose motions are as long as asked or 4 s, and for a plan model, whose
// motions are as long as their plans).
struct GeneratedMotion {
  Motion motion;
  std::optional<DurationPlan> duration;
};
// The motions alone, in order.
std::vector<Motion> motions_of(std::vector<GeneratedMotion> generated);
// One info line per motion with a duration plan, "sentence N: " + duration_plan_text.
void log_duration_plans(std::span<const GeneratedMotion> generated);

class TextToMotion {
 public:
  explicit TextToMotion(const TrainedModel& model) : model_(&model) {}

  // One motion per sentence from the model's start pose, `seconds` long (frames = seconds * fps
  // rounded up, at least one). Without `seconds`: a sequence model's own predicted duration of
  // each command (each motion's `duration` tells it), a JL2P model's kDefaultJl2pSeconds.
  // InputError for a bad sentence or seconds not in (0, kMaxMotionSeconds]. Messages name sentence
  // i `names[i]`
  // ("sentence 2", a file and line), "sentence i+1" where `names` is empty.
  std::vector<GeneratedMotion> generate(std::span<const std::string> sentences,
                                        std::optional<double> seconds,
                                        std::span<const std::string> names = {});
  // The z-normalised features of the same (F x frames per sentence), for tests and evaluation;
  // a sequence model plans each command over its own predicted duration.
  std::vector<Matrix<float>> generate_features(std::span<const Sentence> sentences, Index frames);
  // A plan model's reading of each sentence of the last generate(). A refused sentence is
  // still generated (its clauses, or standing when it has none), with a warning: whether to
  // move is the caller's decision.
  const std::vector<CommandUnderstanding>& understandings() const { return understandings_; }

  // A plan model in two steps, so that a caller can refuse before anything is generated:
  // understand() reads the sentences (understand_commands; understandings() holds them), then
  // generate_understood() makes their motions as generate() does. InputError from understand()
  // as from generate(), and from generate_understood() for a bad `seconds` or when nothing
  // was understood first.
  const std::vector<CommandUnderstanding>& understand(std::span<const std::string> sentences,
                                                      std::span<const std::string> names = {});
  std::vector<GeneratedMotion> generate_understood(std::optional<double> seconds);

 private:
  const TrainedModel* model_;
  InferenceWorkspace workspace_;
  std::vector<CommandUnderstanding> understandings_;
  std::vector<std::string> understood_names_;  // 'name "sentence"' of each understanding
};

// Normalised features (F x frames, as the model outputs them) -> Motion at `fps`.
Motion motion_from_model_features(const TrainedModel& model, const Matrix<float>& features);

}  // namespace jl2p::model
