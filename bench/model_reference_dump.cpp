// jl2p_model_reference_dump MODEL OUT.bin [--batch N --steps T --seed S]
//                           [--make-model [--kind jl2p|sequence] ...]
//
// Computes, with jl2p's hand-written layers, everything bench/torch_reference.py compares with
// the same network in PyTorch, for a deterministic batch (random token ids, random z-normalised
// poses) and one training step's gradient (before clipping and Adam) of every tensor.
//   JL2P model: z from the sentence encoder pe and from the pose encoder qe, the decoder
//     outputs and the summed Smooth L1 loss of both paths (model::batch_loss).
//   Sequence model: z, the duration head u, the decoder outputs and the loss of
//     model::sequence_batch_loss (summed Smooth L1 of frames 1..T plus kSequenceDurationWeight
//     * (u - ln(D / 5 s))^2 per sample).
// Everything is computed twice: in double (weights = the file's float32 values widened, one
// thread) and in float (model::ParallelGradients on 2 threads, what `jl2p train` runs).
// With --make-model, MODEL is first written with fresh weights (initial_parameters of --kind),
// a vocabulary of placeholder words and an identity normaliser: a tiny model for the ctest.
//
// OUT.bin: BinaryWriter container (util/binary_file.hpp), magic "JL2PTREF", version 1. Payload:
//   u64 record count, then per record: string name, u64 rows, u64 cols, f64 array (u64 count =
//   rows*cols, then the values COLUMN-major). Records, in this order:
//     "batch.size" 1x1 B, "batch.steps" 1x1 T, "batch.seed" 1x1,
//     "batch.sentence.<b>" 1 x words (token ids, b = 0..B-1),
//     "batch.poses" 68 x frames*B (time-major: column t*B + b = frame t of sample b; frames = T
//        for JL2P, T + 1 for the sequence model; the values are float32-representable, so both
//        precisions see the same inputs),
//     sequence model only: "batch.durations" 1 x B (seconds, float32-representable: sample 0
//        ends inside the decoded frames, so the time features past a motion's end are
//        exercised), "batch.fps" 1x1 (the model's), "batch.duration_weight" 1x1,
//     then for precision P in {double, float} and path Q (JL2P: sentence, pose; the sequence
//     model: sequence):
//     "P.Q.z" H x B, sequence only "P.Q.duration" 1 x B (u), "P.Q.outputs" 68 x T*B (the
//     decoded frames, time-major like the poses: JL2P's y_1..y_T are compared with frames
//     0..T-1, the sequence model's with frames 1..T), "P.Q.loss" 1x1 (summed), and per weight
//     tensor of the model, in layout order, "P.Q.grad.<tensor name>" with the tensor's jl2p
//     shape (rows x cols; an embedding is dim x vocabulary, i.e. the transpose of PyTorch's
//     weight). A frozen tensor's gradient is all zeros.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "jl2p/model/model_file.hpp"
#include "jl2p/model/training_step.hpp"
#include "jl2p/util/binary_file.hpp"
#include "jl2p/util/error.hpp"

namespace {

using jl2p::InputError;
using jl2p::model::EncoderPath;
using jl2p::model::Jl2pModel;
using jl2p::model::ModelKind;
using jl2p::model::ModelWorkspace;
using jl2p::model::ParallelGradients;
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
// identity normaliser (mean 0, variance 1) and start pose 0.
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
  if (model.kind == ModelKind::kSequence) {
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

void run(const Options& options) {
  if (options.batch < 1) throw InputError("--batch", "must be at least 1");
  if (options.steps < 1) throw InputError("--steps", "must be at least 1");
  if (options.make_model) write_fresh_model(options);
  const TrainedModel trained = TrainedModel::load(options.model);
  const TrainingBatch<double> batch = make_batch(options, trained);

  Records records;
  records.add_scalar("batch.size", static_cast<double>(options.batch));
  records.add_scalar("batch.steps", static_cast<double>(options.steps));
  records.add_scalar("batch.seed", static_cast<double>(options.seed));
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
                 "jl2p model file, either kind (written first with --make-model)")
      ->required();
  app.add_option("OUT", options.out, "Output file of named f64 matrices (JL2PTREF)")->required();
  app.add_option("--batch", options.batch, "Samples in the batch")->capture_default_str();
  app.add_option("--steps", options.steps,
                 "Frames per sample (T; the sequence model decodes T after a given first frame)")
      ->capture_default_str();
  app.add_option("--seed", options.seed, "Seed of the batch (and of --make-model's weights)")
      ->capture_default_str();
  app.add_flag("--force", options.force, "Replace existing output files");
  CLI::Option* make_model = app.add_flag("--make-model", options.make_model,
                                         "Write MODEL with fresh random weights before the dump");
  app.add_option("--kind", options.kind, "--make-model: model kind")
      ->check(CLI::IsMember({"jl2p", "sequence"}))
      ->needs(make_model)
      ->capture_default_str();
  app.add_option("--vocabulary", options.vocabulary, "--make-model: words incl. <pad>, <unk>")
      ->capture_default_str();
  app.add_option("--embedding", options.embedding, "--make-model: word-vector size")
      ->capture_default_str();
  app.add_option("--hidden", options.hidden, "--make-model: hidden size")->capture_default_str();
  app.add_option("--layers", options.layers, "--make-model: LSTM layers")->capture_default_str();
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
