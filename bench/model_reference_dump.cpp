// jl2p_model_reference_dump MODEL OUT.bin [--batch N --steps T --seed S]
//                           [--make-model [--kind jl2p|sequence|plan] ...]
//
// Computes, with jl2p's hand-written layers, everything bench/torch_reference.py compares with
// the same network in PyTorch, for a deterministic batch (random token ids, random z-normalised
// poses) and one training step's gradient (before clipping and Adam) of every tensor.
//   JL2P model: z from the sentence encoder pe and from the pose encoder qe, the decoder
//     outputs and the summed Smooth L1 loss of both paths (model::batch_loss).
//   Sequence model: z, the duration head u, the decoder outputs and the loss of
//     model::sequence_batch_loss (summed Smooth L1 of frames 1..T plus kSequenceDurationWeight
//     * (u - ln(D / 5 s))^2 per sample).
//   Plan model: its two networks on batches of their own. The command parser
//     (model::CommandParser::loss and ::predict) on key-id sentences with number tokens and
//     clause targets; the plan decoder on random plans' conditions and poses
//     (model::plan_batch_loss, the batch laid out as the trainer's fill_plan_batch does).
// Everything is computed twice: in double (weights = the file's float32 values widened, one
// thread) and in float (model::ParallelGradients on 2 threads, what `jl2p train` runs; the
// parser: its batch cut into 2 slices on 2 threads and summed in slice order, as parser
// training's ParallelParserGradients does).
// With --make-model, MODEL is first written with fresh weights (initial_parameters of --kind),
// a vocabulary of placeholder words and an identity normaliser: a tiny model for the ctest.
//
// OUT.bin: BinaryWriter container (util/binary_file.hpp), magic "JL2PTREF", version 1. Payload:
//   u64 record count, then per record: string name, u64 rows, u64 cols, f64 array (u64 count =
//   rows*cols, then the values COLUMN-major). Records, in this order:
//     "batch.size" 1x1 B, "batch.steps" 1x1 T, "batch.seed" 1x1,
//     "batch.sentence.<b>" 1 x words (token ids, b = 0..B-1; the plan model: the parser's key
//        ids, 1..V-1),
//     "batch.poses" 68 x frames*B (time-major: column t*B + b = frame t of sample b; frames = T
//        for JL2P, T + 1 for the sequence and plan models; the values are float32-representable,
//        so both precisions see the same inputs),
//     sequence model only: "batch.durations" 1 x B (seconds, float32-representable: sample 0
//        ends inside the decoded frames, so the time features past a motion's end are
//        exercised), "batch.fps" 1x1 (the model's), "batch.duration_weight" 1x1,
//     plan model only: "batch.values.<b>" 1 x words (each word's number value, NaN for a word
//        that is no number), "batch.classes" 7 x K*B (kParserHeads rows; K = 3 slots, column
//        k*B + b: the class of each head, action direction speed side rotation angle manner,
//        -1 = not trained; action 28 = no clause), "batch.right.<b>" (1 + words) x 2K (column
//        p*K + k, pointer p = 0 count, 1 duration: 1 where the answer is right, row 0 = none,
//        row 1 + w = word w; all zeros in a slot with no clause: not trained),
//        "batch.conditions" 141 x (T+1)*B (kPlanConditions rows: the conditions of frames
//        0..T of random plans, any class of every factor, time-major like the poses: decoding
//        step t reads frame t+1's; sample b's motion is "batch.frames"(b) frames long and past
//        its end the conditions and poses are its last frame's, sample 0 ending inside the
//        decoded frames), "batch.frames" 1 x B, "batch.fps" 1x1,
//     then for precision P in {double, float} and path Q (JL2P: sentence, pose; the sequence
//     model: sequence; the plan model: parser, decoder):
//     "P.Q.z" H x B, sequence only "P.Q.duration" 1 x B (u), "P.Q.outputs" 68 x T*B (the
//     decoded frames, time-major like the poses: JL2P's y_1..y_T are compared with frames
//     0..T-1, the sequence and plan models' with frames 1..T), "P.Q.loss" 1x1 (summed), and per
//     weight tensor of the model, in layout order, "P.Q.grad.<tensor name>" with the tensor's
//     jl2p shape (rows x cols; an embedding is dim x vocabulary, i.e. the transpose of
//     PyTorch's weight). A frozen tensor's gradient is all zeros.
//     The plan model's parser path has no z nor outputs but "P.parser.sentence" 2H x B (s =
//     [f_last; b_first]), "P.parser.attention.<b>" words x K, "P.parser.logits" 60 x K*B (the
//     seven heads' logits stacked, column k*B + b), "P.parser.probabilities" 60 x K*B (each
//     head's softmax, from predict), "P.parser.pointer.<b>" (1 + words) x 2K (the pointers'
//     probabilities from predict, laid out like batch.right; 0 for a word that is no number),
//     then "P.parser.loss" and the parser's tensors' gradients; its decoder path has no z but
//     "P.decoder.generated" after the outputs: the same frames from PlanDecoder::generate (the
//     inference path). The two networks' tensors are disjoint ("parser.*", "plan.*"): each
//     path holds its own.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "jl2p/model/model_file.hpp"
#include "jl2p/training/training_step.hpp"
#include "jl2p/util/binary_file.hpp"
#include "jl2p/util/error.hpp"

