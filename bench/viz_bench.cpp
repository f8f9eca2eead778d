// Picture and page writing on one core: a contact sheet (8 key frames, PNG), a 3 x 4 Fig. 3
// trajectory grid (PNG), a line plot (PNG), and the viewer page of a 10 s motion with and
// without the retargeted 11-DOF upper body (FK of every step, JSON, page text). The files go
// to a temporary directory. None of this is on a real-time path; the figures say how long a
// user waits for `jl2p render` and `jl2p plot` beyond their inputs.
//
//   build-release/bench/jl2p_bench_viz --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "human_motion.hpp"
#include "jl2p/viz/contact_sheet.hpp"
#include "jl2p/viz/plot.hpp"
#include "jl2p/viz/trajectory_grid.hpp"
#include "jl2p/viz/viewer.hpp"

namespace jl2p {
namespace {

const std::filesystem::path kRobots = std::filesystem::path(JL2P_CONFIG_DIR) / "robots";

// A directory of this run's files, removed when the program ends.
struct BenchDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("jl2p-viz-bench-" + std::to_string(::getpid()));
  BenchDir() { std::filesystem::create_directories(path); }
  ~BenchDir() { std::filesystem::remove_all(path); }
};

std::filesystem::path bench_file(const std::string& name) {
  static const BenchDir dir;
  return dir.path / name;
}

void BM_ContactSheetPng(benchmark::State& state) {
  const Motion walk = testing::walk(10.0, 12.5);
  const auto out = bench_file("sheet.png");
  viz::ContactSheetOptions options;
  options.title = "a person walks forward";
  for (auto _ : state) viz::write_contact_sheet(out, walk, "bench", options, Overwrite::kReplace);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(out));
}
BENCHMARK(BM_ContactSheetPng)->Unit(benchmark::kMillisecond);

void BM_TrajectoryGridPng(benchmark::State& state) {
  const Motion walk = testing::walk(10.0, 12.5, 1000.0, 0.3);
  const std::vector<std::string> columns = {"walk", "turn", "walk slowly", "circle"};
  const std::vector<std::string> rows = {"JL2P", "Lin et al.", "ground truth"};
  const std::vector<std::vector<Motion>> grid(3, std::vector<Motion>(4, walk));
  const auto out = bench_file("grid.png");
  for (auto _ : state) viz::write_trajectory_grid(out, columns, rows, grid, Overwrite::kReplace);
}
BENCHMARK(BM_TrajectoryGridPng)->Unit(benchmark::kMillisecond);

void BM_LinePlotPng(benchmark::State& state) {
  viz::LinePlot plot{"APE over time", "time (s)", "APE (mm)", {}};
  for (int s = 0; s < 10; ++s) {
    viz::Series series{"part " + std::to_string(s), {}, {}};
    for (int i = 0; i < 200; ++i) {
      series.x.push_back(i * 0.08);
      series.y.push_back(50 + s * 5 + 10 * std::sin(i * 0.05 * (s + 1)));
    }
    plot.series.push_back(series);
  }
  const auto out = bench_file("plot.png");
  for (auto _ : state) viz::write_line_plot(out, plot, Overwrite::kReplace);
}
BENCHMARK(BM_LinePlotPng)->Unit(benchmark::kMillisecond);

void BM_ViewerPageHumanOnly(benchmark::State& state) {
  const viz::ViewerScene scene{"walk", testing::walk(10.0, 12.5), std::nullopt};
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string page = viz::viewer_html(scene, "bench");
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_ViewerPageHumanOnly)->Unit(benchmark::kMillisecond);

// The robot part alone (retargeting itself is measured in jl2p_bench_retarget): FK of every
// step and the page with the robot's frames and joint plots.
void BM_ViewerPageWithRobot(benchmark::State& state) {
  const Mapping mapping = load_mapping(kRobots / "upper_body_11dof_mapping.yaml");
  const Motion wave = testing::arm_wave(10.0, 12.5);
  const RetargetResult result = retarget_motion(mapping, wave, "bench");
  std::size_t bytes = 0;
  for (auto _ : state) {
    viz::ViewerScene scene{"wave", wave, viz::animate_robot(mapping, result)};
    const std::string page = viz::viewer_html(scene, "bench");
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["steps"] = static_cast<double>(result.ik.trajectory.step_count());
}
BENCHMARK(BM_ViewerPageWithRobot)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace jl2p

BENCHMARK_MAIN();
