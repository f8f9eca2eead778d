// The trainer's whole state (`Trainer::State`): what a checkpoint holds, so that a resumed run
// continues bit-for-bit, and the steps of the training loop. Private to jl2p_training.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "batches.hpp"
#include "jl2p/model/command_reader.hpp"
#include "jl2p/model/jl2p_model.hpp"
#include "jl2p/model/motion_plan.hpp"
#include "jl2p/model/plan_decoder.hpp"
#include "jl2p/model/sequence_model.hpp"
#include "jl2p/nn/optimizer.hpp"
#include "jl2p/training/parser_training.hpp"
#include "jl2p/training/trainer.hpp"
#include "jl2p/training/training_step.hpp"
#include "jl2p/util/binary_file.hpp"

namespace jl2p::model {

// Validation runs on at most this many samples (a fixed, seeded subset), so an epoch's cost is
// dominated by training.
inline constexpr std::size_t kMaxValidationSamples = 2000;

// One phase of the schedule: which path each batch takes, at which prediction lengths.
struct Phase {
  std::string name;
  std::optional<EncoderPath> path;  // nothing: a seeded coin flip per batch (Algorithm 1)
  EncoderPath validation_path = EncoderPath::kSentence;
  nn::LossKind loss = nn::LossKind::kSmoothL1;
  std::vector<Index> stages;
  std::string update_prefix;  // only these tensors change (empty: all)
};

// The phases the config's model and schedule train, in order.
std::vector<Phase> phases_of(const TrainerConfig& c);

// CRC-32 of `values`' bytes, as decimal text.
template <typename Values>
std::string checksum_of(const Values& values) {
  return std::to_string(crc32_of(std::string_view(reinterpret_cast<const char*>(values.data()),
                                                  values.size() * sizeof(values[0]))));
}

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
  // keep_decoder(): where the kept decoder came from and its own training record; else empty.
  std::string kept_decoder_from, kept_decoder_record;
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
  // config.weight_average > 0: the moving average of the weights, which validation sees and the
  // weights kept are taken from; else empty.
  ParameterBuffer<float> averaged;
  const ParameterBuffer<float>& validated_weights() const {
    return config.weight_average > 0 ? averaged : weights;
  }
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

  // Construction (trainer.cpp): the corpus's splits and samples, what identifies the corpus,
  // the network and its first weights, the optimiser and the validation subset.
  DatasetSplit load_corpus(const std::filesystem::path& dir);
  void describe_corpus(const DatasetSplit& validation_split);
  void build_network();
  void fill_embedding_from_word_vectors(Index embedding_dim);
  void start_optimiser();

  // The training loop (trainer.cpp), one epoch at a time.
  ParallelGradients<float> make_gradients() const;
  void fill(const SplitData& data, std::span<const std::int32_t> samples, Index steps,
            TrainingBatch<float>& batch) const;
  void begin_epoch();
  void train_batch(ParallelGradients<float>& gradients, TrainingBatch<float>& batch,
                   const Phase& current, Index steps);
  BatchProgress batch_progress(Index steps) const;
  double validate(ParallelGradients<float>& gradients, TrainingBatch<float>& batch,
                  const Phase& current, Index steps);
  EpochReport end_epoch(const Phase& current, Index steps, double validation_loss);
  bool advance_schedule(const Phase& current, double epoch_seconds_now);

  // The checkpoint (checkpoint.cpp).
  void write_checkpoint(const std::filesystem::path& path) const;
  void read_checkpoint(const std::filesystem::path& path);
  void read_history(BinaryReader& r);

  // The result (trained_model.cpp).
  TrainedModel trained_model() const;
  std::string training_info() const;
};

}  // namespace jl2p::model