namespace {

using jl2p::InputError;
using jl2p::model::CommandParser;
using jl2p::model::EncoderPath;
using jl2p::model::Jl2pModel;
using jl2p::model::ModelKind;
using jl2p::model::ModelWorkspace;
using jl2p::model::ParallelGradients;
using jl2p::model::ParserInput;
using jl2p::model::ParserOutput;
using jl2p::model::ParserTarget;
using jl2p::model::ParserWorkspace;
using jl2p::model::PlanDecoder;
using jl2p::model::Sentence;
using jl2p::model::SequenceModel;
using jl2p::model::TrainedModel;
using jl2p::model::TrainingBatch;
using jl2p::nn::Index;
using jl2p::nn::LossKind;
using jl2p::nn::Matrix;
using jl2p::nn::ParameterBuffer;
using jl2p::nn::ParameterLayout;

constexpr std::string_view kDumpMagic = "JL2PTREF";
constexpr std::uint32_t kDumpVersion = 1;
constexpr Index kMaxSentenceWords = 12;
constexpr int kFloatThreads = 2;
// The sequence model's loss: weight of the duration term, so that its B terms are not lost
// beside the pose loss's F * T * B.
constexpr double kSequenceDurationWeight = 100;
// Durations of samples 1..B-1, uniform in this range (seconds).
constexpr double kShortestDuration_s = 1;
constexpr double kLongestDuration_s = 8;
// --make-model --kind sequence: the trained-duration range written to the file (seconds).
constexpr double kFreshMinDuration_s = 1;
constexpr double kFreshMaxDuration_s = 10;
// --make-model --kind plan: the refusal confidence and the action keys written to the file.
constexpr double kFreshRefusalConfidence = 0.5;
// The parser's batch: a word is a number token with this probability, of value 1..kLargestNumber
// (small, so that several tokens often hold the stated value); a clause states a count (and a
// duration) with kStatedShare when its sentence has a number.
constexpr double kNumberShare = 0.35;
constexpr int kLargestNumber = 2;
constexpr double kStatedShare = 0.6;
// The decoder's batch: random plans on a timeline of units of T / 6 frames (so that T frames
// hold idles, clauses and boundaries at any T): idles of 0.5 before, 0.3 between and 0.5 after,
// clauses of 1..2 units; sample b has 1 + b % 3 clauses (sample 0's motion ends inside the
// decoded frames), counts 0..kLargestPlanCount.
constexpr double kUnitsPerWindow = 6;
constexpr double kIdleBeforeUnits = 0.5;
constexpr double kIdleBetweenUnits = 0.3;
constexpr double kIdleAfterUnits = 0.5;
constexpr double kShortestClauseUnits = 1;
constexpr double kLongestClauseUnits = 2;
constexpr int kLargestPlanCount = 5;

struct Options {
  std::filesystem::path model;
  std::filesystem::path out;
  Index batch = 6;
  Index steps = 8;
  std::uint64_t seed = 1;
  bool force = false;
  // --make-model: kind and sizes of the fresh model written to `model`.
  bool make_model = false;
  std::string kind = "jl2p";
  Index vocabulary = 40;
  Index embedding = 12;
  Index hidden = 16;
  int layers = 2;
  Index parser_hidden = 10;  // plan: each direction's LSTM
  Index slot = 14;           // plan: g_k

  jl2p::Overwrite overwrite() const {
    return force ? jl2p::Overwrite::kReplace : jl2p::Overwrite::kRefuse;
  }
};

// Named matrices, kept in insertion order and written as the OUT.bin payload.
class Records {
 public:
  template <typename Derived>
  void add(std::string name, const Eigen::MatrixBase<Derived>& values) {
    records_.emplace_back(std::move(name), values.template cast<double>());
  }
  void add_scalar(std::string name, double value) {
    add(std::move(name), Matrix<double>::Constant(1, 1, value));
  }
  void write(const std::filesystem::path& path, jl2p::Overwrite overwrite) const {
    jl2p::BinaryWriter writer;
    writer.put<std::uint64_t>(records_.size());
    for (const auto& [name, m] : records_) {
      writer.put_string(name);
      writer.put<std::uint64_t>(static_cast<std::uint64_t>(m.rows()));
      writer.put<std::uint64_t>(static_cast<std::uint64_t>(m.cols()));
      writer.put_array<double>(
          std::span<const double>(m.data(), static_cast<std::size_t>(m.size())));
    }
    writer.write_file(path, kDumpMagic, kDumpVersion, overwrite);
  }

