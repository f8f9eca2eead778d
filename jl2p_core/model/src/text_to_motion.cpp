#include "jl2p/model/text_to_motion.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

#include "jl2p/data/clause_defaults.hpp"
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

std::vector<Motion> motions_of(std::vector<GeneratedMotion> generated) {
  std::vector<Motion> motions;
  motions.reserve(generated.size());
  for (GeneratedMotion& g : generated) motions.push_back(std::move(g.motion));
  return motions;
}

void log_duration_plans(std::span<const GeneratedMotion> generated) {
  for (std::size_t i = 0; i < generated.size(); ++i) {
    if (generated[i].duration)
      log_info("sentence ", i + 1, ": ", duration_plan_text(*generated[i].duration));
  }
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

namespace {

// ", 3 times", ", 1 stroke"; nothing without a count.
std::string count_text(int count, const char* one, const char* many) {
  if (count <= 0) return "";
  return ", " + std::to_string(count) + " " + (count == 1 ? one : many);
}

// "the right hand", "both hands".
std::string hands_text(Side side) {
  if (side == Side::kBoth) return "both hands";
  if (side == Side::kNone) return "a hand";
  return "the " + std::string(side_name(side)) + " hand";
}

// How: "from the floor", "back and forth", "overarm", ... ("" for none).
std::string manner_text(Manner manner) {
  switch (manner) {
    case Manner::kNone: break;
    case Manner::kFloor: return "from the floor";
    case Manner::kTable: return "from the table";
    case Manner::kBackAndForth: return "back and forth";
    case Manner::kCircles: return "in circles";
    case Manner::kOverarm: return "overarm";
    case Manner::kUnderarm: return "underarm";
    case Manner::kKnees: return "from the knees";
  }
  return "";
}

// The words, those not empty, with a space between.
std::string joined(std::initializer_list<std::string> words) {
  std::string text;
  for (const std::string& word : words) {
    if (!word.empty()) text += (text.empty() ? "" : " ") + word;
  }
  return text;
}

// Walking, turning, circles, jumps, hops and kicks; "" for another action.
std::string locomotion_text(const Clause& c) {
  const std::string side(side_name(c.side));
  switch (c.action) {
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun:
      return std::string(action_name(c.action)) + " " +
             std::string(c.direction == Direction::kInPlace ? "in place"
                                                            : direction_name(c.direction)) +
             count_text(c.count, "step", "steps") +
             (c.speed != Speed::kNone ? ", " + std::string(speed_name(c.speed)) : "");
    case Action::kTurn:
      return "turn " + std::string(direction_name(c.direction)) + " " + format_number(c.angle_deg) +
             " degrees";
    case Action::kCircle:
      return "walk " +
             std::string(c.angle_deg == 90    ? "a quarter circle"
                         : c.angle_deg == 180 ? "a half circle"
                                              : "a full circle") +
             " " + std::string(rotation_name(c.rotation));
    case Action::kJump:
      return std::string("jump ") + (c.direction == Direction::kForward ? "forward" : "in place") +
             count_text(c.count, "time", "times");
    case Action::kHop: return "hop on the " + side + " leg" + count_text(c.count, "time", "times");
    case Action::kKick: return "kick with the " + side + " foot";
    default: return "";
  }
}

// What the arms do: waves, raised arms, pointing, reaching, wiping, throwing, punching,
// clapping, stretching; "" for another action.
std::string arm_text(const Clause& c) {
  const std::string side(side_name(c.side));
  const std::string direction(direction_name(c.direction));
  const std::string with = "with " + hands_text(c.side);
  switch (c.action) {
    case Action::kWave:
      return (c.side == Side::kBoth ? "wave both hands" : "wave " + side + " hand") +
             count_text(c.count, "time", "times");
    case Action::kRaiseArms:
      return c.side == Side::kBoth ? "raise both arms" : "raise " + side + " arm";
    case Action::kPoint: return joined({"point", direction, with});
    case Action::kReach: return joined({"reach", direction, with});
    case Action::kWipe:
      return joined({"wipe", manner_text(c.manner), with}) +
             count_text(c.count, "stroke", "strokes");
    case Action::kThrow: return joined({"throw", manner_text(c.manner), with});
    case Action::kPunch:
      return "punch " + with + (c.side == Side::kBoth ? " in turn" : "") +
             count_text(c.count, "time", "times");
    case Action::kClap: return "clap" + count_text(c.count, "time", "times");
    case Action::kStretch:
      return c.direction == Direction::kOut ? "stretch the arms out to the sides"
                                            : "stretch the arms " + direction;
    default: return "";
  }
}

// The trunk, the legs and the head: picking up, lifting, bending, sitting, standing up,
// nodding, looking; the action's name for the others (stand, squat, kneel, bow).
std::string body_text(const Clause& c) {
  switch (c.action) {
    case Action::kPickUp: return joined({"pick up", manner_text(c.manner)});
    case Action::kLift: return joined({"lift with both hands", manner_text(c.manner)});
    case Action::kBend: return "bend forward";
    case Action::kSit: return "sit down";
    case Action::kStandUp: return joined({"stand up", manner_text(c.manner)});
    case Action::kNod: return "nod" + count_text(c.count, "time", "times");
    case Action::kLook: return "look " + std::string(direction_name(c.direction));
    default: return std::string(action_name(c.action));
  }
}

// "walk forward, 4 steps, normal", "wipe back and forth with the left hand, 3 strokes, for 4 s".
std::string clause_text(const PlannedClause& planned) {
  std::string text = locomotion_text(planned.clause);
  if (text.empty()) text = arm_text(planned.clause);
  if (text.empty()) text = body_text(planned.clause);
  if (planned.stated.duration_s > 0)
    text += ", for " + seconds_text(planned.stated.duration_s) + " s";
  return text;
}

}  // namespace

std::string describe_plan(const MotionPlan& plan) {
  std::string text;
  for (const PlannedClause& clause : plan.clauses) {
    if (!text.empty()) text += "; then ";
    text += clause_text(clause);
  }
  return text + (text.empty() ? "" : "; ") + "about " + seconds_text(plan.duration_s) + " s";
}

std::string known_actions_text() {
  std::string text;
  for (int a = 0; a < kActionCount; ++a) {
    if (!text.empty()) text += ", ";
    std::string name(action_name(static_cast<Action>(a)));
    std::replace(name.begin(), name.end(), '_', ' ');
    text += name;
  }
  return text;
}

std::vector<CommandUnderstanding> understand_commands(const TrainedModel& model,
                                                      std::span<const std::string> sentences,
                                                      std::span<const std::string> names) {
  if (model.kind != ModelKind::kPlan)
    throw InputError("model", "only a plan model reads commands into plans");
  if (!names.empty() && names.size() != sentences.size())
    throw InputError("sentence names", "one per sentence");
  const CommandReader reader(*model.parser, model.parser_weights, model.vocabulary,
                             text::Lexicon::installed());
  std::vector<CommandUnderstanding> understood;
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    const std::string name = names.empty() ? "sentence " + std::to_string(i + 1) : names[i];
    CommandUnderstanding u;
    u.parsed = reader.read(sentences[i], name);
    std::string unknown;
    for (const std::string& word : u.parsed.unknown_words)
      unknown += (unknown.empty() ? "" : ", ") + word;
    const std::string unknown_text =
        unknown.empty() ? "" : " (words not understood: " + unknown + ")";
    for (Clause& clause : u.parsed.meaning.clauses) {
      if (clause.count > kMaxPlannedCount) {
        u.parsed.problems.push_back("a count of " + std::to_string(clause.count) + " (at most " +
                                    std::to_string(kMaxPlannedCount) + ")");
      }
      if (clause.duration_s > 0 && !takes_duration(clause.action)) clause.duration_s = 0;
    }
    const auto names_action = [&model](const std::string& key) {
      return std::binary_search(model.action_keys.begin(), model.action_keys.end(), key);
    };
    const std::vector<text::ReadWord>& words = u.parsed.words;
    bool names_an_action = false;
    for (std::size_t w = 0; w < words.size() && !names_an_action; ++w) {
      names_an_action =
          names_action(words[w].key) ||
          (w + 1 < words.size() && names_action(words[w].key + " " + words[w + 1].key));
    }
    // Said when the words lack one; not a refusal by itself ("hands up" names none).
    const std::string no_action_word = names_an_action ? "" : " (no word names an action)";
    if (u.parsed.meaning.clauses.empty()) {
      u.refusal = "no action understood" + no_action_word + unknown_text +
                  "; jl2p can: " + known_actions_text();
    } else if (!u.parsed.problems.empty()) {
      std::string problems;
      for (const std::string& p : u.parsed.problems) problems += (problems.empty() ? "" : "; ") + p;
      u.refusal = "cannot do " + problems;
    } else if (const std::string posture = posture_problem(u.parsed.meaning); !posture.empty()) {
      u.refusal = "cannot do " + posture;
    } else if (u.parsed.confidence < model.refusal_confidence) {
      u.refusal = "not sure what was asked (confidence " +
                  format_number(std::round(u.parsed.confidence * 100) / 100) + ", below " +
                  format_number(std::round(model.refusal_confidence * 100) / 100) + ")" +
                  no_action_word + unknown_text + "; jl2p can: " + known_actions_text();
    }
    if (!u.parsed.meaning.clauses.empty())
      u.plan = plan_motion(u.parsed.meaning, model.plan_tables, name);
    understood.push_back(std::move(u));
  }
  return understood;
}

