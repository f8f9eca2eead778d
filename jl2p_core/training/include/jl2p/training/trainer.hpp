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

#include "jl2p/model/model_file.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/training/data_parallel.hpp"
#include "jl2p/training/trainer_config.hpp"

namespace jl2p::model {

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

// Trains on a corpus folder (jl2p/corpus/corpus.hpp: train.jl2pds, val.jl2pds, normaliser).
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
  // A plan model's parser onto a kept decoder: run() then trains no decoder epoch and keeps
  // `from`'s decoder weights bit for bit, and trains the parser, fits the tables and calibrates
  // the refusal on this corpus's sentences (the decoder reads no word, so a corpus of the same
  // motions in other words needs no new decoder). `where` names `from` in errors and in the
  // training record, which keeps the decoder's own. InputError naming `where` unless this is a
  // plan run, `from` a plan model whose decoder has this config's sizes, and this corpus the
  // motions it was trained on (its normaliser, bit for bit); or after resume().
  void keep_decoder(const TrainedModel& from, const std::string& where);
  // Data-parallel training (jl2p/training/data_parallel.hpp): from now on this trainer is one rank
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
