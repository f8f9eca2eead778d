// Retargeting throughput on one core: human motion frames per second through retarget_motion
// for the example robots, on procedural human motions (arm wave, walking), with the keypoint
// error reached (median and 95th percentile, mm, position targets) and the time scale. Targets:
// 5,000 frames/s for the 11-DOF upper body, 2,000 frames/s for the 20-DOF humanoid (26 with its
// floating base). `ceres_iterations` is the mean per frame, summed over the active-set rounds of
// IkSolver::solve.
//
//   build-release/bench/jl2p_bench_retarget --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "human_motion.hpp"
#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/retarget/retarget.hpp"

namespace jl2p {
namespace {

const std::filesystem::path kRobots = std::filesystem::path(JL2P_CONFIG_DIR) / "robots";

enum class Pipeline {
  kNow,       // retarget_motion as shipped: rigid bones, time scaling (an IK path solve, then
              // the solve under the limits), damping
  kPrevious,  // the pipeline before the fidelity work (commit 961da72): one solve at the human's
              // timing, no damping
};

// Retargets the whole motion per iteration (a fresh solver: its construction is part of the
// cost). frames_per_s counts the human motion's frames.
void retarget_frames(benchmark::State& state, const std::string& robot, const Motion& motion,
                     Pipeline pipeline = Pipeline::kNow) {
  Mapping mapping = load_mapping(kRobots / (robot + "_mapping.yaml"));
  RetargetOptions options;
  if (pipeline == Pipeline::kPrevious) {
    mapping.ik.damping_weight = 0.0;
    mapping.ik.singular_damping = 0.0;
    options.rigid_bones = false;
    options.fit = FitMode::kNone;
  }
  RetargetResult result;
  for (auto _ : state) {
    result = retarget_motion(mapping, motion, "bench", options);
    benchmark::DoNotOptimize(result.trajectory.positions.data());
  }
  state.counters["ceres_iterations"] = result.ik.mean_iterations;
  const auto errors = sorted_position_errors_mm(mapping, result.ik);
  state.SetItemsProcessed(state.iterations() * motion.frame_count());
  state.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * motion.frame_count()), benchmark::Counter::kIsRate);
  state.counters["median_mm"] = quantile(errors, 0.5);
  state.counters["p95_mm"] = quantile(errors, 0.95);
  state.counters["unreachable"] = static_cast<double>(result.ik.unreachable_frames.size());
  state.counters["time_scale"] = result.time_scale;
}

void BM_UpperBody11Dof_Wave(benchmark::State& state) {
  retarget_frames(state, "upper_body_11dof", testing::arm_wave(10.0, 30.0));
}
void BM_UpperBody11Dof_Walk(benchmark::State& state) {
  retarget_frames(state, "upper_body_11dof", testing::walk(10.0, 30.0, 1000.0, 0.3));
}
void BM_Humanoid20Dof_Walk(benchmark::State& state) {
  retarget_frames(state, "humanoid_20dof", testing::walk(10.0, 30.0, 1000.0, 0.3));
}
void BM_Humanoid20Dof_Walk_Previous(benchmark::State& state) {
  retarget_frames(state, "humanoid_20dof", testing::walk(10.0, 30.0, 1000.0, 0.3),
                  Pipeline::kPrevious);
}
void BM_Humanoid20Dof_Wave(benchmark::State& state) {
  retarget_frames(state, "humanoid_20dof", testing::arm_wave(10.0, 30.0));
}
void BM_So100_Wave(benchmark::State& state) {
  retarget_frames(state, "so100_arm", testing::arm_wave(10.0, 30.0));
}

// Forward kinematics alone (doubles), the inner loop of every IK evaluation.
void BM_ForwardKinematics_Humanoid(benchmark::State& state) {
  const Mapping mapping = load_mapping(kRobots / "humanoid_20dof_mapping.yaml");
  KinematicsWorkspace<double> ws(*mapping.ik_model);
  const Eigen::VectorXd q = mapping.ik_model->rest_pose();
  for (auto _ : state) {
    forward_kinematics(*mapping.ik_model, q.data(), ws);
    benchmark::DoNotOptimize(ws.link_translation.back().data());
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_UpperBody11Dof_Wave)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UpperBody11Dof_Walk)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Humanoid20Dof_Walk)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Humanoid20Dof_Walk_Previous)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Humanoid20Dof_Wave)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_So100_Wave)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForwardKinematics_Humanoid);

}  // namespace
}  // namespace jl2p

BENCHMARK_MAIN();
