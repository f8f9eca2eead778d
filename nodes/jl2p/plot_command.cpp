// `jl2p plot trajectory MOTION... --out x.png`: top-view root trajectories of motion files
// (one column each), the single-motion form of the paper's Fig. 3. The drawing lives in jl2p_viz.
#include <filesystem>
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/utf8.hpp"
#include "jl2p/viz/trajectory_grid.hpp"

namespace jl2p::cli {
namespace {

struct PlotTrajectoryArgs {
  std::vector<std::string> motions;
  std::string out;
  std::string label;
  bool force = false;
};

void run_plot_trajectory(const PlotTrajectoryArgs& args) {
  const Overwrite overwrite = args.force ? Overwrite::kReplace : Overwrite::kRefuse;
  check_output_file(args.out, overwrite);  // before reading every motion
  check_utf8(args.label, "--label");       // drawn as text: it must be text
  std::vector<std::string> titles;
  std::vector<Motion> row;
  for (const std::string& path : args.motions) {
    titles.push_back(std::filesystem::path(path).filename().string());
    row.push_back(read_motion_file(path));
  }
  viz::write_trajectory_grid(args.out, titles, {args.label}, {row}, overwrite);
  std::cout << "wrote " << args.out << "\n";
}

}  // namespace

void register_plot_command(CommandRegistry& registry) {
  CLI::App& group = registry.add_group("plot", "Draw pictures of motions (PNG, SVG or PDF)");
  auto args = std::make_shared<PlotTrajectoryArgs>();
  CLI::App& app = registry.add(
      "trajectory",
      "Top view of the root's path on the floor (x-z plane, mm), start and end marked; one "
      "column per motion",
      [args] { run_plot_trajectory(*args); }, &group);
  app.add_option("motions", args->motions, "Motion files: .csv, .json or .bvh (KIT skeleton)")
      ->required();
  app.add_option("--out", args->out, "Picture: .png, .svg or .pdf")->required();
  app.add_option("--label", args->label, "Row label drawn left of the paths (e.g. the model)");
  app.add_flag("--force", args->force, "Replace the picture if it exists");
}

}  // namespace jl2p::cli