std::string understanding_text(const CommandUnderstanding& understood) {
  std::string text;
  for (const text::ReadWord& word : understood.parsed.words) {
    if (!word.read_as.empty()) text += "read '" + word.surface + "' as '" + word.read_as + "'; ";
  }
  if (!understood.plan.clauses.empty()) text += "understood: " + describe_plan(understood.plan);
  if (understood.refused())
    text += std::string(text.empty() ? "" : "; ") + "refused: " + understood.refusal;
  return text;
}

namespace {

// One planned clause of plans_json.
nlohmann::json clause_json(const PlannedClause& planned) {
  const Clause& c = planned.clause;
  nlohmann::json clause;
  clause["action"] = std::string(action_name(c.action));
  clause["direction"] = std::string(direction_name(c.direction));
  clause["speed"] = std::string(speed_name(c.speed));
  clause["side"] = std::string(side_name(c.side));
  clause["rotation"] = std::string(rotation_name(c.rotation));
  clause["angle_deg"] = c.angle_deg;
  clause["manner"] = std::string(manner_name(c.manner));
  clause["count"] = c.count;
  clause["duration_s"] = planned.stated.duration_s > 0 ? nlohmann::json(planned.stated.duration_s)
                                                       : nlohmann::json(nullptr);
  clause["start_s"] = planned.start_s;
  clause["end_s"] = planned.end_s;
  Meaning stated;
  stated.clauses.push_back(planned.stated);
  clause["stated"] = describe(stated);
  return clause;
}

}  // namespace

