// The corpus's two budgets (bench/RESULTS.md): generating 10k synthetic samples in under a minute
// on 2 cores, and loading the whole 10k corpus into training tensors in under 2 s. Plus the cost of
// one sample and of the command-following checker.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>

#include "jl2p/checker/checker.hpp"
#include "jl2p/corpus/corpus.hpp"
#include "jl2p/corpus/synth.hpp"

namespace {

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("jl2p-bench-" + std::to_string(::getpid()) + "-" + name);
}

// One sample: meaning, sentence, animation at 12.5 Hz.
void BM_SynthSample(benchmark::State& state) {
  std::uint64_t index = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(jl2p::synth_sample(1, index++, 12.5).motion.motion.frame_count());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SynthSample)->Unit(benchmark::kMicrosecond);

// `jl2p data synth --count N --threads 2`: samples, features, every file written.
void BM_SynthCorpus(benchmark::State& state) {
  const auto dir = scratch("synth");
  for (auto _ : state) {
    jl2p::write_synthetic_corpus(dir, static_cast<std::uint64_t>(state.range(0)), 1, {}, 2,
                                 jl2p::Overwrite::kReplace);
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_SynthCorpus)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// Every split of a 10k corpus into memory (checked: CRC, counts, indices, finite features).
void BM_LoadCorpus(benchmark::State& state) {
  const auto dir = scratch("load");
  jl2p::write_synthetic_corpus(dir, static_cast<std::uint64_t>(state.range(0)), 2, {}, 2,
                               jl2p::Overwrite::kReplace);
  std::size_t frames = 0;
  for (auto _ : state) {
    frames = 0;
    for (const char* split : {"train", "val", "test", "test_compositional"}) {
      const jl2p::DatasetSplit loaded =
          jl2p::DatasetSplit::load(dir / (std::string(split) + ".jl2pds"));
      frames += loaded.frame_count();
    }
    benchmark::DoNotOptimize(frames);
  }
  std::filesystem::remove_all(dir);
  state.counters["frames"] = static_cast<double>(frames);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LoadCorpus)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The checker on one ground-truth sample (two-clause samples search every split frame).
void BM_CheckMeaning(benchmark::State& state) {
  std::vector<jl2p::SynthSample> samples;
  for (std::uint64_t i = 0; i < 64; ++i) samples.push_back(jl2p::synth_sample(3, i, 12.5));
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& s = samples[k++ % samples.size()];
    benchmark::DoNotOptimize(jl2p::check_meaning(s.motion.motion, s.text.stated).satisfied);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CheckMeaning)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
