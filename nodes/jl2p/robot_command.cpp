// `jl2p robot urdf ROBOT [--out F.urdf]`: a robot (a shipped robot's name or a .yaml/.urdf
// file) as URDF, for robot_state_publisher and RViz; `jl2p robot list`: the shipped robots.
// The writing lives in jl2p_retarget (urdf_export.hpp).
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/retarget/urdf_export.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p::cli {
namespace {

struct RobotUrdfArgs {
  std::string robot;
  std::string out;  // empty: standard output
  bool force = false;
};

void run_robot_urdf(const RobotUrdfArgs& args) {
  const Overwrite overwrite = args.force ? Overwrite::kReplace : Overwrite::kRefuse;
  if (!args.out.empty()) check_output_file(args.out, overwrite);
  const RobotModel model = load_robot_model_or_name(args.robot, "robot");
  if (args.out.empty()) {
    write_robot_urdf(std::cout, model);
    return;
  }
  write_file_atomically(args.out, overwrite,
                        [&](std::ostream& out) { write_robot_urdf(out, model); });
  std::cout << "wrote " << args.out << " (" << model.name() << ", " << model.dof_count()
            << " joints)\n";
}

}  // namespace

void register_robot_command(CommandRegistry& registry) {
  CLI::App& group = registry.add_group("robot", "Inspect and export robot descriptions");
  auto args = std::make_shared<RobotUrdfArgs>();
  CLI::App& app = registry.add(
      "urdf",
      "Write a robot as URDF (joints, limits, stick visuals), e.g. for robot_state_publisher",
      [args] { run_robot_urdf(*args); }, &group);
  app.add_option("robot", args->robot, "A shipped robot's name or a robot file (.yaml, .urdf)")
      ->required();
  app.add_option("--out", args->out, "Output .urdf (default: standard output)");
  app.add_flag("--force", args->force, "Replace the output file if it exists");
  registry.add(
      "list", "The shipped robots, one name per line",
      [] {
        const std::vector<std::string> names = known_robots();
        if (names.empty()) {  // an installed jl2p without its share folder, say
          throw RuntimeError("robot list", "no robots found in " + describe_robot_search_dirs());
        }
        for (const std::string& name : names) std::cout << name << "\n";
      },
      &group);
}

}  // namespace jl2p::cli
