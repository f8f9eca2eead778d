// The sentence path of `jl2p run` and jl2p_node: command received -> JointTrajectory ready to
// publish (model loaded): generate a 4 s motion, retarget it to the 11-DOF upper body at the
// control rate (200 Hz), and, where ROS is installed, build and serialise the
// trajectory_msgs/JointTrajectory the node publishes. Target: < 50 ms. Also the resident
// memory of a session (model, robot, sim hardware) as a counter.
//
// The model: models/jl2p_procedural.jl2pmodel when it exists, else an untrained one of hidden
// size 256 (the motion means nothing, the work is the same size). C++17 where ROS is found
// (its message headers do not compile as C++20): this file sees jl2p only via jl2p/run/service.hpp.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "jl2p/run/service.hpp"
#include "run_test_model.hpp"
#ifdef JL2P_HAVE_ROS
#include <ros/serialization.h>

#include "ros_messages.hpp"
#endif

namespace {

double resident_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

// Before any session exists: what the process (benchmark library, loaded code) holds anyway.
const double g_rss_at_start_mb = resident_mb();

std::string model_path() {
  const std::string shipped = std::string(JL2P_SOURCE_DIR) + "/models/jl2p_procedural.jl2pmodel";
  if (std::filesystem::exists(shipped)) return shipped;
  const std::string untrained =
      (std::filesystem::temp_directory_path() / "jl2p_bench_run_untrained.jl2pmodel").string();
  jl2p::run::write_untrained_model(untrained, 256, 1);
  return untrained;
}

void BM_CommandToTrajectory(benchmark::State& state) {
  jl2p::run::RunSettings settings;
  settings.robot = "upper_body_11dof";
  settings.hardware = std::string(JL2P_SOURCE_DIR) + "/config/hardware/sim.yaml";
  settings.model = model_path();
  settings.seconds = 4.0;
  settings.dry_run = true;
  jl2p::run::RunService service(settings);
  service.load_model();
  const char* sentences[] = {"a person walks forward, then waves with the right hand",
                             "a person waves", "someone turns left slowly"};
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    const jl2p::run::PlannedCommand plan = service.plan_sentence(sentences[i++ % 3], "command");
#ifdef JL2P_HAVE_ROS
    const trajectory_msgs::JointTrajectory msg =
        jl2p::ros_node::to_trajectory_msg(plan, ros::Time(0), "world");
    const ros::SerializedMessage bytes = ros::serialization::serializeMessage(msg);
    benchmark::DoNotOptimize(bytes.num_bytes);
#endif
    points = plan.times_s.size();
    benchmark::DoNotOptimize(points);
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["session_rss_mb"] = resident_mb();
  state.counters["session_added_mb"] = resident_mb() - g_rss_at_start_mb;
  state.SetLabel(settings.model.find("untrained") != std::string::npos
                     ? "untrained model, hidden 256"
                     : "shipped model");
}
BENCHMARK(BM_CommandToTrajectory)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
