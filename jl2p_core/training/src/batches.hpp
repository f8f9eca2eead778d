// The trainer's samples and batches: a corpus split as normalised feature matrices, its
// (sentence, window) samples, the left-right mirror images of the plan model, the seeded
// shuffle, and the batches of each model kind. Private to jl2p_training.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/data/dataset.hpp"
#include "jl2p/motion/normaliser.hpp"
#include "jl2p/training/trainer_config.hpp"
#include "jl2p/training/training_step.hpp"

namespace jl2p::model {

// A training or validation pair: a sentence and one window of its motion.
struct Sample {
  std::int32_t sentence = 0;
  std::int32_t motion = 0;
  std::int32_t first_frame = 0;  // of the window, within the motion
};

// A split's motions as normalised feature matrices (F x frames, column = frame).
struct SplitData {
  std::vector<Matrix<float>> motions;
  std::vector<Eigen::VectorXf> held;      // per motion: its last frame with the root at rest
  std::vector<Matrix<float>> conditions;  // plan model, per motion: C x frames, its plan's
  std::vector<Posture> start_posture;     // per motion: how its meaning begins (a stand up: low)
  std::vector<Sentence> sentences;
  std::vector<Sample> samples;
  // Mirroring (plan model): the first `originals` samples are the corpus's; mirror_of[i] is the
  // sample of original i's mirror image, or -1 (none: no mirror, or a held-out one).
  std::size_t originals = 0;
  std::vector<std::int32_t> mirror_of;
};

// The split's motions normalised, and its samples: windows of each sentence's motion (jl2p),
// whole motions from frame 0 per sentence (sequence) or per motion with a performance (plan).
SplitData prepare_split(const DatasetSplit& split, const FeatureNormaliser& normaliser,
                        const TrainerConfig& config);

// Appends the mirror image of each of the first data.originals samples (plan model): its
// features mirrored, its performance's plan mirrored. `hold_out`: no mirror image that shows a
// held-out combination (is_held_out_combination), as in a corpus that holds them out.
void add_mirror_images(SplitData& data, const DatasetSplit& split,
                       const FeatureNormaliser& normaliser, bool hold_out);

// Uniform integer in [0, n) from the engine, the same on every platform (std::shuffle and
// the std distributions are implementation-defined).
inline std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t r;
  do r = rng();
  while (r >= limit);
  return r % n;
}

template <typename T>
void seeded_shuffle(std::vector<T>& values, std::mt19937_64& rng) {
  for (std::size_t i = values.size(); i > 1; --i)
    std::swap(values[i - 1], values[uniform_below(rng, i)]);
}

// The jl2p model's batch: each sample's window, `steps` frames from its first.
void fill_batch(const SplitData& data, std::span<const std::int32_t> order, Index steps,
                TrainingBatch<float>& batch);
// The sequence model's batch: each sample's whole motion from frame 0, decoded for the batch's
// longest motion (at most `max_steps` frames after the first); frames past a motion's end hold
// its last pose (standing still, as after the command).
void fill_sequence_batch(const SplitData& data, std::span<const std::int32_t> order,
                         Index max_steps, double fps, TrainingBatch<float>& batch);
// The plan model's batch: the sequence model's poses (no sentences: empty ones, one per
// sample) and each motion's conditions of frames 1..steps (past its end, its last column's).
void fill_plan_batch(const SplitData& data, std::span<const std::int32_t> order, Index max_steps,
                     double fps, TrainingBatch<float>& batch);
// Sequence model: the shuffled order regrouped so that each batch holds motions of similar
// length (less decoding past the motions' ends): chunks of kLengthSortBatches batches are
// sorted by length, then the batches of the epoch are shuffled again.
void group_by_length(const SplitData& data, std::size_t batch_size, std::mt19937_64& rng,
                     std::vector<std::int32_t>& order);

}  // namespace jl2p::model
