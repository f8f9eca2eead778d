#include "batches.hpp"

#include <algorithm>

#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/data/held_out.hpp"
#include "jl2p/data/meaning.hpp"
#include "jl2p/model/motion_plan.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/training/trainer.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::model {

FeatureMatrix hold_last_pose_to_whole_windows(const FeatureMatrix& features, Index window) {
  if (window < 1)
    throw InputError("window", "must be at least 1 frame, got " + std::to_string(window));
  const Index frames = features.rows();
  const Index padded = (frames + window - 1) / window * window;
  if (padded == frames || frames == 0) return features;
  FeatureMatrix out(padded, features.cols());
  out.topRows(frames) = features;
  for (Index f = frames; f < padded; ++f) {
    out.row(f) = features.row(frames - 1);
    out(f, kFeatureVelocityX) = 0;
    out(f, kFeatureVelocityZ) = 0;
    out(f, kFeatureYawVelocity) = 0;
  }
  return out;
}

SplitData prepare_split(const DatasetSplit& split, const FeatureNormaliser& normaliser,
                        const TrainerConfig& config) {
  const Index window = config.window;
  SplitData data;
  for (std::size_t m = 0; m < split.motions.size(); ++m) {
    FeatureMatrix raw = split.motion_features(m).cast<double>();
    if (config.pad_last_window) raw = hold_last_pose_to_whole_windows(raw, window);
    data.motions.push_back(normaliser.normalise(raw).transpose().cast<float>());
    const auto& meaning = split.motions[m].meaning;
    data.start_posture.push_back(meaning ? start_posture(*meaning) : Posture::kStanding);
    const bool whole_motions =
        config.model == ModelKind::kSequence || config.model == ModelKind::kPlan;
    if (whole_motions && raw.rows() > 0) {
      const FeatureMatrix held = hold_last_pose_to_whole_windows(raw, raw.rows() + 1);
      data.held.push_back(
          normaliser.normalise(held.bottomRows(1)).row(0).transpose().cast<float>());
    }
  }
  if (config.model == ModelKind::kPlan) {
    // One sample per motion that has a performance (its sentences train the parser).
    for (std::size_t m = 0; m < split.motions.size(); ++m) {
      const auto& performance = split.motions[m].performance;
      const Index frames = data.motions[m].cols();
      data.conditions.push_back(
          performance && frames >= 2
              ? plan_conditions(plan_of_performance(*performance, split.fps, frames), split.fps,
                                frames)
              : Matrix<float>());
      if (performance && frames >= 2) data.samples.push_back({-1, static_cast<std::int32_t>(m), 0});
    }
    data.originals = data.samples.size();
    return data;
  }
  for (std::size_t s = 0; s < split.sentences.size(); ++s) {
    const DatasetSentence& sentence = split.sentences[s];
    data.sentences.push_back(sentence.tokens);
    if (sentence.tokens.empty()) continue;
    const Index frames = data.motions[sentence.motion].cols();
    if (config.model == ModelKind::kSequence) {  // the whole motion, from its first frame
      if (frames >= 2) {
        data.samples.push_back(
            {static_cast<std::int32_t>(s), static_cast<std::int32_t>(sentence.motion), 0});
      }
      continue;
    }
    for (Index start = 0; start + window <= frames; start += window) {
      data.samples.push_back({static_cast<std::int32_t>(s),
                              static_cast<std::int32_t>(sentence.motion),
                              static_cast<std::int32_t>(start)});
    }
  }
  data.originals = data.samples.size();
  return data;
}

void add_mirror_images(SplitData& data, const DatasetSplit& split,
                       const FeatureNormaliser& normaliser, bool hold_out) {
  data.mirror_of.assign(data.originals, -1);
  for (std::size_t i = 0; i < data.originals; ++i) {
    const auto m = static_cast<std::size_t>(data.samples[i].motion);
    const Performance performance = mirrored(*split.motions[m].performance);
    if (hold_out && is_held_out_combination(performance.meaning)) continue;
    const FeatureMatrix raw = mirrored_features(split.motion_features(m).cast<double>());
    data.motions.push_back(normaliser.normalise(raw).transpose().cast<float>());
    data.start_posture.push_back(start_posture(performance.meaning));
    const FeatureMatrix held = hold_last_pose_to_whole_windows(raw, raw.rows() + 1);
    data.held.push_back(normaliser.normalise(held.bottomRows(1)).row(0).transpose().cast<float>());
    const Index frames = data.motions.back().cols();
    data.conditions.push_back(
        plan_conditions(plan_of_performance(performance, split.fps, frames), split.fps, frames));
    data.mirror_of[i] = static_cast<std::int32_t>(data.samples.size());
    data.samples.push_back({-1, static_cast<std::int32_t>(data.motions.size() - 1), 0});
  }
}

