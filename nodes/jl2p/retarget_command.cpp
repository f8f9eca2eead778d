// `jl2p retarget MOTION --robot R --out TRAJ`: a human motion (motion_input.hpp) to a robot
// joint trajectory (.csv, .json) within the robot's limits, plus optionally the LAFAN1-style
// layout for floating-base humanoids. The logic lives in jl2p_retarget.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "command_registry.hpp"
#include "interrupt.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/lafan_export.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/retarget/start_pose.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/progress.hpp"
#include "motion_input.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {
namespace {

struct RetargetArgs {
  std::string motion;
  std::string robot;
  std::string out;
  std::string lafan;
  double lafan_fps = kLafanFps;
  std::string start_pose = "rest";  // a .csv/.yaml file of joint values, or "rest"
  std::optional<double> rate_hz;    // Hz; the motion's frame rate when not given
  bool degrees = false;
  bool positions_only = false;
  std::string time_scaling = "auto";
  MotionInputArgs input;
  bool force = false;
};

void print_report(const Mapping& mapping, const RetargetResult& r, const RetargetArgs& args) {
  const JointTrajectory& t = r.trajectory;
  std::cout << std::fixed << std::setprecision(1);
  std::cout << "robot " << mapping.ik_model->name() << ": " << t.joint_count() << " joints, "
            << t.step_count() << " steps, " << t.duration_s() << " s from the "
            << (args.start_pose == "rest" ? "rest pose" : "start pose " + args.start_pose)
            << " (ramp in " << r.ik.ramp_steps - 1 << " and braking " << r.ik.braking_steps
            << " motion-rate steps)\n";
  std::cout.unsetf(std::ios::floatfield);
  print_fidelity(std::cout, summarise_fidelity(mapping, r));
  std::cout << "wrote " << args.out;
  if (!args.lafan.empty())
    std::cout << " and " << args.lafan << " (LAFAN1 layout at " << format_number(args.lafan_fps)
              << " fps)";
  std::cout << "\n";
}

void run_retarget(const RetargetArgs& args) {
  check_trajectory_file_type(args.out);
  check_distinct_outputs({{"--out", args.out}, {"--lafan", args.lafan}});
  const Mapping mapping = load_mapping(resolve_robot_mapping(args.robot, "--robot"));
  if (!args.lafan.empty() && mapping.base != BaseMotion::kFloating) {
    throw InputError("--lafan", "the LAFAN layout needs a floating-base humanoid; robot '" +
                                    mapping.ik_model->name() + "' has a " +
                                    (mapping.base == BaseMotion::kFixed ? "fixed" : "planar") +
                                    " base");
  }
  const Motion motion = read_motion_file(args.motion, motion_read_options(args.input));
  const Overwrite overwrite = args.force ? Overwrite::kReplace : Overwrite::kRefuse;
  // Refuse before the work when an output exists and --force was not given.
  for (const auto& path : {args.out, args.lafan}) {
    if (!path.empty()) check_output_file(path, overwrite);
  }
  RetargetOptions options;
  options.rate_hz = args.rate_hz.value_or(0.0);
  options.time_scaling = parse_time_scaling_mode(args.time_scaling, "--time-scaling");
  if (args.start_pose != "rest") options.start_pose = load_start_pose(args.start_pose, mapping);
  std::cout << "retargeting " << motion.frame_count() << " frames at " << motion.fps() << " Hz to "
            << mapping.ik_model->name() << std::endl;  // flushed: the user sees the work start
  // A long retarget shows its progress, and Ctrl-C stops it (exit 130, nothing written).
  const RetargetResult result = [&] {
    const StopOnSignal signals;
    ProgressBar bar("retarget", static_cast<std::size_t>(motion.frame_count()));
    options.on_frame = [&](std::size_t done, std::size_t total) {
      bar.set_total(total);
      bar.advance();
      if (StopOnSignal::stop_requested()) {
        // `done` of `total` IK solves (two per frame with time scaling).
        throw_interrupted("retargeting of " + std::to_string(motion.frame_count()) +
                          " frames stopped after " + std::to_string(done) + " of " +
                          std::to_string(total) + " IK solves; nothing written");
      }
    };
    return retarget_motion(mapping, motion, args.motion, options);
  }();
  const AngleUnit unit = args.degrees ? AngleUnit::kDegrees : AngleUnit::kRadians;
  const TrajectoryFileOptions file = args.positions_only
                                         ? TrajectoryFileOptions::positions_only(unit)
                                         : TrajectoryFileOptions{.angle_unit = unit};
  if (!args.lafan.empty())
    write_lafan_file(args.lafan, result.ik.trajectory, args.lafan_fps, overwrite);
  write_trajectory_file(args.out, result.trajectory, file, overwrite);
  print_report(mapping, result, args);
}

}  // namespace

void register_retarget_command(CommandRegistry& registry) {
  auto args = std::make_shared<RetargetArgs>();
  CLI::App& app = registry.add(
      "retarget", "Turn a human motion into a robot joint trajectory within the robot's limits",
      [args] { run_retarget(*args); });
  app.add_option("motion", args->motion, std::string("Human motion: ") + kMotionFormats)
      ->required();
  add_motion_input_options(app, args->input);
  app.add_option("--robot", args->robot,
                 "Robot name (config/robots/NAME_mapping.yaml) or a mapping .yaml file")
      ->required();
  app.add_option("--out", args->out, "Output trajectory: .csv or .json")->required();
  app.add_option("--rate", args->rate_hz,
                 "Output rate in Hz, 1 to 2000 (default: the motion's frame rate)")
      ->check(number_in(1.0, kMaxRateHz, "Hz"));
  app.add_flag("--degrees", args->degrees, "Write revolute joints in degrees (default radians)");
  app.add_flag("--positions-only", args->positions_only,
               "Write positions only (default: positions, velocities and accelerations)");
  app.add_option("--lafan", args->lafan,
                 "Also write the headerless LAFAN1-style CSV (floating-base humanoids)");
  app.add_option("--lafan-fps", args->lafan_fps, "Frame rate of the --lafan file, 1 to 2000")
      ->capture_default_str()
      ->check(number_in(1.0, kMaxRateHz, "fps"));
  app.add_option("--start-pose", args->start_pose,
                 "Pose the robot starts from: 'rest' (default) or a one-row .csv / a .yaml map "
                 "of joint name to value (radians, metres); the trajectory ramps from it into "
                 "the motion within limits");
  add_time_scaling_option(app, args->time_scaling);
  app.add_flag("--force", args->force, "Replace output files that exist");
}

}  // namespace jl2p::cli