 private:
  std::vector<std::pair<std::string, Matrix<double>>> records_;
};

// A model of --kind with PyTorch-default random weights, placeholder words "w2".."w<V-1>", the
// identity normaliser (mean 0, variance 1) and start pose 0. The plan model: these words are the
// parser's keys (--embedding its key vectors, --parser-hidden and --slot its sizes, --hidden the
// decoder's), "w2" and "w3" name an action, the plan tables are the defaults.
void write_fresh_model(const Options& options) {
  jl2p::model::Jl2pConfig config;
  config.vocabulary_size = options.vocabulary;
  config.embedding_dim = options.embedding;
  config.hidden_size = options.hidden;
  config.sentence_layers = options.layers;
  if (options.vocabulary < 3)
    throw InputError("--vocabulary", "must be at least 3 (<pad>, <unk>, a word)");
  TrainedModel model;
  model.kind = jl2p::model::parse_model_kind(options.kind).value();  // checked by the parser
  if (model.kind == ModelKind::kPlan) {
    config.sentence_layers = 1;  // as the trainer writes it
    model.plan_config = config;
    model.plan = std::make_shared<const PlanDecoder>(jl2p::model::PlanDecoderConfig{
        .hidden_size = config.hidden_size, .feature_dim = config.feature_dim});
    model.weights = model.plan->initial_parameters<float>(options.seed);
    model.parser = std::make_shared<const CommandParser>(
        jl2p::model::CommandParserConfig{.vocabulary_size = options.vocabulary,
                                         .embedding_dim = options.embedding,
                                         .hidden_size = options.parser_hidden,
                                         .slot_size = options.slot});
    model.parser_weights = model.parser->initial_parameters<float>(options.seed + 1);
    model.refusal_confidence = kFreshRefusalConfidence;
    model.action_keys = {"w2", "w3"};
  } else if (model.kind == ModelKind::kSequence) {
    model.sequence = std::make_shared<const SequenceModel>(config);
    model.weights = model.sequence->initial_parameters<float>(options.seed);
    model.min_duration_s = kFreshMinDuration_s;
    model.max_duration_s = kFreshMaxDuration_s;
  } else {
    model.network = std::make_shared<const Jl2pModel>(config);
    model.weights = model.network->initial_parameters<float>(options.seed);
  }
  std::vector<std::string> words = {std::string(jl2p::text::Vocabulary::kPadWord),
                                    std::string(jl2p::text::Vocabulary::kUnkWord)};
  for (Index k = 2; k < options.vocabulary; ++k) words.push_back("w" + std::to_string(k));
  model.vocabulary = jl2p::text::Vocabulary::from_words(std::move(words), "--vocabulary");
  model.window = options.steps;
  model.start_pose = Eigen::VectorXf::Zero(config.feature_dim);
  model.training_json = R"({"made_by": "jl2p_model_reference_dump --make-model"})";
  model.save(options.model, options.overwrite());
}

double rounded_to_float(double value) {
  return static_cast<double>(static_cast<float>(value));
}

// Sentences of 1..kMaxSentenceWords words (token ids 1..V-1: never <pad>) and standard-normal
// poses rounded to float32, from one seeded generator; for the sequence model T + 1 frames per
// sample, then the durations: sample 0 lasts a third of the decoded frames (its end between two
// frames, so the features past the end, progress clamped at 1 and 2, are exercised), the others
// uniform in [kShortestDuration_s, kLongestDuration_s]; all rounded to float32.
TrainingBatch<double> make_batch(const Options& options, const TrainedModel& trained) {
  const bool sequence = trained.kind == ModelKind::kSequence;
  const Index vocabulary = trained.config().vocabulary_size;
  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<Index> length(1, kMaxSentenceWords);
  std::uniform_int_distribution<std::int32_t> word(1, static_cast<std::int32_t>(vocabulary - 1));
  std::normal_distribution<double> normal(0.0, 1.0);
  TrainingBatch<double> batch;
  batch.steps = options.steps;
  for (Index b = 0; b < options.batch; ++b) {
    Sentence sentence(static_cast<std::size_t>(length(rng)));
    for (auto& w : sentence) w = word(rng);
    batch.sentences.push_back(std::move(sentence));
  }
  // JL2P compares all T frames; the sequence model is given frame 0 and decodes frames 1..T.
  const Index frames = sequence ? options.steps + 1 : options.steps;
  batch.poses.resize(trained.config().feature_dim, frames * options.batch);
  for (Index i = 0; i < batch.poses.size(); ++i) {
    batch.poses.data()[i] = rounded_to_float(normal(rng));
  }
  if (sequence) {
    batch.fps = trained.fps;
    std::uniform_real_distribution<double> duration_s(kShortestDuration_s, kLongestDuration_s);
    const double first_duration_frames = (static_cast<double>(options.steps) + 0.5) / 3;
    batch.durations_s.push_back(rounded_to_float(first_duration_frames / batch.fps));
    for (Index b = 1; b < options.batch; ++b) {
      batch.durations_s.push_back(rounded_to_float(duration_s(rng)));
    }
  }
  return batch;
}

TrainingBatch<float> float_batch(const TrainingBatch<double>& batch) {
  TrainingBatch<float> result;
  result.sentences = batch.sentences;
  result.poses = batch.poses.cast<float>();
  result.steps = batch.steps;
  result.durations_s = batch.durations_s;
  result.fps = batch.fps;
  result.conditions = batch.conditions.cast<float>();
  return result;
}

template <typename Scalar>
void add_gradient_records(Records& records, const std::string& prefix,
                          const ParameterLayout& layout, const ParameterBuffer<Scalar>& grads) {
  for (const jl2p::nn::ParameterEntry& e : layout.entries()) {
    records.add(prefix + ".grad." + e.name,
                Eigen::Map<const Matrix<Scalar>>(grads.data() + e.offset, e.rows, e.cols));
  }
}

template <typename Scalar>
void add_jl2p_records(Records& records, const std::string& prefix, const Jl2pModel& model,
                      const ModelWorkspace<Scalar>& workspace, Scalar loss,
                      const ParameterBuffer<Scalar>& grads) {
  const Index B = workspace.decoder.batch;
  // The decoder's initial state h_0 is z (block 0 of its state history).
  records.add(prefix + ".z", workspace.decoder.h.leftCols(B));
  records.add(prefix + ".outputs", workspace.decoder.outputs);
  records.add_scalar(prefix + ".loss", static_cast<double>(loss));
  add_gradient_records(records, prefix, *model.layout(), grads);
}

template <typename Scalar>
void add_sequence_records(Records& records, const std::string& prefix, const SequenceModel& model,
                          const ModelWorkspace<Scalar>& workspace, Scalar loss,
                          const ParameterBuffer<Scalar>& grads) {
  records.add(prefix + ".z", workspace.sequence.z);
  records.add(prefix + ".duration", workspace.sequence.duration);
  records.add(prefix + ".outputs", workspace.sequence.decoder.outputs);
  records.add_scalar(prefix + ".loss", static_cast<double>(loss));
  add_gradient_records(records, prefix, *model.layout(), grads);
}

// Both paths of JL2P; the float z and outputs come from a single-thread pass over the whole
// batch (the threaded pass keeps them in per-slice workspaces).
void dump_jl2p(Records& records, const TrainedModel& trained, const TrainingBatch<double>& batch) {
  const Jl2pModel& model = *trained.network;
  const std::vector<std::pair<EncoderPath, std::string>> paths = {
      {EncoderPath::kSentence, "sentence"}, {EncoderPath::kPose, "pose"}};

  const ParameterBuffer<double> params_double = trained.weights.cast<double>();
  ParameterBuffer<double> grads_double(model.layout());
  for (const auto& [path, name] : paths) {
    ModelWorkspace<double> workspace;
    const double loss = jl2p::model::batch_loss<double>(
        model, params_double, batch, path, LossKind::kSmoothL1, workspace, &grads_double);
    add_jl2p_records(records, "double." + name, model, workspace, loss, grads_double);
  }

  const TrainingBatch<float> batch_float = float_batch(batch);
  ParallelGradients<float> gradients(model, kFloatThreads);
  ParameterBuffer<float> grads_float(model.layout());
  for (const auto& [path, name] : paths) {
    const float loss =
        gradients.compute(trained.weights, batch_float, path, LossKind::kSmoothL1, grads_float);
    ModelWorkspace<float> workspace;
    jl2p::model::batch_loss<float>(model, trained.weights, batch_float, path, LossKind::kSmoothL1,
                                   workspace, nullptr);
    add_jl2p_records(records, "float." + name, model, workspace, loss, grads_float);
  }
}

// The sequence model's one path, the same way as dump_jl2p.
void dump_sequence(Records& records, const TrainedModel& trained,
                   const TrainingBatch<double>& batch) {
  const SequenceModel& model = *trained.sequence;
  records.add("batch.durations",
              Eigen::Map<const Matrix<double>>(batch.durations_s.data(), 1, batch.batch_size()));
  records.add_scalar("batch.fps", batch.fps);
  records.add_scalar("batch.duration_weight", kSequenceDurationWeight);

  const ParameterBuffer<double> params_double = trained.weights.cast<double>();
  ParameterBuffer<double> grads_double(model.layout());
  ModelWorkspace<double> workspace_double;
  const double loss_double = jl2p::model::sequence_batch_loss<double>(
      model, params_double, batch, LossKind::kSmoothL1, kSequenceDurationWeight, workspace_double,
      &grads_double);
  add_sequence_records(records, "double.sequence", model, workspace_double, loss_double,
                       grads_double);

  const TrainingBatch<float> batch_float = float_batch(batch);
  ParallelGradients<float> gradients(model, kSequenceDurationWeight, kFloatThreads);
  ParameterBuffer<float> grads_float(model.layout());
  const float loss_float = gradients.compute(trained.weights, batch_float, EncoderPath::kSentence,
                                             LossKind::kSmoothL1, grads_float);
  ModelWorkspace<float> workspace_float;
  jl2p::model::sequence_batch_loss<float>(model, trained.weights, batch_float, LossKind::kSmoothL1,
                                          kSequenceDurationWeight, workspace_float, nullptr);
  add_sequence_records(records, "float.sequence", model, workspace_float, loss_float, grads_float);
}

// The plan model's parser batch: B sentences of 1..kMaxSentenceWords key ids (1..V-1: never
// <pad>) with number tokens, and targets as model::parser_target makes them: sample b has
// b % 4 clauses (0: a sentence that asks for nothing), each with a class per head; a stated
// count or duration points at every token that holds its value.
struct ParserBatch {
  std::vector<ParserInput> inputs;
  std::vector<ParserTarget> targets;
};

ParserBatch make_parser_batch(const Options& options, const CommandParser& parser,
                              std::mt19937_64& rng) {
  constexpr Index K = jl2p::model::kParserSlots;
  std::uniform_int_distribution<Index> length(1, kMaxSentenceWords);
  std::uniform_int_distribution<std::int32_t> key(
      1, static_cast<std::int32_t>(parser.config().vocabulary_size - 1));
  std::uniform_int_distribution<int> number_value(1, kLargestNumber);
  std::bernoulli_distribution is_number(kNumberShare), stated(kStatedShare);
  ParserBatch batch;
  for (Index b = 0; b < options.batch; ++b) {
    ParserInput input;
    std::vector<int> numbers;  // word positions of the number tokens
    const Index n = length(rng);
    for (Index t = 0; t < n; ++t) {
      input.ids.push_back(key(rng));
      const bool number = is_number(rng);
      input.values.push_back(number ? number_value(rng) : std::numeric_limits<double>::quiet_NaN());
      if (number) numbers.push_back(static_cast<int>(t));
    }
    ParserTarget target;
    for (Index k = 0; k < b % (K + 1); ++k) {
      jl2p::model::SlotTarget& slot = target[static_cast<std::size_t>(k)];
      for (std::size_t head = 0; head < slot.classes.size(); ++head) {
        const int classes = static_cast<int>(jl2p::model::kHeadClasses[head]);
        // The action head: one of the kActionCount actions, never "no clause".
        slot.classes[head] =
            std::uniform_int_distribution<int>(0, head == 0 ? classes - 2 : classes - 1)(rng);
      }
      for (auto& positions : slot.positions) {
        if (numbers.empty() || !stated(rng)) continue;
        const std::size_t pick =
            std::uniform_int_distribution<std::size_t>(0, numbers.size() - 1)(rng);
        const double value = input.values[static_cast<std::size_t>(numbers[pick])];
        for (const int t : numbers) {
          if (input.values[static_cast<std::size_t>(t)] == value) positions.push_back(t);
        }
      }
    }
    batch.inputs.push_back(std::move(input));
    batch.targets.push_back(std::move(target));
  }
  return batch;
}

// The parser batch's numbers and targets ("batch.values.<b>", "batch.classes",
// "batch.right.<b>"; its sentences are written beside the other kinds').
void add_parser_batch_records(Records& records, const ParserBatch& batch) {
  constexpr Index K = jl2p::model::kParserSlots;
  const Index B = static_cast<Index>(batch.inputs.size());
  for (Index b = 0; b < B; ++b) {
    const ParserInput& input = batch.inputs[static_cast<std::size_t>(b)];
    records.add("batch.values." + std::to_string(b),
                Eigen::Map<const Matrix<double>>(input.values.data(), 1,
                                                 static_cast<Index>(input.values.size())));
  }
  constexpr Index kHeads = static_cast<Index>(jl2p::model::kParserHeads);
  Matrix<double> classes(kHeads, K * B);
  for (Index b = 0; b < B; ++b) {
    const ParserTarget& target = batch.targets[static_cast<std::size_t>(b)];
    for (Index k = 0; k < K; ++k) {
      for (Index head = 0; head < kHeads; ++head) {
        classes(head, k * B + b) =
            target[static_cast<std::size_t>(k)].classes[static_cast<std::size_t>(head)];
      }
    }
  }
  records.add("batch.classes", classes);
  for (Index b = 0; b < B; ++b) {
    const ParserTarget& target = batch.targets[static_cast<std::size_t>(b)];
    const Index n = static_cast<Index>(batch.inputs[static_cast<std::size_t>(b)].ids.size());
    Matrix<double> right = Matrix<double>::Zero(1 + n, 2 * K);
    for (Index k = 0; k < K; ++k) {
      const jl2p::model::SlotTarget& slot = target[static_cast<std::size_t>(k)];
      if (slot.classes[0] == jl2p::model::kNoClause) continue;
      for (Index p = 0; p < 2; ++p) {
        const auto& positions = slot.positions[static_cast<std::size_t>(p)];
        if (positions.empty()) right(0, p * K + k) = 1;
        for (const int t : positions) right(1 + t, p * K + k) = 1;
      }
    }
    records.add("batch.right." + std::to_string(b), right);
  }
}

// A random plan (see kUnitsPerWindow): a uniform class of every clause factor
// (clause_factors.hpp), on `unit_s` seconds.
jl2p::model::MotionPlan random_plan(std::size_t clauses, double unit_s, std::mt19937_64& rng) {
  const auto uniform = [&rng](int last) {
    return std::uniform_int_distribution<int>(0, last)(rng);
  };
  std::uniform_real_distribution<double> span(kShortestClauseUnits, kLongestClauseUnits);
  jl2p::model::MotionPlan plan;
  double t = kIdleBeforeUnits;
  for (std::size_t c = 0; c < clauses; ++c) {
    jl2p::model::PlannedClause planned;
    jl2p::Clause& clause = planned.clause;
    for (std::size_t f = 0; f < jl2p::model::kClauseFactorCount; ++f) {
      jl2p::model::set_factor_class(clause, static_cast<jl2p::model::ClauseFactor>(f),
                                    uniform(jl2p::model::kFactorClasses[f] - 1));
    }
    clause.count = uniform(kLargestPlanCount);
    planned.stated = clause;
    planned.start_s = t * unit_s;
    t += span(rng);
    planned.end_s = t * unit_s;
    t += kIdleBetweenUnits;
    plan.clauses.push_back(planned);
  }
  plan.duration_s = (t - kIdleBetweenUnits + kIdleAfterUnits) * unit_s;
  return plan;
}

// The decoder's batch as the trainer's fill_plan_batch lays it out: T + 1 frames of standard-
// normal poses (rounded to float32) per sample, held at the motion's last frame past its end,
// and the conditions of frames 1..T (past the end, the last frame's). `all_conditions` gets
// those of frames 0..T, in the layout of the poses.
TrainingBatch<double> make_decoder_batch(const Options& options, const TrainedModel& trained,
                                         std::mt19937_64& rng, Matrix<double>& all_conditions,
                                         std::vector<double>& frames) {
  const Index B = options.batch;
  const Index T = options.steps;
  const Index F = trained.config().feature_dim;
  const double unit_s = static_cast<double>(T) / kUnitsPerWindow / trained.fps;
  std::normal_distribution<double> normal(0.0, 1.0);
  TrainingBatch<double> batch;
  batch.steps = T;
  batch.fps = trained.fps;
  batch.sentences.assign(static_cast<std::size_t>(B), Sentence());  // one (empty) per sample
  batch.poses.resize(F, (T + 1) * B);
  all_conditions.resize(jl2p::model::kPlanConditions, (T + 1) * B);
  frames.clear();
  for (Index b = 0; b < B; ++b) {
    const jl2p::model::MotionPlan plan =
        random_plan(1 + static_cast<std::size_t>(b % 3), unit_s, rng);
    const Index length =
        std::max<Index>(2, 1 + static_cast<Index>(std::floor(plan.duration_s * trained.fps)));
    frames.push_back(static_cast<double>(length));
    const Matrix<float> u = jl2p::model::plan_conditions(plan, trained.fps, length);
    Eigen::VectorXd pose(F);
    for (Index t = 0; t <= T; ++t) {
      if (t < length) {
        for (Index i = 0; i < F; ++i) pose(i) = rounded_to_float(normal(rng));
      }
      batch.poses.col(t * B + b) = pose;
      all_conditions.col(t * B + b) = u.col(std::min<Index>(t, length - 1)).cast<double>();
    }
  }
  batch.conditions = all_conditions.rightCols(T * B);
  return batch;
}

// The parser's loss and gradient over `threads` slices of the batch on as many threads, summed
// in slice order (loss in double): what parser_training.cpp's ParallelParserGradients computes
// (with run_slices of jl2p_core/training/src/slice_threads.hpp; both private to jl2p_core).
double sliced_parser_loss(const CommandParser& parser, const ParameterBuffer<float>& params,
                          const ParserBatch& batch, int threads, ParameterBuffer<float>& grads) {
  const std::size_t B = batch.inputs.size();
  const std::size_t slices = std::min(static_cast<std::size_t>(threads), B);
  struct Slice {
    ParserWorkspace<float> workspace;
    ParameterBuffer<float> grads;
    double loss = 0;
    std::exception_ptr error;
  };
  std::vector<Slice> parts(slices);
  const auto work = [&](std::size_t k) {
    Slice& part = parts[k];
    try {
      part.grads = ParameterBuffer<float>(parser.layout());
      const std::size_t begin = B * k / slices;
      const std::size_t count = B * (k + 1) / slices - begin;
      part.loss = parser.loss<float>(params, std::span(batch.inputs).subspan(begin, count),
                                     std::span(batch.targets).subspan(begin, count), part.workspace,
                                     &part.grads);
    } catch (...) {
      part.error = std::current_exception();
    }
  };
  {
    std::vector<std::jthread> pool;
    for (std::size_t k = 1; k < slices; ++k) pool.emplace_back(work, k);
    work(0);
  }
  for (const Slice& part : parts) {
    if (part.error) std::rethrow_exception(part.error);
  }
  grads.flat() = parts[0].grads.flat();
  double loss = parts[0].loss;
  for (std::size_t k = 1; k < slices; ++k) {
    grads.flat() += parts[k].grads.flat();
    loss += parts[k].loss;
  }
  return loss;
}

// The parser's values from a single-thread pass over the whole batch (predict), its loss and
// gradients as given.
template <typename Scalar>
void add_parser_records(Records& records, const std::string& prefix, const CommandParser& parser,
                        const ParameterBuffer<Scalar>& params, const ParserBatch& batch,
                        double loss, const ParameterBuffer<Scalar>& grads) {
  constexpr Index K = jl2p::model::kParserSlots;
  const Index B = static_cast<Index>(batch.inputs.size());
  ParserWorkspace<Scalar> workspace;
  const std::vector<ParserOutput> outputs = parser.predict<Scalar>(params, batch.inputs, workspace);
  records.add(prefix + ".sentence", workspace.sentence);
  for (Index b = 0; b < B; ++b) {
    records.add(prefix + ".attention." + std::to_string(b),
                workspace.attention[static_cast<std::size_t>(b)]);
  }
  records.add(prefix + ".logits", workspace.logits);
  Matrix<double> probabilities(jl2p::model::kHeadLogits, K * B);
  for (Index b = 0; b < B; ++b) {
    for (Index k = 0; k < K; ++k) {
      const jl2p::model::SlotOutput& slot =
          outputs[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)];
      Index row = 0;
      for (const std::vector<double>& head : slot.probabilities) {
        for (const double p : head) probabilities(row++, k * B + b) = p;
      }
    }
  }
  records.add(prefix + ".probabilities", probabilities);
  for (Index b = 0; b < B; ++b) {
    const Index n = static_cast<Index>(batch.inputs[static_cast<std::size_t>(b)].ids.size());
    Matrix<double> pointer(1 + n, 2 * K);
    for (Index k = 0; k < K; ++k) {
      const jl2p::model::SlotOutput& slot =
          outputs[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)];
      for (Index p = 0; p < 2; ++p) {
        pointer(0, p * K + k) = slot.none_probability[static_cast<std::size_t>(p)];
        const std::vector<double>& words = slot.word_probabilities[static_cast<std::size_t>(p)];
        for (Index t = 0; t < n; ++t)
          pointer(1 + t, p * K + k) = words[static_cast<std::size_t>(t)];
      }
    }
    records.add(prefix + ".pointer." + std::to_string(b), pointer);
  }
  records.add_scalar(prefix + ".loss", loss);
  add_gradient_records(records, prefix, *parser.layout(), grads);
}

