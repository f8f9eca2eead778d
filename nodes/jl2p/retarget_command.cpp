// `jl2p retarget MOTION --robot R --out TRAJ [--hardware HW.yaml]`: a human motion
// (motion_input.hpp) to a robot joint trajectory (.csv, .json) within the robot's limits, or
// within the tighter of those and a hardware config's, plus optionally the LAFAN1-style layout
// for floating-base humanoids. The logic lives in jl2p_retarget.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "command_registry.hpp"
#include "interrupt.hpp"
#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/lafan_export.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/retarget/start_pose.hpp"
#include "jl2p/run/session.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/progress.hpp"
#include "jl2p/util/stop_signal.hpp"
#include "jl2p/util/text.hpp"
#include "motion_input.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {
namespace {

struct RetargetArgs {
  std::string motion;
  std::string robot;
  std::string hardware;  // a hardware config: plan within its limits too
  std::string out;
  std::string lafan;
  double lafan_fps = kLafanFps;
  std::string start_pose = "rest";  // a .csv/.yaml file of joint values, or "rest"
  std::optional<double> rate_hz;    // Hz; the motion's frame rate when not given
  bool degrees = false;
  bool positions_only = false;
  bool driven_only = false;  // leave out the virtual joints of a moving base (on with --hardware)
  FitFlags fit;              // no sentence: auto fits by time
  MotionInputArgs input;
  bool force = false;
};

void print_report(const Mapping& mapping, const RetargetResult& r, const RetargetArgs& args,
                  const std::string& limits) {
  const JointTrajectory& t = r.trajectory;
  std::cout << limits << "\n";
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
  Mapping mapping = load_mapping(resolve_robot_mapping(args.robot, "--robot"));
  std::string limits = limits_used_text(*mapping.ik_model, *mapping.ik_model, "");
  std::optional<double> hardware_rate_hz;
  if (!args.hardware.empty()) {
    const hw::HardwareConfig hardware = hw::load_hardware_for_robot(
        args.hardware, robot_joint_limits(*mapping.robot), mapping.robot->name());
    // The file is for this hardware: every joint it moves needs a servo.
    for (const std::string& joint : mapping.robot->dof_names()) {
      if (std::find(hardware.joint_names.begin(), hardware.joint_names.end(), joint) ==
          hardware.joint_names.end()) {
        throw InputError(args.hardware, "joint '" + joint + "' of robot '" + mapping.robot->name() +
                                            "' has no entry under joints: no servo would "
                                            "drive it");
      }
    }
    limits = run::plan_within_hardware(mapping, hardware, args.hardware);
    hardware_rate_hz = hardware.executor.rate_hz;
  }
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
  // With --hardware, at its control rate unless asked otherwise: it then plays the steps exactly.
  options.rate_hz = args.rate_hz.value_or(hardware_rate_hz.value_or(0.0));
  options.fit = parse_fit_mode(args.fit.resolved(), "--fit");
  if (args.start_pose != "rest") options.start_pose = load_start_pose(args.start_pose, mapping);
  std::cout << "retargeting " << motion.frame_count() << " frames at " << motion.fps() << " Hz to "
            << mapping.ik_model->name() << std::endl;  // flushed: the user sees the work start
  // A long retarget shows its progress, and Ctrl-C stops it in any phase (IK, resampling,
  // writing): exit 130, nothing written. The scope ends after the last file's last row; a
  // signal during its final flush to disk lets that file finish.
  const StopScope signals;
  const std::string frames = std::to_string(motion.frame_count()) + " frames";
  bool stopped_in_ik = false;
  const RetargetResult result = [&] {
    ProgressBar bar("retarget", static_cast<std::size_t>(motion.frame_count()));
    options.on_frame = [&](std::size_t done, std::size_t total) {
      bar.set_total(total);
      bar.advance();
      if (stop_requested()) {
        stopped_in_ik = true;
        // `done` of `total` IK solves (two per frame with time scaling).
        throw_interrupted("retargeting of " + frames + " stopped after " + std::to_string(done) +
                          " of " + std::to_string(total) + " IK solves; nothing written");
      }
    };
    try {
      return retarget_motion(mapping, motion, args.motion, options);
    } catch (const Interrupted&) {
      if (stopped_in_ik) throw;
      throw_interrupted("retargeting of " + frames + " stopped while resampling; nothing written");
    }
  }();
  const AngleUnit unit = args.degrees ? AngleUnit::kDegrees : AngleUnit::kRadians;
  const TrajectoryFileOptions file = args.positions_only
                                         ? TrajectoryFileOptions::positions_only(unit)
                                         : TrajectoryFileOptions{.angle_unit = unit};
  // The robot's own joints only: what a controller drives (a moving base's virtual joints,
  // base_x, ..., are where the robot walks to, which no servo does).
  const std::vector<std::string> own = mapping.robot->dof_names();
  const bool driven_only = (args.driven_only || !args.hardware.empty()) &&
                           own.size() < result.trajectory.joint_names.size();
  const std::optional<JointTrajectory> driven =
      driven_only ? std::optional(result.trajectory.select_joints(own, args.out)) : std::nullopt;
  try {
    // Both files are written, then both committed: an interruption leaves neither.
    std::optional<AtomicFile> lafan_file;
    if (!args.lafan.empty()) {
      lafan_file.emplace(args.lafan, overwrite);
      write_lafan_file(*lafan_file, result.ik.trajectory, args.lafan_fps);
    }
    AtomicFile out_file(args.out, overwrite);
    write_trajectory_file(out_file, driven ? *driven : result.trajectory, file);
    stop_point("writing");
    if (lafan_file) lafan_file->commit();
    out_file.commit();
  } catch (const Interrupted&) {
    throw_interrupted("retargeting of " + frames + " stopped while writing; nothing written");
  }
  print_report(mapping, result, args, limits);
  if (driven_only) {
    std::vector<std::string> left_out;
    for (const std::string& name : result.trajectory.joint_names) {
      if (std::find(own.begin(), own.end(), name) == own.end()) left_out.push_back(name);
    }
    std::cout << "left out of " << args.out << ": " << join(left_out)
              << " (the virtual joints of the moving base; "
              << (args.hardware.empty() ? "--driven-only" : "--hardware") << ")\n";
  }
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
  app.add_option("--hardware", args->hardware,
                 "Hardware config (config/hardware/*.yaml): plan within the tighter of its limits "
                 "and the robot's, at its control rate unless --rate; a real backend needs an "
                 "entry for every movable joint of the robot");
  app.add_option("--out", args->out, "Output trajectory: .csv or .json")->required();
  app.add_option("--rate", args->rate_hz,
                 "Output rate in Hz, 1 to 2000 (default: the hardware's control rate with "
                 "--hardware, else the motion's frame rate)")
      ->check(number_in(1.0, kMaxRateHz, "Hz"));
  app.add_flag("--degrees", args->degrees, "Write revolute joints in degrees (default radians)");
  app.add_flag("--driven-only", args->driven_only,
               "Leave the virtual joints of a moving base (base_x, ...) out of --out, as "
               "--hardware does (--lafan keeps them)");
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
  add_fit_option(app, args->fit);
  app.add_flag("--force", args->force, "Replace output files that exist");
}

}  // namespace jl2p::cli
