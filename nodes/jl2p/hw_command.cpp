// `jl2p hw check` and `jl2p hw run`: a hardware config (config/hardware/*.yaml) checked against
// the bus, and a joint trajectory (.csv or .json) played on it, or on the sim with --dry-run.
// The logic lives in jl2p_hw (hardware_session.hpp).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include "command_registry.hpp"
#include "interrupt.hpp"
#include "jl2p/hw/execution_log.hpp"
#include "jl2p/hw/execution_summary.hpp"
#include "jl2p/hw/hardware_session.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/stop_signal.hpp"
#include "jl2p/util/text.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {
namespace {

struct HwArgs {
  std::string hardware;
  std::string robot;
  std::string trajectory;
  std::string log;
  std::optional<double> rate_hz;
  bool allow_limiting = false;
  bool dry_run = false;
  bool force = false;
};

// The hardware config as `jl2p run` reads it: with --robot, a sim config simulates the robot's
// own joints (lending its settings) and a real backend must name robot joints; without
// --hardware, the sim of the robot's own joints.
hw::HardwareConfig load_config(const HwArgs& args) {
  if (args.robot.empty()) {
    if (args.hardware.empty()) {
      throw InputError("--hardware",
                       "is required without --robot (or give --robot to play on "
                       "the sim of that robot's own joints)");
    }
    return hw::load_hardware_config(args.hardware);
  }
  const RobotModel robot = load_robot_model_or_name(args.robot, "--robot");
  const std::vector<RobotJointLimits> limits = robot_joint_limits(robot);
  if (args.hardware.empty()) return hw::simulated_robot(limits, robot.name());
  return hw::load_hardware_for_robot(args.hardware, limits, robot.name());
}

// A trajectory exported with the virtual joints of the robot's moving base (base_x, ...: what
// `jl2p retarget` writes for a walking robot), which no hardware joint drives: played without
// them, with one warning.
JointTrajectory without_virtual_base_joints(const JointTrajectory& trajectory, const HwArgs& args) {
  if (args.robot.empty()) return trajectory;
  const RobotModel moving = load_robot_model_or_name(args.robot, "--robot", BaseJoints::kIncluded);
  const RobotModel fixed = load_robot_model_or_name(args.robot, "--robot");
  std::vector<std::string> kept, dropped;
  for (const std::string& name : trajectory.joint_names)
    (moving.find_dof(name) && !fixed.find_dof(name) ? dropped : kept).push_back(name);
  if (dropped.empty()) return trajectory;
  log_warn(args.trajectory, ": playing it without ", join(dropped),
           ", the virtual joints of the moving base of robot '", fixed.name(),
           "', which no hardware joint drives");
  return trajectory.select_joints(kept, args.trajectory);
}

void run_check(const HwArgs& args) {
  const hw::HardwareConfig config = load_config(args);
  const hw::HardwareCheck check = hw::check_hardware(config, args.dry_run);
  std::cout << "hardware: " << check.backend << " (" << config.joint_names.size() << " joints"
            << (args.dry_run ? ", dry run on the sim" : "") << ")\n";
  if (!check.joints.empty()) {
    std::cout << std::left << std::setw(20) << "joint" << std::right << std::setw(12) << "rad"
              << std::setw(10) << "deg" << std::setw(12) << "rad/s"
              << "  limits (rad)\n";
  }
  for (const hw::JointReading& j : check.joints) {
    std::cout << std::left << std::setw(20) << j.name << std::right << std::setw(12)
              << format_fixed(j.position, 4) << std::setw(10)
              << format_fixed(j.position * 180.0 / std::numbers::pi, 2) << std::setw(12)
              << (j.velocity ? format_fixed(*j.velocity, 3) : std::string("-")) << "  ["
              << format_fixed(j.limits.lower, 3) << ", " << format_fixed(j.limits.upper, 3) << "]"
              << (j.within_limits ? "" : "  OUTSIDE LIMITS") << "\n";
  }
  if (!check.ok) throw RuntimeError(check.message);
}

void run_run(const HwArgs& args) {
  hw::HardwareConfig config = load_config(args);
  if (args.rate_hz) {
    config.executor.rate_hz = *args.rate_hz;
    config.executor.validate("--rate");
  }
  config.executor.allow_limiting = config.executor.allow_limiting || args.allow_limiting;
  if (!args.log.empty())
    check_output_file(args.log, args.force ? Overwrite::kReplace : Overwrite::kRefuse);
  const JointTrajectory trajectory =
      without_virtual_base_joints(read_trajectory_file(args.trajectory), args);
  // Streamed as the motion plays: the record of a fault, a stop or a crash too.
  std::optional<hw::ExecutionLogFile> log_file;
  if (!args.log.empty())
    log_file.emplace(args.log, args.force ? Overwrite::kReplace : Overwrite::kRefuse);
  // Ctrl-C while the motion plays: the executor brakes within the limits, then exit 130. Only
  // around the motion: afterwards a signal ends the process as usual.
  const hw::SessionReport report = [&] {
    const StopScope signals;
    std::cout << "playing " << args.trajectory << ": " << trajectory.step_count() << " steps, "
              << format_fixed(trajectory.duration_s(), 2) << " s on "
              << (args.dry_run              ? "the sim (dry run)"
                  : config.backend == "sim" ? "the sim"
                                            : "the hardware")
              << std::endl;  // flushed: on screen before anything moves
    return hw::play_trajectory(config, trajectory, args.dry_run, &stop_flag(),
                               log_file ? &*log_file : nullptr);
  }();
  const hw::ExecutionReport& r = report.execution;
  std::cout << "backend: " << report.backend << (args.dry_run ? " (dry run)" : "") << "\n"
            << "outcome: " << hw::to_string(r.outcome) << ": " << r.message << "\n"
            << "cycles: " << r.cycles << " at " << config.executor.rate_hz << " Hz (achieved "
            << format_fixed(r.achieved_rate_hz(), 2)
            << " Hz), deadline misses: " << r.deadline_misses
            << ", longest cycle: " << format_fixed(r.max_cycle_work_s * 1e6, 1) << " us\n"
            << "max tracking error: " << format_fixed(r.max_tracking_error, 4) << " rad\n";
  hw::print_joint_peaks(std::cout, r.joints);
  std::cout << "within velocity and acceleration limits: " << (r.within_limits() ? "yes" : "NO")
            << "; commands limited: " << r.limited_commands
            << ", position-clamped: " << r.position_clamped_commands << "\n"
            << (r.deactivation_failure.empty()
                    ? std::string("hardware left inactive") +
                          (report.state_before_close == hw::LifecycleState::kActive
                               ? " (it held its last position, then was switched off as the "
                                 "session ended)"
                               : "")
                    : hw::drives_may_be_enabled(report.backend, r.deactivation_failure))
            << "\n";
  std::cout.flush();  // the outcome is on screen even if finishing the log fails (a full disk)
  if (log_file) {
    log_file->finish(r);
    std::cout << "wrote " << args.log << " (" << log_file->rows() << " rows)\n";
  }
  if (!r.deactivation_failure.empty()) {  // above an interruption: the operator must act
    throw RuntimeError(report.backend,
                       "the drives may still be enabled (the torque-off was not "
                       "confirmed: " +
                           r.deactivation_failure + ")");
  }
  if (r.outcome == hw::ExecutionOutcome::kStopRequested) throw_interrupted();
  // Every report message names the joint or the bus at fault.
  if (!r.completed()) throw RuntimeError(r.message);
}

}  // namespace

