// `jl2p train`: Algorithm 1 of the paper (coordinate descent between the sentence and the pose
// encoder) with the curriculum over prediction lengths, the paper's ablations and the Lin et al.
// baseline, checkpoints and resumption.
//
// Samples: every training sentence paired with every non-overlapping window of `window` frames
// of its motion (a motion shorter than one window gives none), shuffled each epoch by the seed.
// Curriculum: stages predict the first 2, 4, ... `window` frames of each window; a stage ends
// when the validation loss (sentence path, the current stage's length) has risen against the
// previous epoch `patience` epochs in a row, or after max_stage_epochs (all stages but the
// run's last, which goes on until patience, max_epochs or the time budget); the weights of the
// stage's best validation epoch are then restored and the next stage starts. Training ends after
// the last stage (or max_epochs, or the time budget).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/model/data_parallel.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/motion/features.hpp"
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

// `features` (frames x 68, not normalised) held at its last pose until it is a whole number of
// windows long: the subject stands where it stopped (root velocities zero, contacts kept). What
// pad_last_window trains on; unchanged if already whole (or empty). InputError if window < 1.
FeatureMatrix hold_last_pose_to_whole_windows(const FeatureMatrix& features, Index window);

struct EpochReport {
  int epoch = 0;                  // 1-based over the whole run
  std::string phase;              // "joint", "pose", "sentence", "lin-pose", "lin-sentence"
  Index stage_frames = 0;         // prediction length of this epoch
  double train_loss = 0;          // mean per sample
  double validation_loss = 0;     // mean per sample, the phase's validation path
  double gradient_norm_mean = 0;  // L2 norm of a batch's gradient before clipping: mean
  double gradient_norm_max = 0;   // and largest over the epoch's batches
  double samples_per_s = 0;
  double seconds = 0;  // wall time of the epoch
  double learning_rate = 0;
  bool stage_ended = false;  // best weights restored after this epoch
};

struct BatchProgress {
  int epoch = 0;                   // 1-based, the epoch under way
  Index stage_frames = 0;          // its prediction length
  std::int64_t samples_done = 0;   // in this epoch (a resumed epoch starts part-way)
  std::int64_t samples_total = 0;  // per epoch
  double train_loss = 0;           // mean per sample so far in this epoch
};

struct TrainerCallbacks {
  std::function<void(const EpochReport&)> on_epoch;
  std::function<void(const BatchProgress&)> on_batch;  // after every batch
};

// Trains on a corpus folder (jl2p/data/corpus.hpp: train.jl2pds, val.jl2pds, normaliser).
// With a checkpoint path, the full state (weights, best weights, Adam, RNG, schedule position)
// is written atomically after every epoch and when `stop` becomes true; resume() continues
// from it bit-for-bit. Shared with a group, each rank holds the whole state and takes the
// same decisions; the stop is agreed by all ranks at each batch, and the epoch times and the
// time budget are rank 0's. Returns the trained model (best validation weights of the last stage),
// or nothing when `stop` ended the run early (after writing the checkpoint).
class Trainer {
 public:
  Trainer(TrainerConfig config, const std::filesystem::path& corpus_dir);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  // Continues from a checkpoint this trainer's config and corpus wrote; InputError if the
  // file is damaged or was made with another config or corpus.
  void resume(const std::filesystem::path& checkpoint);
  // Data-parallel training (jl2p/model/data_parallel.hpp): from now on this trainer is one rank
  // of `group` (not owned; nullptr: alone). Every rank must run the same config on the same
  // corpus (compare fingerprint()); only rank 0 writes the checkpoint. InputError if the group
  // has more ranks than a batch has samples.
  void share_work_with(DataParallelGroup* group);
  // What this trainer trains, as labelled text: "config: ...; corpus: ...; state: ..." (every
  // setting; the corpus's counts and checksums of its features, sentences and normaliser; the
  // position and a checksum of the weights, so a resumed rank differs from a fresh one). Ranks
  // with the same text train the same.
  std::string fingerprint() const;
  std::optional<TrainedModel> run(const TrainerCallbacks& callbacks,
                                  const std::filesystem::path& checkpoint,
                                  const std::atomic<bool>* stop);
  const std::vector<EpochReport>& history() const;
  const TrainerConfig& config() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace jl2p::model
