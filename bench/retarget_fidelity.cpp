// jl2p_retarget_fidelity [--model FILE] [--robots DIR] [--baseline-robots DIR] [--seconds S]
//                        [--held-out]
//
// The retargeting fidelity measures (retarget/tests/fidelity_measures.hpp) over 8 sentences
// of the shipped model, per robot and sentence: the worst redundant-yaw excess, the still limbs'
// worst joint range and velocity share, unreachable frames, the p95 keypoint error of the reached
// frames, the time scale, and the retargeting speed. --baseline-robots DIR measures the same
// with the mappings in DIR, the previous pipeline (no rigid bones, no time scaling, no damping)
// beside it; bench/retarget_fidelity.sh fills DIR from an older commit. --held-out measures 8
// other sentences, which the shipped mappings were not tuned on.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "fidelity_measures.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/util/error.hpp"

namespace {

using namespace jl2p;

struct Totals {
  double worst_yaw = 0, worst_still_range = 0, worst_still_share = 0, worst_excess = 0,
         worst_p95 = 0;
  int frames = 0, unreachable = 0;
  double seconds = 0;
};

void run(const std::vector<std::string>& sentences, const std::vector<Motion>& motions,
         const std::filesystem::path& robots, bool baseline, const char* label) {
  std::printf("\n== %s (%s)\n", label, robots.c_str());
  std::printf("%-17s %-36s %8s %-16s %8s %8s %-16s %8s %-16s %9s %8s %6s\n", "robot", "sentence",
              "yaw+deg", "(joint)", "still", "v-share", "(joint)", "excess", "(joint)", "unreach",
              "p95 mm", "scale");
  for (const testing::FidelitySpec& spec : testing::fidelity_specs()) {
    Mapping mapping = load_mapping(robots / (spec.robot + "_mapping.yaml"));
    RetargetOptions options;
    if (baseline) {
      mapping.ik.damping_weight = 0.0;
      mapping.ik.singular_damping = 0.0;
      options.rigid_bones = false;
      options.fit = FitMode::kNone;
    }
    Totals totals;
    for (const int s : spec.sentences) {
      const Motion& motion = motions[static_cast<std::size_t>(s)];
      const auto start = std::chrono::steady_clock::now();
      const RetargetResult r = retarget_motion(mapping, motion, "sentence", options);
      totals.seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const testing::FidelityMeasures m = testing::measure_fidelity(spec, mapping, r);
      std::printf("%-17s %-36s %8.1f %-16s %8.1f %7.0f%% %-16s %8.1f %-16s %4d/%-4d %8.1f %6.2f\n",
                  spec.robot.c_str(), sentences[static_cast<std::size_t>(s)].c_str(),
                  m.worst_yaw_excess_deg, m.worst_yaw_joint.c_str(), m.worst_still_range_deg,
                  100.0 * m.worst_still_velocity_share, m.worst_still_joint.c_str(),
                  m.worst_still_excess_deg, m.worst_excess_joint.c_str(), m.unreachable_frames,
                  m.frames, m.p95_error_mm, m.time_scale);
      totals.worst_excess = std::max(totals.worst_excess, m.worst_still_excess_deg);
      totals.worst_yaw = std::max(totals.worst_yaw, m.worst_yaw_excess_deg);
      totals.worst_still_range = std::max(totals.worst_still_range, m.worst_still_range_deg);
      totals.worst_still_share = std::max(totals.worst_still_share, m.worst_still_velocity_share);
      totals.worst_p95 = std::max(totals.worst_p95, m.p95_error_mm);
      totals.frames += m.frames;
      totals.unreachable += m.unreachable_frames;
    }
    std::printf(
        "%-17s worst: yaw excess %.1f deg; still limbs %.1f deg, %.0f%% of v-limit, %.1f deg "
        "beyond the person's own; unreachable %d of %d frames (%.1f%%); p95 %.1f mm; %.0f "
        "frames/s\n",
        spec.robot.c_str(), totals.worst_yaw, totals.worst_still_range,
        100.0 * totals.worst_still_share, totals.worst_excess, totals.unreachable, totals.frames,
        100.0 * totals.unreachable / std::max(totals.frames, 1), totals.worst_p95,
        totals.frames / std::max(totals.seconds, 1e-9));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Retargeting fidelity over 8 sentences of the shipped model");
  std::string model_path = "models/jl2p_procedural.jl2pmodel";
  std::string robots = "config/robots";
  std::string baseline_robots;
  double seconds = 4.0;
  bool held_out = false;
  app.add_option("--model", model_path, "Model file")->capture_default_str();
  app.add_option("--robots", robots, "Folder of the mappings measured")->capture_default_str();
  app.add_option("--baseline-robots", baseline_robots,
                 "Folder of baseline mappings, run with the previous pipeline");
  app.add_option("--seconds", seconds,
                 "Length of each generated motion; 0: the model's own (a plan model's plan)")
      ->capture_default_str();
  app.add_flag("--held-out", held_out, "Measure the sentences the mappings were not tuned on");
  CLI11_PARSE(app, argc, argv);
  try {
    const model::TrainedModel model = model::TrainedModel::load(model_path);
    model::TextToMotion generator(model);
    const std::vector<std::string>& sentences =
        held_out ? testing::held_out_fidelity_sentences() : testing::fidelity_sentences();
    const std::vector<Motion> motions = model::motions_of(generator.generate(
        sentences, seconds > 0.0 ? std::optional<double>(seconds) : std::nullopt));
    if (!baseline_robots.empty()) run(sentences, motions, baseline_robots, true, "baseline");
    run(sentences, motions, robots, false, "now");
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