void register_hw_command(CommandRegistry& registry) {
  CLI::App& group = registry.add_group("hw", "Check the hardware and play trajectories on it");
  auto args = std::make_shared<HwArgs>();

  CLI::App& check = registry.add(
      "check", "Configure the hardware of a config (nothing moves) and print every joint",
      [args] { run_check(*args); }, &group);
  check.add_option("--hardware", args->hardware,
                   "Hardware config (config/hardware/*.yaml; default with --robot: the sim of "
                   "the robot's own joints)");
  check.add_option("--robot", args->robot,
                   "Robot whose joints and limits to match: a shipped robot's name or a robot file "
                   "(.yaml, .urdf)");
  check.add_flag("--dry-run", args->dry_run, "Check the config on the sim instead of the bus");

  CLI::App& run = registry.add(
      "run", "Play a joint trajectory on the hardware (or the sim with --dry-run), within limits",
      [args] { run_run(*args); }, &group);
  run.add_option("--hardware", args->hardware,
                 "Hardware config (config/hardware/*.yaml; default with --robot: the sim of the "
                 "robot's own joints)");
  run.add_option("--trajectory", args->trajectory, "Joint trajectory: .csv or .json (radians)")
      ->required();
  run.add_option("--robot", args->robot,
                 "Robot whose joints and limits to match: a shipped robot's name or a robot file "
                 "(.yaml, .urdf)");
  run.add_option("--log", args->log,
                 "Write the execution log (CSV: commanded and measured per joint)");
  run.add_option("--rate", args->rate_hz,
                 "Control rate in Hz, 10 to 2000 (default: the config's executor.rate_hz)")
      ->check(number_in(hw::ExecutorConfig::kMinRateHz, hw::ExecutorConfig::kMaxRateHz, "Hz"));
  run.add_flag(
      "--allow-limiting", args->allow_limiting,
      "Play a trajectory the limits cannot follow, slowed within them (default: refuse it)");
  run.add_flag("--dry-run", args->dry_run,
               "Run on the sim, faster than real time and deterministic (no bus, no GPIO)");
  run.add_flag("--force", args->force, "Replace the log file if it exists");
}

}  // namespace jl2p::cli
