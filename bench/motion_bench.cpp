// Hot paths of the motion layer: positions <-> JL2P features (every dataset build and every
// generated motion), BVH export, and the MMM forward kinematics of the KIT-ML importer.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/motion/bvh.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/util/error.hpp"

namespace {

// A 10 s synthetic walk-and-turn at 100 Hz (1000 frames).
const jl2p::Motion& long_motion() {
  static const jl2p::Motion motion = [] {
    std::mt19937_64 rng(4);
    const jl2p::BodyShape body = jl2p::make_body(1750, rng);
    jl2p::Meaning meaning;
    meaning.clauses.push_back({jl2p::Action::kWalk, jl2p::Direction::kForward, jl2p::Speed::kNormal,
                               12, jl2p::Side::kNone, 0, jl2p::Rotation::kNone});
    meaning.clauses.push_back({jl2p::Action::kCircle, jl2p::Direction::kNone, jl2p::Speed::kNone, 0,
                               jl2p::Side::kNone, 360, jl2p::Rotation::kClockwise});
    return jl2p::animate(meaning, body, 100.0, rng).motion;
  }();
  return motion;
}

void BM_MotionToFeatures(benchmark::State& state) {
  const jl2p::Motion& motion = long_motion();
  for (auto _ : state) benchmark::DoNotOptimize(jl2p::motion_to_features(motion).data());
  state.SetItemsProcessed(state.iterations() * motion.frame_count());
}
BENCHMARK(BM_MotionToFeatures)->Unit(benchmark::kMillisecond);

void BM_FeaturesToMotion(benchmark::State& state) {
  const jl2p::Motion& motion = long_motion();
  const jl2p::FeatureMatrix features = jl2p::motion_to_features(motion);
  for (auto _ : state)
    benchmark::DoNotOptimize(jl2p::features_to_motion(features, motion.fps()).positions().data());
  state.SetItemsProcessed(state.iterations() * motion.frame_count());
}
BENCHMARK(BM_FeaturesToMotion)->Unit(benchmark::kMillisecond);

void BM_BvhExport(benchmark::State& state) {
  const jl2p::Motion& motion = long_motion();
  for (auto _ : state) {
    std::ostringstream out;
    benchmark::DoNotOptimize(jl2p::write_motion_bvh(out, motion).max_error_mm);
  }
  state.SetItemsProcessed(state.iterations() * motion.frame_count());
}
BENCHMARK(BM_BvhExport)->Unit(benchmark::kMillisecond);

// KIT-ML 00001 (378 frames): parse the MMM XML and run FK to the 21 joints. Needs the shared data.
void BM_KitMmmImport(benchmark::State& state) {
  const char* shared = std::getenv("JL2P_SHARED_DATA");
  const std::filesystem::path data = shared != nullptr ? shared : "../shared/data";
  if (!std::filesystem::exists(data / "kit-ml/00001_mmm.xml")) {
    state.SkipWithError("set JL2P_SHARED_DATA to ../shared/data");
    return;
  }
  const jl2p::MmmModel model = jl2p::load_mmm_model(data / "kit-ml/mmm_reference_model.xml");
  for (auto _ : state) {
    const jl2p::MmmMotion mmm = jl2p::load_mmm_motion(data / "kit-ml/00001_mmm.xml");
    benchmark::DoNotOptimize(
        jl2p::kit_motion_from_mmm(model, mmm, jl2p::KitScale::kSubjectHeight, "00001")
            .positions()
            .data());
  }
  state.SetItemsProcessed(state.iterations() * 378);
}
BENCHMARK(BM_KitMmmImport)->Unit(benchmark::kMillisecond);

}  // namespace

// A hostile BVH: 200,000 joints nested one in the next (the reader must stay linear in the
// joint count: it was quadratic, 80 s). Parsed until it fails for want of the KIT joints.
void BM_BvhDeepHierarchy(benchmark::State& state) {
  const int joints = static_cast<int>(state.range(0));
  std::ostringstream text;
  text << "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
  for (int j = 0; j < joints; ++j)
    text << "JOINT j" << j << "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n";
  text << "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int j = 0; j <= joints; ++j) text << "}\n";
  text << "MOTION\nFrames: 1\nFrame Time: 0.01\n";
  for (int c = 0; c < joints + 3; ++c) text << "0 ";
  text << "\n";
  const std::string bvh = text.str();
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(jl2p::parse_motion_bvh(bvh, "deep.bvh").frame_count());
    } catch (const jl2p::InputError&) {
      // expected: no KIT joint in it
    }
  }
}
BENCHMARK(BM_BvhDeepHierarchy)->Arg(20000)->Arg(200000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