// The decoder's training outputs, the same frames from its inference path (generate), its loss
// and gradients.
template <typename Scalar>
void add_decoder_records(Records& records, const std::string& prefix, const PlanDecoder& decoder,
                         const ParameterBuffer<Scalar>& params, const TrainingBatch<Scalar>& batch,
                         const ModelWorkspace<Scalar>& workspace, Scalar loss,
                         const ParameterBuffer<Scalar>& grads) {
  records.add(prefix + ".outputs", workspace.plan.outputs);
  jl2p::model::PlanGenerationWorkspace<Scalar> generation;
  Matrix<Scalar> generated;
  decoder.generate<Scalar>(params, batch.poses.leftCols(batch.batch_size()), batch.conditions,
                           batch.steps, generation, generated);
  records.add(prefix + ".generated", generated);
  records.add_scalar(prefix + ".loss", static_cast<double>(loss));
  add_gradient_records(records, prefix, *decoder.layout(), grads);
}

// The plan model's two networks, each on its batch (one generator: the parser's first).
void dump_plan(Records& records, const Options& options, const TrainedModel& trained) {
  const CommandParser& parser = *trained.parser;
  const PlanDecoder& decoder = *trained.plan;
  std::mt19937_64 rng(options.seed);
  const ParserBatch parser_batch = make_parser_batch(options, parser, rng);
  Matrix<double> all_conditions;
  std::vector<double> frames;
  const TrainingBatch<double> batch =
      make_decoder_batch(options, trained, rng, all_conditions, frames);
  for (std::size_t b = 0; b < parser_batch.inputs.size(); ++b) {
    const std::vector<std::int32_t>& ids = parser_batch.inputs[b].ids;
    records.add("batch.sentence." + std::to_string(b),
                Eigen::Map<const Eigen::Matrix<std::int32_t, 1, Eigen::Dynamic>>(
                    ids.data(), static_cast<Index>(ids.size())));
  }
  records.add("batch.poses", batch.poses);
  add_parser_batch_records(records, parser_batch);
  records.add("batch.conditions", all_conditions);
  records.add("batch.frames", Eigen::Map<const Matrix<double>>(frames.data(), 1,
                                                               static_cast<Index>(frames.size())));
  records.add_scalar("batch.fps", batch.fps);

  const ParameterBuffer<double> parser_double = trained.parser_weights.cast<double>();
  ParameterBuffer<double> parser_grads_double(parser.layout());
  ParserWorkspace<double> parser_workspace;
  const double parser_loss_double =
      parser.loss<double>(parser_double, parser_batch.inputs, parser_batch.targets,
                          parser_workspace, &parser_grads_double);
  add_parser_records(records, "double.parser", parser, parser_double, parser_batch,
                     parser_loss_double, parser_grads_double);
  const ParameterBuffer<double> params_double = trained.weights.cast<double>();
  ParameterBuffer<double> grads_double(decoder.layout());
  ModelWorkspace<double> workspace_double;
  const double loss_double = jl2p::model::plan_batch_loss<double>(
      decoder, params_double, batch, LossKind::kSmoothL1, 1.0, workspace_double, &grads_double);
  add_decoder_records(records, "double.decoder", decoder, params_double, batch, workspace_double,
                      loss_double, grads_double);

  ParameterBuffer<float> parser_grads_float(parser.layout());
  const double parser_loss_float = sliced_parser_loss(parser, trained.parser_weights, parser_batch,
                                                      kFloatThreads, parser_grads_float);
  add_parser_records(records, "float.parser", parser, trained.parser_weights, parser_batch,
                     parser_loss_float, parser_grads_float);
  const TrainingBatch<float> batch_float = float_batch(batch);
  ParallelGradients<float> gradients(decoder, 1.0, kFloatThreads);
  ParameterBuffer<float> grads_float(decoder.layout());
  const float loss_float = gradients.compute(trained.weights, batch_float, EncoderPath::kSentence,
                                             LossKind::kSmoothL1, grads_float);
  ModelWorkspace<float> workspace_float;
  jl2p::model::plan_batch_loss<float>(decoder, trained.weights, batch_float, LossKind::kSmoothL1,
                                      1.0, workspace_float, nullptr);
  add_decoder_records(records, "float.decoder", decoder, trained.weights, batch_float,
                      workspace_float, loss_float, grads_float);
}