std::string plans_json(std::span<const CommandUnderstanding> understood,
                       std::span<const std::string> sentences) {
  nlohmann::json commands = nlohmann::json::array();
  for (std::size_t i = 0; i < understood.size(); ++i) {
    const CommandUnderstanding& u = understood[i];
    nlohmann::json command;
    command["sentence"] = i < sentences.size() ? sentences[i] : "";
    command["understood"] = u.plan.clauses.empty() ? "" : describe_plan(u.plan);
    command["confidence"] = u.parsed.confidence;
    command["refused"] = u.refused();
    command["refusal"] = u.refusal;
    command["unknown_words"] = u.parsed.unknown_words;
    nlohmann::json substitutions = nlohmann::json::array();
    for (const text::ReadWord& word : u.parsed.words) {
      if (!word.read_as.empty())
        substitutions.push_back({{"word", word.surface}, {"read_as", word.read_as}});
    }
    command["substitutions"] = std::move(substitutions);
    command["duration_s"] = u.plan.duration_s;
    nlohmann::json clauses = nlohmann::json::array();
    for (const PlannedClause& planned : u.plan.clauses) clauses.push_back(clause_json(planned));
    command["clauses"] = std::move(clauses);
    commands.push_back(std::move(command));
  }
  return nlohmann::json{{"format", "jl2p-plan"}, {"version", 1}, {"commands", commands}}.dump(2) +
         "\n";
}

MotionPlan plan_scaled_to(const MotionPlan& plan, double seconds) {
  MotionPlan scaled = plan;
  const double factor = plan.duration_s > 0 ? seconds / plan.duration_s : 1.0;
  for (PlannedClause& clause : scaled.clauses) {
    clause.start_s *= factor;
    clause.end_s *= factor;
  }
  scaled.duration_s = seconds;
  return scaled;
}

