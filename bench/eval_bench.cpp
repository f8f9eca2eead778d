// `jl2p eval` costs besides generation: the position-error metrics of one sample (APE per
// joint, PCK at 21 thresholds, APE-over-time sums) and the command-following check per label
// kind of one sample (one clause, and two clauses with every split frame tried).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/eval/command_following.hpp"
#include "jl2p/eval/metrics.hpp"

namespace {

// The first `count` samples of a seed whose meaning has `clauses` clauses.
std::vector<jl2p::SynthSample> samples_with(std::size_t clauses, std::size_t count) {
  std::vector<jl2p::SynthSample> samples;
  for (std::uint64_t i = 0; samples.size() < count; ++i) {
    jl2p::SynthSample sample = jl2p::synth_sample(3, i, 12.5);
    if (sample.text.stated.clauses.size() == clauses) samples.push_back(std::move(sample));
  }
  return samples;
}

// Motion with every joint 30 mm off (as a generated one would be).
jl2p::Motion offset(const jl2p::Motion& motion) {
  jl2p::Motion moved = motion;
  moved.positions().array() += 30.0 / std::sqrt(3.0);
  return moved;
}

void BM_PositionErrorsAdd(benchmark::State& state) {
  const auto samples = samples_with(1, 32);
  std::vector<jl2p::Motion> generated;
  std::int64_t frames = 0;
  for (const auto& sample : samples) {
    generated.push_back(offset(sample.motion.motion));
    frames += sample.motion.motion.frame_count();
  }
  for (auto _ : state) {
    jl2p::eval::PositionErrors errors;
    for (std::size_t i = 0; i < samples.size(); ++i)
      errors.add(samples[i].motion.motion, generated[i], "bench");
    benchmark::DoNotOptimize(errors.ape_mm(jl2p::eval::table1_groups().front()));
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<std::int64_t>(samples.size()));  // samples/s
  state.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PositionErrorsAdd)->Unit(benchmark::kMicrosecond);

void BM_CommandFollowing(benchmark::State& state) {
  const auto samples = samples_with(static_cast<std::size_t>(state.range(0)), 16);
  for (auto _ : state) {
    jl2p::eval::CommandFollowing following;
    for (const auto& sample : samples) following.add(sample.motion.motion, sample.text.stated);
    benchmark::DoNotOptimize(following.overall().passed);
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<std::int64_t>(samples.size()));  // samples/s
}
BENCHMARK(BM_CommandFollowing)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