void fill_sequence_batch(const SplitData& data, std::span<const std::int32_t> order,
                         Index max_steps, double fps, TrainingBatch<float>& batch) {
  const Index B = static_cast<Index>(order.size());
  const Index F = data.motions.front().rows();
  Index longest = 1;
  for (std::int32_t i : order) {
    const Sample& s = data.samples[static_cast<std::size_t>(i)];
    longest = std::max(longest, data.motions[static_cast<std::size_t>(s.motion)].cols() - 1);
  }
  const Index steps = std::min(max_steps, longest);
  batch.steps = steps;
  batch.fps = fps;
  batch.sentences.clear();
  batch.durations_s.clear();
  batch.poses.resize(F, (steps + 1) * B);
  for (Index b = 0; b < B; ++b) {
    const Sample& s = data.samples[static_cast<std::size_t>(order[static_cast<std::size_t>(b)])];
    batch.sentences.push_back(s.sentence >= 0 ? data.sentences[static_cast<std::size_t>(s.sentence)]
                                              : Sentence());
    const Matrix<float>& motion = data.motions[static_cast<std::size_t>(s.motion)];
    batch.durations_s.push_back(static_cast<double>(motion.cols()) / fps);
    for (Index t = 0; t <= steps; ++t) {
      batch.poses.col(t * B + b) =
          t < motion.cols() ? motion.col(t) : data.held[static_cast<std::size_t>(s.motion)];
    }
  }
}

void fill_plan_batch(const SplitData& data, std::span<const std::int32_t> order, Index max_steps,
                     double fps, TrainingBatch<float>& batch) {
  fill_sequence_batch(data, order, max_steps, fps, batch);
  const Index B = static_cast<Index>(order.size());
  batch.conditions.resize(kPlanConditions, batch.steps * B);
  for (Index b = 0; b < B; ++b) {
    const Sample& s = data.samples[static_cast<std::size_t>(order[static_cast<std::size_t>(b)])];
    const Matrix<float>& u = data.conditions[static_cast<std::size_t>(s.motion)];
    for (Index t = 0; t < batch.steps; ++t)
      batch.conditions.col(t * B + b) = u.col(std::min<Index>(t + 1, u.cols() - 1));
  }
}

void fill_batch(const SplitData& data, std::span<const std::int32_t> order, Index steps,
                TrainingBatch<float>& batch) {
  const Index B = static_cast<Index>(order.size());
  const Index F = data.motions.front().rows();
  batch.steps = steps;
  batch.sentences.clear();
  batch.poses.resize(F, steps * B);
  for (Index b = 0; b < B; ++b) {
    const Sample& s = data.samples[static_cast<std::size_t>(order[static_cast<std::size_t>(b)])];
    batch.sentences.push_back(data.sentences[static_cast<std::size_t>(s.sentence)]);
    const Matrix<float>& motion = data.motions[static_cast<std::size_t>(s.motion)];
    for (Index t = 0; t < steps; ++t) batch.poses.col(t * B + b) = motion.col(s.first_frame + t);
  }
}

// Chunks of this many batches are sorted by length (group_by_length).
constexpr std::size_t kLengthSortBatches = 20;

void group_by_length(const SplitData& data, std::size_t batch_size, std::mt19937_64& rng,
                     std::vector<std::int32_t>& order) {
  const auto frames = [&](std::int32_t i) {
    const Sample& s = data.samples[static_cast<std::size_t>(i)];
    return data.motions[static_cast<std::size_t>(s.motion)].cols();
  };
  const std::size_t chunk = batch_size * kLengthSortBatches;
  for (std::size_t begin = 0; begin < order.size(); begin += chunk) {
    const auto first = order.begin() + static_cast<std::ptrdiff_t>(begin);
    const auto last =
        order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), begin + chunk));
    std::stable_sort(first, last,
                     [&](std::int32_t a, std::int32_t b) { return frames(a) < frames(b); });
  }
  std::vector<std::vector<std::int32_t>> batches;
  for (std::size_t begin = 0; begin < order.size(); begin += batch_size) {
    batches.emplace_back(
        order.begin() + static_cast<std::ptrdiff_t>(begin),
        order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), begin + batch_size)));
  }
  seeded_shuffle(batches, rng);
  order.clear();
  for (const std::vector<std::int32_t>& b : batches) order.insert(order.end(), b.begin(), b.end());
}

}  // namespace jl2p::model
