// jl2p_model_reference_dump MODEL OUT.bin [--batch N --steps T --seed S] [--make-model ...]
//
// Computes, with jl2p's hand-written layers, everything bench/torch_reference.py compares with
// the same network in PyTorch: for a deterministic batch (random token ids, random z-normalised
// poses), z from the sentence encoder pe and from the pose encoder qe, the decoder outputs and
// the summed Smooth L1 loss of both paths (model::batch_loss), and the gradient of that loss
// (one training step's gradient, before clipping and Adam) for every tensor. Everything is
// computed twice: in double (weights = the file's float32 values widened, batch_loss on one
// thread) and in float (model::ParallelGradients on 2 threads, what `jl2p train` runs).
// With --make-model, MODEL is first written with fresh weights (Jl2pModel::initial_parameters),
// a vocabulary of placeholder words and an identity normaliser: a tiny model for the ctest.
//
// OUT.bin: BinaryWriter container (util/binary_file.hpp), magic "JL2PTREF", version 1. Payload:
//   u64 record count, then per record: string name, u64 rows, u64 cols, f64 array (u64 count =
//   rows*cols, then the values COLUMN-major). Records, in this order:
//     "batch.size" 1x1 B, "batch.steps" 1x1 T, "batch.seed" 1x1,
//     "batch.sentence.<b>" 1 x words (token ids, b = 0..B-1),
//     "batch.poses" 68 x T*B (time-major: column t*B + b = frame t of sample b; the values are
//        float32-representable, so both precisions see the same inputs),
//     then for precision P in {double, float} and path Q in {sentence, pose}:
//     "P.Q.z" H x B, "P.Q.outputs" 68 x T*B (y_1..y_T, time-major like the poses),
//     "P.Q.loss" 1x1 (sum over every element), and per weight tensor of the model, in layout
//     order, "P.Q.grad.<tensor name>" with the tensor's jl2p shape (rows x cols; an embedding
//     is dim x vocabulary, i.e. the transpose of PyTorch's weight). A frozen tensor's gradient
//     is all zeros.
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
using jl2p::model::Sentence;
using jl2p::model::TrainedModel;
using jl2p::model::TrainingBatch;
using jl2p::nn::Index;
using jl2p::nn::Matrix;
using jl2p::nn::ParameterBuffer;

constexpr std::string_view kDumpMagic = "JL2PTREF";
constexpr std::uint32_t kDumpVersion = 1;
constexpr Index kMaxSentenceWords = 12;
constexpr int kFloatThreads = 2;

struct Options {
  std::filesystem::path model;
  std::filesystem::path out;
  Index batch = 6;
  Index steps = 8;
  std::uint64_t seed = 1;
  bool force = false;
  // --make-model: sizes of the fresh model written to `model`.
  bool make_model = false;
  Index vocabulary = 40;
  Index embedding = 12;
  Index hidden = 16;
  int layers = 2;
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
      writer.put_array<double>(std::span<const double>(m.data(), static_cast<std::size_t>(m.size())));
    }
    writer.write_file(path, kDumpMagic, kDumpVersion, overwrite);
  }

 private:
  std::vector<std::pair<std::string, Matrix<double>>> records_;
};

// A model with PyTorch-default random weights, placeholder words "w2".."w<V-1>", the identity
// normaliser (mean 0, variance 1) and start pose 0.
void write_fresh_model(const Options& options) {
  jl2p::model::Jl2pConfig config;
  config.vocabulary_size = options.vocabulary;
  config.embedding_dim = options.embedding;
  config.hidden_size = options.hidden;
  config.sentence_layers = options.layers;
  if (options.vocabulary < 3) throw InputError("--vocabulary", "must be at least 3 (<pad>, <unk>, a word)");
  TrainedModel model;
  model.network = std::make_shared<const Jl2pModel>(config);
  model.weights = model.network->initial_parameters<float>(options.seed);
  std::vector<std::string> words = {std::string(jl2p::text::Vocabulary::kPadWord),
                                    std::string(jl2p::text::Vocabulary::kUnkWord)};
  for (Index k = 2; k < options.vocabulary; ++k) words.push_back("w" + std::to_string(k));
  model.vocabulary = jl2p::text::Vocabulary::from_words(std::move(words), "--vocabulary");
  model.window = options.steps;
  model.start_pose = Eigen::VectorXf::Zero(config.feature_dim);
  model.training_json = R"({"made_by": "jl2p_model_reference_dump --make-model"})";
  model.save(options.model, options.force ? jl2p::Overwrite::kReplace : jl2p::Overwrite::kRefuse);
}

