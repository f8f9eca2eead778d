// `jl2p plot trajectory MOTION... --out x.png`: top-view root trajectories of motion files
// (one column each), the single-motion form of the paper's Fig. 3.
// `jl2p plot joints TRAJ --out x.png`: each joint of a robot trajectory against time with its
// limits. The drawing lives in jl2p_viz.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/mapping.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/retarget/robot_model.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/utf8.hpp"
#include "jl2p/viz/joint_plot.hpp"
#include "jl2p/viz/trajectory_grid.hpp"
#include "motion_input.hpp"

namespace jl2p::cli {
namespace {

struct PlotTrajectoryArgs {
  std::vector<std::string> motions;
  std::string out;
  std::string label;
  MotionInputArgs input;
  bool force = false;
};

void run_plot_trajectory(const PlotTrajectoryArgs& args) {
  const Overwrite overwrite = args.force ? Overwrite::kReplace : Overwrite::kRefuse;
  check_output_file(args.out, overwrite);  // before reading every motion
  check_utf8(args.label, "--label");       // drawn as text: it must be text
  std::vector<std::string> titles;
  std::vector<Motion> row;
  const MotionReadOptions read = motion_read_options(args.input);
  for (const std::string& path : args.motions) {
    titles.push_back(std::filesystem::path(path).filename().string());
    row.push_back(read_motion_file(path, read));
  }
  viz::write_trajectory_grid(args.out, titles, {args.label}, {row}, overwrite);
  std::cout << "wrote " << args.out << "\n";
}

struct PlotJointsArgs {
  std::string trajectory;
  std::string out;
  std::string robot;                // limits from this robot instead of the file's
  std::vector<std::string> joints;  // empty: every joint
  bool force = false;
};

// The limits of `robot`'s joints in the trajectory's order: a shipped robot's name stands for
// the robot with its moving base (base_x, ...: the joints `retarget` writes), a file for the
// robot it describes. InputError naming --robot for a trajectory joint the robot does not have.
std::vector<JointLimits> limits_from_robot(const JointTrajectory& t, const std::string& robot) {
  // A trajectory `retarget` wrote for a moving robot holds its base's joints too.
  const RobotModel model = load_robot_model_or_name(robot, "--robot", BaseJoints::kIncluded);
  const std::vector<RobotJointLimits> known = robot_joint_limits(model);
  std::vector<JointLimits> limits;
  for (const auto& name : t.joint_names) {
    const auto it = std::find_if(known.begin(), known.end(),
                                 [&](const RobotJointLimits& r) { return r.name == name; });
    if (it == known.end()) {
      throw InputError(
          "--robot",
          "joint '" + name + "' of the trajectory is not a joint of robot '" + model.name() + "'");
    }
    limits.push_back(it->limits);
  }
  return limits;
}

void run_plot_joints(const PlotJointsArgs& args) {
  const Overwrite overwrite = args.force ? Overwrite::kReplace : Overwrite::kRefuse;
  check_output_file(args.out, overwrite);  // before reading anything
  JointTrajectory trajectory = read_trajectory_file(args.trajectory);
  if (!args.joints.empty()) trajectory = trajectory.select_joints(args.joints, "--joints");
  const std::vector<JointLimits> limits =
      args.robot.empty() ? std::vector<JointLimits>{} : limits_from_robot(trajectory, args.robot);
  viz::write_joint_plot(args.out, trajectory, limits,
                        std::filesystem::path(args.trajectory).filename().string(), overwrite);
  std::cout << "wrote " << args.out << " (" << trajectory.joint_count() << " joints)\n";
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
  app.add_option("motions", args->motions, std::string("Motion files: ") + kMotionFormats)
      ->required();
  add_motion_input_options(app, args->input);
  app.add_option("--out", args->out, "Picture: .png, .svg or .pdf")->required();
  app.add_option("--label", args->label, "Row label drawn left of the paths (e.g. the model)");
  app.add_flag("--force", args->force, "Replace the picture if it exists");

  auto joints = std::make_shared<PlotJointsArgs>();
  CLI::App& joints_app = registry.add(
      "joints",
      "Each joint of a robot trajectory against time: position, velocity and acceleration "
      "with the joint's limits (deg for revolute joints, m for prismatic)",
      [joints] { run_plot_joints(*joints); }, &group);
  joints_app.add_option("trajectory", joints->trajectory, "Joint trajectory: .csv or .json")
      ->required();
  joints_app.add_option("--out", joints->out, "Picture: .png, .svg or .pdf")->required();
  joints_app.add_option("--robot", joints->robot,
                        "Draw this robot's limits (a shipped robot's name or a robot file); "
                        "default: the limits in the file (JSON), else none");
  joints_app.add_option("--joints", joints->joints, "Only these joints, in this order (a,b,c)")
      ->delimiter(',');
  joints_app.add_flag("--force", joints->force, "Replace the picture if it exists");
}

}  // namespace jl2p::cli