void run(const Options& options) {
  if (options.batch < 1) throw InputError("--batch", "must be at least 1");
  if (options.steps < 1) throw InputError("--steps", "must be at least 1");
  if (options.make_model) write_fresh_model(options);
  const TrainedModel trained = TrainedModel::load(options.model);

  Records records;
  records.add_scalar("batch.size", static_cast<double>(options.batch));
  records.add_scalar("batch.steps", static_cast<double>(options.steps));
  records.add_scalar("batch.seed", static_cast<double>(options.seed));
  if (trained.kind == ModelKind::kPlan) {
    dump_plan(records, options, trained);
    records.write(options.out, options.overwrite());
    return;
  }
  const TrainingBatch<double> batch = make_batch(options, trained);
  for (std::size_t b = 0; b < batch.sentences.size(); ++b) {
    const Sentence& s = batch.sentences[b];
    records.add("batch.sentence." + std::to_string(b),
                Eigen::Map<const Eigen::Matrix<std::int32_t, 1, Eigen::Dynamic>>(
                    s.data(), static_cast<Index>(s.size())));
  }
  records.add("batch.poses", batch.poses);
  if (trained.kind == ModelKind::kSequence) {
    dump_sequence(records, trained, batch);
  } else {
    dump_jl2p(records, trained, batch);
  }
  records.write(options.out, options.overwrite());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Writes jl2p's outputs, loss and gradients on a deterministic batch for "
      "bench/torch_reference.py",
      "jl2p_model_reference_dump"};
  Options options;
  app.add_option("MODEL", options.model,
                 "jl2p model file, any kind (written first with --make-model)")
      ->required();
  app.add_option("OUT", options.out, "Output file of named f64 matrices (JL2PTREF)")->required();
  app.add_option("--batch", options.batch, "Samples in the batch")->capture_default_str();
  app.add_option("--steps", options.steps,
                 "Frames per sample (T; the sequence and plan models decode T after a given first "
                 "frame)")
      ->capture_default_str();
  app.add_option("--seed", options.seed, "Seed of the batch (and of --make-model's weights)")
      ->capture_default_str();
  app.add_flag("--force", options.force, "Replace existing output files");
  CLI::Option* make_model = app.add_flag("--make-model", options.make_model,
                                         "Write MODEL with fresh random weights before the dump");
  app.add_option("--kind", options.kind, "--make-model: model kind")
      ->check(CLI::IsMember({"jl2p", "sequence", "plan"}))
      ->needs(make_model)
      ->capture_default_str();
  app.add_option("--vocabulary", options.vocabulary, "--make-model: words incl. <pad>, <unk>")
      ->capture_default_str();
  app.add_option("--embedding", options.embedding, "--make-model: word-vector size")
      ->capture_default_str();
  app.add_option("--hidden", options.hidden, "--make-model: hidden size")->capture_default_str();
  app.add_option("--layers", options.layers, "--make-model: LSTM layers")->capture_default_str();
  app.add_option("--parser-hidden", options.parser_hidden,
                 "--make-model --kind plan: the parser's LSTM size per direction")
      ->capture_default_str();
  app.add_option("--slot", options.slot, "--make-model --kind plan: the parser's slot size")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help/version or the parse error
    return e.get_exit_code() == 0 ? code : static_cast<int>(jl2p::ExitCode::kBadInput);
  }
  try {
    run(options);
  } catch (const jl2p::Error& e) {
    std::cerr << "jl2p_model_reference_dump: error: " << e.what() << "\n";
    return static_cast<int>(e.exit_code());
  } catch (const std::exception& e) {
    std::cerr << "jl2p_model_reference_dump: error: " << e.what() << "\n";
    return static_cast<int>(jl2p::ExitCode::kRuntimeFailure);
  }
  return 0;
}
