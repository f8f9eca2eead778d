// What `jl2p train` is asked to do: the network, the optimisation, the windows and the
// curriculum, from config/train/*.yaml and the command line.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/model/model_file.hpp"
#include "jl2p/nn/loss.hpp"

namespace jl2p::model {

enum class TrainingSchedule {
  kJoint,        // JL2P: a seeded coin flip per batch between L_c (sentence) and L_u (pose)
  kSeparate,     // --no-joint: L_u alone through its curriculum, then L_c alone through its own
  kLinBaseline,  // --baseline lin: pose autoencoder (L2, no curriculum) first, then the
                 // sentence encoder alone regresses the fixed pose embedding (L2 on z)
};

struct TrainerConfig {
  // Network.
  ModelKind model = ModelKind::kJl2p;  // kSequence: whole motions, one sample per sentence,
                                       // stages cap the decoded frames, `window` the longest
  double duration_weight = 100;        // kSequence: weight of the duration head's squared error
                                       // (ln seconds) against the summed pose loss of a sample
  // kPlan: the decoder trains on whole motions under their performances' plans (hidden_size
  // is its state), one sample per motion; then the command parser on the labelled sentences.
  int parser_epochs = 12;
  double parser_lr_decay = 0.9;  // per parser epoch (1: none, for small corpora)
  Index parser_hidden_size = 96;
  Index parser_embedding_dim = 64;
  Index parser_slot_size = 128;
  // kPlan: the parser's initial weights and sample order; unset: `seed`. The decoder reads no word,
  // so a parser trained onto a kept decoder (--keep-decoder) may take a seed of its own.
  std::optional<std::uint64_t> parser_seed;
  // kPlan: the weight of the head's three features (BUN's) in the decoder's loss; a nod moves
  // them a few centimetres where a bow moves them half a metre.
  double head_loss_weight = 1;
  // kPlan: left-right mirroring as augmentation. Each epoch, each training motion is replaced
  // by its mirror image (mirrored_features, the mirrored performance) with probability 1/2, and
  // each parser sentence by its mirror (mirrored_sentence) with probability 1/2, drawn once. In
  // a corpus with held-out combinations (a test_compositional split) no mirror image shows one.
  bool mirror = false;
  Index hidden_size = 256;
  Index embedding_dim = 300;
  int sentence_layers = 2;
  std::filesystem::path word_vectors;  // empty: a learned table
  bool freeze_word_vectors = false;
  // Optimisation.
  Index batch_size = 100;
  double learning_rate = 1e-3;
  double lr_decay = 0.99;  // per epoch, never reset
  double clip_norm = 0;    // 0: no clipping
  // 0: off; else in (0, 1): validation and the weights kept see the exponential moving average
  // of the weights, avg = d * avg + (1 - d) * weights after every batch, restarted from the
  // weights kept at each stage's start (its time constant is 1 / (1 - d) batches).
  double weight_average = 0;
  nn::LossKind loss = nn::LossKind::kSmoothL1;
  TrainingSchedule schedule = TrainingSchedule::kJoint;
  // Windows and curriculum.
  Index window = 16;                   // T
  bool pad_last_window = false;        // true: a motion's last, partial window is completed by
                                       // holding its last pose (standing where it stopped: root
                                       // velocities zero, contacts kept), so every motion gives
                                       // ceil(frames / T) windows and a motion shorter than T one;
                                       // false: the authors' rule, whole windows only (a motion
                                       // shorter than T gives none)
  bool curriculum = true;              // false: one stage at T
  std::vector<Index> stages;           // empty: 2, 4, 8, ... up to T (T included)
  int patience = 3;                    // epochs of rising validation loss that end a stage
  int max_stage_epochs = 0;            // cap of every stage but the run's last; 0: no cap
  int max_epochs = 1000;               // over all stages and phases
  double time_budget_s = 0;            // 0: none; else each of the schedule's phases gets an equal
                                       // share and ends (best weights kept) when it is used up
  std::int64_t max_train_samples = 0;  // 0: all; else the first N samples (quick runs, tests)
  std::uint64_t seed = 11212;
  int threads = 2;

  // From config/train/*.yaml (every key optional; unknown keys rejected, file:line named).
  static TrainerConfig load_yaml(const std::filesystem::path& path);
  // The stage lengths this config trains, in order.
  std::vector<Index> stage_lengths() const;
  void validate(const std::string& where) const;
};

// "l2", "smooth_l1"; "joint", "separate", "lin": the names the YAML file uses.
const char* loss_name(nn::LossKind loss);
const char* schedule_name(TrainingSchedule schedule);

// Every setting of the run, labelled: what ranks of one data-parallel run must share.
std::string describe_config(const TrainerConfig& config);
// The settings a checkpoint must have been written with to be resumed (describe_config less
// the ones a resumed run may change: max_epochs, time_budget_s).
std::string checkpoint_fingerprint(const TrainerConfig& config);

}  // namespace jl2p::model
