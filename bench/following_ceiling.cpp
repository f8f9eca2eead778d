// jl2p_following_ceiling --data DIR [--split test|compositional] [--limit N] [--realisations K,...]
//                         [--variation varied|canonical]
//
// How much command following a deterministic sentence -> motion regressor (JL2P) can reach on a
// procedural corpus at its loss optimum. A sentence leaves much of its motion unsaid: the
// subject, the idle before the action, which foot leads, the phase and rate of a wave, the number
// of steps when none is stated. A deterministic model sees only the sentence and the first
// (standing) frame, so the best it can output, frame by frame in feature space, is the mean of
// the motions the sentence stands for (L2 loss) or their median (L1; Smooth L1 lies between).
//
// For each motion of the split with a meaning, its stated meaning is animated K times with fresh
// subjects; what the meaning leaves unstated is drawn by data::animate's defaults, which differ
// in places from the corpus's own draws (synth.cpp fills a full meaning first: e.g. an unstated
// walking speed is sometimes slow or fast there, always normal here), so the figure is an
// estimate of the ceiling, not its exact value. Each realisation is turned into
// features, and the per-frame, per-feature mean and median over the K taken (as long as the
// motion of the split; a shorter realisation holds its last frame). Both are judged by the
// command-following checker against the stated meaning, as `jl2p eval` judges a model. "one
// realisation" is the check of a single animated motion (cut to the same length): the checker's
// agreement with the corpus, near 100%.
//
// The median is the upper one of the two middle values for an even K. The median over a small K
// is itself noisy (a random draw keeps some detail), so the figure
// falls as K grows towards the true median; report several K. --variation canonical animates
// as `jl2p data synth --variation canonical` does (use it with a corpus made that way).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "jl2p/checker/checker.hpp"
#include "jl2p/corpus/procedural.hpp"
#include "jl2p/data/dataset.hpp"
#include "jl2p/eval/evaluate.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/util/error.hpp"

namespace {

using jl2p::FeatureMatrix;
using jl2p::Meaning;

struct Tallies {
  int motions = 0, mean = 0, median = 0, one = 0;
};

// Per-frame mean and median over `realisations`, each `frames` long (a shorter one holds its
// last frame).
void frame_statistics(const std::vector<FeatureMatrix>& realisations, Eigen::Index frames,
                      FeatureMatrix& mean, FeatureMatrix& median) {
  const Eigen::Index columns = realisations.front().cols();
  mean.setZero(frames, columns);
  median.setZero(frames, columns);
  std::vector<double> values(realisations.size());
  for (Eigen::Index f = 0; f < frames; ++f) {
    for (Eigen::Index c = 0; c < columns; ++c) {
      for (std::size_t k = 0; k < realisations.size(); ++k) {
        const FeatureMatrix& r = realisations[k];
        values[k] = r(std::min(f, r.rows() - 1), c);
      }
      double sum = 0;
      for (const double v : values) sum += v;
      mean(f, c) = sum / static_cast<double>(values.size());
      const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
      std::nth_element(values.begin(), middle, values.end());
      median(f, c) = *middle;
    }
  }
}

Tallies measure_ceiling(const jl2p::DatasetSplit& split, int realisations, std::size_t limit,
                        std::uint64_t seed, jl2p::Variation variation) {
  Tallies tallies;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> height(1550, 1950);  // the corpus's subjects, mm
  std::vector<FeatureMatrix> features;
  FeatureMatrix mean, median;
  for (std::size_t m = 0; m < split.motions.size(); ++m) {
    if (limit > 0 && static_cast<std::size_t>(tallies.motions) >= limit) break;
    if (!split.motions[m].meaning) continue;
    const Meaning& meaning = *split.motions[m].meaning;
    features.clear();
    for (int k = 0; k < realisations; ++k) {
      const jl2p::BodyShape body = jl2p::make_body(height(rng), rng);
      features.push_back(
          jl2p::motion_to_features(jl2p::animate(meaning, body, split.fps, rng, variation).motion));
    }
    const auto frames = static_cast<Eigen::Index>(split.motions[m].frame_count);
    frame_statistics(features, frames, mean, median);
    const FeatureMatrix one = features.front().topRows(std::min(frames, features.front().rows()));
    ++tallies.motions;
    tallies.mean +=
        jl2p::check_meaning(jl2p::features_to_motion(mean, split.fps), meaning).satisfied;
    tallies.median +=
        jl2p::check_meaning(jl2p::features_to_motion(median, split.fps), meaning).satisfied;
    tallies.one += jl2p::check_meaning(jl2p::features_to_motion(one, split.fps), meaning).satisfied;
  }
  return tallies;
}

double percent(int part, int whole) {
  return whole == 0 ? 0.0 : 100.0 * part / whole;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Command following of the loss-optimal deterministic regressor (per-frame mean / median of K "
      "realisations)"};
  std::string data, split_name = "test";
  std::size_t limit = 500;
  std::vector<int> counts = {16, 64};
  std::uint64_t seed = 7;
  jl2p::Variation variation = jl2p::Variation::kVaried;
  app.add_option("--data", data, "Procedural corpus folder (jl2p data synth)")->required();
  app.add_option("--split", split_name, "Split: test, compositional or val");
  app.add_option("--limit", limit, "Motions to measure (0 = all)");
  app.add_option("--realisations", counts, "K values, e.g. 16,64")
      ->delimiter(',')
      ->check(CLI::Range(1, 4096));
  app.add_option("--seed", seed, "Seed of the realisations");
  app.add_option("--variation", variation,
                 "How the corpus was made: varied or canonical (jl2p data synth --variation)")
      ->transform(CLI::CheckedTransformer(jl2p::variation_names()));
  CLI11_PARSE(app, argc, argv);
  try {
    const jl2p::DatasetSplit split =
        jl2p::DatasetSplit::load(jl2p::eval::split_file(data, split_name));
    std::printf(
        "split %s of %s: command following of the per-frame mean / median of K realisations of "
        "each stated meaning\n",
        split.name.c_str(), data.c_str());
    std::printf("%6s %8s %8s %8s %16s\n", "K", "motions", "mean", "median", "one realisation");
    for (const int k : counts) {
      const Tallies t = measure_ceiling(split, k, limit, seed, variation);
      std::printf("%6d %8d %7.1f%% %7.1f%% %15.1f%%\n", k, t.motions, percent(t.mean, t.motions),
                  percent(t.median, t.motions), percent(t.one, t.motions));
    }
  } catch (const std::exception& e) {
    std::cerr << "jl2p_following_ceiling: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