// Sentences of 1..kMaxSentenceWords words (token ids 1..V-1: never <pad>) and standard-normal
// poses rounded to float32, from one seeded generator.
TrainingBatch<double> make_batch(const Options& options, Index vocabulary, Index features) {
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
  batch.poses.resize(features, options.steps * options.batch);
  for (Index i = 0; i < batch.poses.size(); ++i) {
    batch.poses.data()[i] = static_cast<double>(static_cast<float>(normal(rng)));
  }
  return batch;
}

template <typename Scalar>
void add_path_records(Records& records, const std::string& prefix, const Jl2pModel& model,
                      const jl2p::model::ModelWorkspace<Scalar>& workspace, Scalar loss, const ParameterBuffer<Scalar>& grads) {
  const Index B = workspace.decoder.batch;
  // The decoder's initial state h_0 is z (block 0 of its state history).
  records.add(prefix + ".z", workspace.decoder.h.leftCols(B));
  records.add(prefix + ".outputs", workspace.decoder.outputs);
  records.add_scalar(prefix + ".loss", static_cast<double>(loss));
  for (const jl2p::nn::ParameterEntry& e : model.layout()->entries()) {
    records.add(prefix + ".grad." + e.name,
                Eigen::Map<const Matrix<Scalar>>(grads.data() + e.offset, e.rows, e.cols));
  }
}

void run(const Options& options) {
  if (options.batch < 1) throw InputError("--batch", "must be at least 1");
  if (options.steps < 1) throw InputError("--steps", "must be at least 1");
  if (options.make_model) write_fresh_model(options);
  const TrainedModel trained = TrainedModel::load(options.model);
  const Jl2pModel& model = *trained.network;
  const TrainingBatch<double> batch =
      make_batch(options, model.config().vocabulary_size, model.config().feature_dim);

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

  const std::vector<std::pair<EncoderPath, std::string>> paths = {
      {EncoderPath::kSentence, "sentence"}, {EncoderPath::kPose, "pose"}};

  // Double: the reference computation, one thread.
  const ParameterBuffer<double> params_double = trained.weights.cast<double>();
  ParameterBuffer<double> grads_double(model.layout());
  for (const auto& [path, name] : paths) {
    jl2p::model::ModelWorkspace<double> workspace;
    const double loss = jl2p::model::batch_loss<double>(model, params_double, batch, path,
                                                        jl2p::nn::LossKind::kSmoothL1, workspace,
                                                        &grads_double);
    add_path_records(records, "double." + name, model, workspace, loss, grads_double);
  }

  // Float: training's own threaded gradient; z and outputs from a single-thread pass over
  // the whole batch (the threaded pass keeps them in per-slice workspaces).
  TrainingBatch<float> batch_float;
  batch_float.sentences = batch.sentences;
  batch_float.steps = batch.steps;
  batch_float.poses = batch.poses.cast<float>();
  jl2p::model::ParallelGradients<float> gradients(model, kFloatThreads);
  ParameterBuffer<float> grads_float(model.layout());
  for (const auto& [path, name] : paths) {
    const float loss = gradients.compute(trained.weights, batch_float, path,
                                         jl2p::nn::LossKind::kSmoothL1, grads_float);
    jl2p::model::ModelWorkspace<float> workspace;
    jl2p::model::batch_loss<float>(model, trained.weights, batch_float, path,
                                   jl2p::nn::LossKind::kSmoothL1, workspace, nullptr);
    add_path_records(records, "float." + name, model, workspace, loss, grads_float);
  }
  records.write(options.out, options.force ? jl2p::Overwrite::kReplace : jl2p::Overwrite::kRefuse);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes jl2p's outputs, loss and gradients on a deterministic batch for "
               "bench/torch_reference.py",
               "jl2p_model_reference_dump"};
  Options options;
  app.add_option("MODEL", options.model, "jl2p model file (written first with --make-model)")
      ->required();
  app.add_option("OUT", options.out, "Output file of named f64 matrices (JL2PTREF)")->required();
  app.add_option("--batch", options.batch, "Samples in the batch")->capture_default_str();
  app.add_option("--steps", options.steps, "Frames per sample (T)")->capture_default_str();
  app.add_option("--seed", options.seed, "Seed of the batch (and of --make-model's weights)")
      ->capture_default_str();
  app.add_flag("--force", options.force, "Replace existing output files");
  app.add_flag("--make-model", options.make_model,
               "Write MODEL with fresh random weights before the dump");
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