Matrix<float> plan_features(const TrainedModel& model, const MotionPlan& plan,
                            const Eigen::Ref<const Eigen::VectorXf>& first_frame, Index frames,
                            InferenceWorkspace& workspace) {
  if (model.kind != ModelKind::kPlan) throw InputError("model", "not a plan model");
  Matrix<float> features(kFeatureDim, frames);
  features.col(0) = first_frame;
  if (frames < 2) return features;
  const Matrix<float> conditions = plan_conditions(plan, model.fps, frames);
  Matrix<float>& outputs = workspace.sequence_outputs;
  model.plan->generate<float>(model.weights, first_frame, conditions.rightCols(frames - 1),
                              frames - 1, workspace.plan_generation, outputs);
  features.rightCols(frames - 1) = outputs;
  return features;
}

namespace {

void check_sentences_and_names(std::span<const std::string> sentences,
                               std::span<const std::string> names) {
  if (sentences.empty()) throw InputError("sentence", "no sentence given");
  if (!names.empty() && names.size() != sentences.size()) {
    throw InputError("sentence names", "one per sentence");
  }
}

}  // namespace

MotionPlan plan_or_stand(const CommandUnderstanding& understood, const PlanTables& tables,
                         const std::string& name) {
  if (!understood.plan.clauses.empty()) return understood.plan;
  Meaning stand;
  stand.clauses.push_back(Clause{});
  return plan_motion(stand, tables, name);
}

const std::vector<CommandUnderstanding>& TextToMotion::understand(
    std::span<const std::string> sentences, std::span<const std::string> names) {
  check_sentences_and_names(sentences, names);
  understandings_.clear();
  understood_names_.clear();
  understandings_ = understand_commands(*model_, sentences, names);
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    understood_names_.push_back((names.empty() ? "sentence " + std::to_string(i + 1) : names[i]) +
                                " \"" + sentences[i] + "\"");
  }
  return understandings_;
}

std::vector<GeneratedMotion> TextToMotion::generate_understood(std::optional<double> seconds) {
  check_motion_seconds(seconds, "seconds");
  if (understandings_.empty()) throw InputError("sentence", "no sentence understood first");
  std::vector<GeneratedMotion> motions;
  for (std::size_t i = 0; i < understandings_.size(); ++i) {
    const CommandUnderstanding& u = understandings_[i];
    const std::string& name = understood_names_[i];
    if (u.refused()) {
      log_warn(name, ": ", understanding_text(u));
    } else {
      log_info(name, ": ", understanding_text(u));
    }
    MotionPlan plan = plan_or_stand(u, model_->plan_tables, name);
    if (seconds) {
      log_info(name, ": planned over ", seconds_text(*seconds), " s (the plan takes about ",
               seconds_text(plan.duration_s), " s)");
      plan = plan_scaled_to(plan, *seconds);
    }
    const Index frames = frames_for_seconds(plan.duration_s, model_->fps);
    motions.push_back(
        {motion_from_model_features(
             *model_, plan_features(*model_, plan, model_->start_pose_for(u.parsed.meaning), frames,
                                    workspace_)),
         std::nullopt});
  }
  return motions;
}

std::vector<GeneratedMotion> TextToMotion::generate(std::span<const std::string> sentences,
                                                    std::optional<double> seconds,
                                                    std::span<const std::string> names) {
  check_motion_seconds(seconds, "seconds");
  check_sentences_and_names(sentences, names);
  understandings_.clear();
  if (model_->kind == ModelKind::kPlan) {
    understand(sentences, names);
    return generate_understood(seconds);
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
  std::vector<GeneratedMotion> motions;
  if (model_->kind == ModelKind::kJl2p) {
    for (const Matrix<float>& features :
         model_features(*model_, ids, first_frames,
                        frames_for_seconds(seconds.value_or(kDefaultJl2pSeconds), model_->fps), {},
                        workspace_)) {
      motions.push_back({motion_from_model_features(*model_, features), std::nullopt});
    }
    return motions;
  }
  // One sentence at a time: each motion is as long as its own command.
  const std::vector<double> predicted = predict_durations(*model_, ids, workspace_);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const DurationPlan duration =
        plan_duration(*model_, predicted[i], seconds, name_of(i) + " \"" + sentences[i] + "\"");
    const double planned = duration.planned_s;
    const Index frames = frames_for_seconds(seconds.value_or(planned), model_->fps);
    const std::vector<Matrix<float>> features = model_features(
        *model_, std::span<const Sentence>(&ids[i], 1), first_frames.col(static_cast<Index>(i)),
        frames, std::span<const double>(&planned, 1), workspace_);
    motions.push_back({motion_from_model_features(*model_, features.front()), duration});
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
