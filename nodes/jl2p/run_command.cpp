// `jl2p run "SENTENCE" --robot R`: generate a motion from the sentence, retarget it to the
// robot within its limits, execute it (on the sim by default) and print what was executed.
// Also from a motion file (--motion) or a trajectory file (--trajectory), one sentence per line
// on standard input (--stdin), or as a standalone launch file says (--launch). Ctrl-C brakes
// the robot to a stop within its limits and exits 130. The logic lives in jl2p_run
// (run/include/jl2p/run/session.hpp).
#include <atomic>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "command_registry.hpp"
#include "interrupt.hpp"
#include "jl2p/hw/execution_log.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/run/launch.hpp"
#include "jl2p/run/session.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/stop_signal.hpp"
#include "jl2p/viz/file_names.hpp"
#include "jl2p/viz/viewer.hpp"
#ifdef JL2P_HAVE_ROSBAG
#include "run_bag.hpp"
#endif
#include "jl2p/run/defaults.hpp"
#include "jl2p/util/data_dir.hpp"
#include "motion_input.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {
namespace {

struct RunArgs {
  std::string sentence;
  std::string motion;
  std::string trajectory;
  std::string robot;
  std::string hardware;  // empty: the sim of the robot's own joints
  std::string model = shipped_file(run::kDefaultModelFile).string();
  std::optional<double> seconds;  // nothing: the model's own
  bool dry_run = false;
  bool allow_limiting = false;
  FitFlags fit;
  bool no_execute = false;
  MotionInputArgs motion_input;
  std::string csv;
  bool positions_only = false;
  std::string log;
  std::string bag;
  std::string render;
  std::string plan;  // what a plan model understood, as JSON
  bool from_stdin = false;
  std::string launch;
  bool force = false;
  bool force_command = false;
};

constexpr const char* kNoRosbag =
    "this jl2p was built without librosbag (install librosbag-dev, then rebuild)";

// `path` for the n-th of several commands: run.csv -> run-2.csv (n = 0: `path` itself).
std::string numbered(const std::string& path, int n) {
  if (path.empty() || n == 0) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + std::to_string(n) + p.extension().string()))
      .string();
}

void refuse_existing(const std::string& path, bool force) {
  if (!path.empty()) check_output_file(path, force ? Overwrite::kReplace : Overwrite::kRefuse);
}

void print_plan(const run::Plan& plan, const Mapping& mapping) {
  std::cout << std::fixed << std::setprecision(1);
  if (!plan.text.empty()) std::cout << plan.source << ": \"" << plan.text << "\"\n";
  if (plan.human) {
    std::cout << "motion: " << plan.human->frame_count() << " frames at " << plan.human->fps()
              << " Hz (" << std::setprecision(2) << plan.human->duration_s() << " s)";
    if (!plan.text.empty())
      std::cout << ", generated in " << std::setprecision(1) << plan.generate_s * 1e3 << " ms";
    std::cout << ", retargeted in " << std::setprecision(1) << plan.retarget_s * 1e3 << " ms\n";
  }
  const JointTrajectory& t = plan.trajectory;
  std::cout << "trajectory: " << t.joint_count() << " joints, " << t.step_count() << " steps, "
            << std::setprecision(2) << t.duration_s() << " s\n";
  std::cout.unsetf(std::ios::floatfield);
  if (plan.retarget) print_fidelity(std::cout, summarise_fidelity(mapping, *plan.retarget));
}

// The run as a rosbag (nodes/ros/run_bag.hpp): the plan, and the measured joint states of the
// execution when there was one (`log` null: plan only).
void write_bag(const std::string& path, const run::Plan& plan, const run::RunSession& session,
               const hw::ExecutionLog* log) {
#ifdef JL2P_HAVE_ROSBAG
  ros_node::MeasuredJointStates states;
  if (log != nullptr) {
    states.joint_names = log->joint_names;
    states.times_s = log->times_s;
    const std::size_t n = log->joint_names.size();
    for (std::size_t r = 0; r < log->rows(); ++r) {
      const auto first = log->measured.begin() + static_cast<std::ptrdiff_t>(r * n);
      states.positions.emplace_back(first, first + static_cast<std::ptrdiff_t>(n));
    }
    states.velocities = ros_node::differentiated_velocities(states);
  }
  ros_node::write_run_bag(
      path, run::to_planned_command(std::make_shared<run::Plan>(plan), session.mapping()), states);
  std::cout << "wrote " << path << " (" << states.times_s.size() << " joint states)\n";
  if (log != nullptr && log->dropped_rows > 0) {
    log_warn(path, ": /joint_states holds the first ", states.times_s.size(),
             " control cycles; the last ", log->dropped_rows, " are not in the bag (see --log)");
  }
#else
  (void)path, (void)plan, (void)session, (void)log;
  throw InputError("--bag", kNoRosbag);
#endif
}

// One command from plan to summary. Returns false when the execution did not complete.
bool run_one(run::RunSession& session, const RunArgs& args,
             const std::function<run::Plan()>& make_plan, int index) {
  const std::string csv = numbered(args.csv, index);
  const std::string log = numbered(args.log, index);
  const std::string render = numbered(args.render, index);
  const std::string bag = numbered(args.bag, index);
  const std::string plan_file = numbered(args.plan, index);
  refuse_existing(plan_file, args.force);
  refuse_existing(csv, args.force);
  refuse_existing(log, args.force);
  refuse_existing(render, args.force);
  refuse_existing(bag, args.force);
  const Overwrite overwrite = args.force ? Overwrite::kReplace : Overwrite::kRefuse;
  const run::Plan plan = make_plan();
  if (!plan_file.empty() && plan.plan_json.empty()) {
    throw InputError("--plan",
                     std::string("only a sentence read by a plan model has a plan (this is ") +
                         (plan.text.empty() ? "a file" : "not a plan model") + ")");
  }
  print_plan(plan, session.mapping());
  if (!plan_file.empty()) {
    write_file_atomically(plan_file, overwrite, [&](std::ostream& o) { o << plan.plan_json; });
    std::cout << "wrote " << plan_file << "\n";
  }
  if (!csv.empty()) {
    // Positions, velocities and accelerations; a --trajectory file is written back with what
    // it had.
    const JointTrajectory& t = plan.trajectory;
    TrajectoryFileOptions file = TrajectoryFileOptions::positions_only();
    file.include_velocities = !args.positions_only && t.velocities.size() > 0;
    file.include_accelerations = !args.positions_only && t.accelerations.size() > 0;
    write_trajectory_file(csv, t, file, overwrite);
    std::cout << "wrote " << csv << "\n";
  }
  if (!render.empty()) {
    if (!plan.human || !plan.retarget) {
      throw InputError("--render",
                       "needs a human motion: give a sentence or --motion, not --trajectory");
    }
    viz::ViewerScene scene{plan.text.empty() ? plan.source : plan.text, *plan.human,
                           viz::animate_robot(session.mapping(), *plan.retarget)};
    viz::write_viewer_html(render, scene, plan.source, overwrite);
    std::cout << "wrote " << render << "\n";
  }
  if (args.no_execute) {
    if (!bag.empty()) write_bag(bag, plan, session, nullptr);
    return true;
  }
  std::cout.flush();  // the plan is on screen (or in the pipe) before anything moves
  if (stop_requested()) throw_interrupted();
  // Streamed as the motion plays: the record of a fault, a stop or a crash too.
  std::optional<hw::ExecutionLogFile> log_file;
  if (!log.empty()) log_file.emplace(log, overwrite);
  // With a bag, the rows are also kept for its joint states.
  hw::RecordingLogSink recorder(log_file ? &*log_file : nullptr);
  hw::ExecutionLogSink* sink = nullptr;
  if (!bag.empty()) {
    sink = &recorder;
  } else if (log_file) {
    sink = &*log_file;
  }
  const hw::ExecutionReport report = session.execute(plan, &stop_flag(), sink);
  hw::print_execution_summary(std::cout, session.summarise(report), plan.undriven);
  std::cout.flush();  // the outcome is on screen even if finishing the log fails (a full disk)
  if (log_file) {
    log_file->finish(report);
    std::cout << "wrote " << log << " (" << log_file->rows() << " rows)\n";
  }
  if (!bag.empty()) write_bag(bag, plan, session, &recorder.log());
  std::cout.flush();
  if (!report.deactivation_failure.empty()) {  // no next sentence, whatever stopped this one
    throw RuntimeError(session.backend(),
                       "the drives may still be enabled (the torque-off was "
                       "not confirmed: " +
                           report.deactivation_failure + ")");
  }
  if (report.outcome == hw::ExecutionOutcome::kStopRequested) throw_interrupted();
  return report.completed();
}

// Runs sentences one after the other; a bad one is reported and skipped. Throws at the end
// (RuntimeError) when any failed; an interruption ends at once.
void run_sentences(run::RunSession& session, const RunArgs& args,
                   const std::function<std::optional<std::string>()>& next_sentence) {
  int index = 0;
  int failed = 0;
  while (const std::optional<std::string> sentence = next_sentence()) {
    if (sentence->find_first_not_of(" \t\r") == std::string::npos) continue;  // blank line
    ++index;
    const std::string source = "sentence " + std::to_string(index);
    try {
      const bool ok = run_one(
          session, args, [&] { return session.plan_sentence(*sentence, source); }, index);
      if (!ok) ++failed;
    } catch (const Error& e) {
      if (e.exit_code() == ExitCode::kInterrupted) throw;
      std::cerr << "jl2p: error: " << e.what() << " (skipped)\n";
      ++failed;
    }
  }
  if (stop_requested()) throw_interrupted();
  if (failed > 0) {
    throw RuntimeError(
        "run", std::to_string(failed) + " of " + std::to_string(index) + " sentences failed");
  }
}

void run_run(RunArgs args, const CLI::App& app) {
  std::optional<std::vector<std::string>> launch_sentences;
  if (!args.launch.empty()) {
    const run::LaunchFile launch = run::load_launch_file(args.launch);
    // The launch file's values, unless given on the command line.
    const auto given = [&](const char* option) { return app.get_option(option)->count() > 0; };
    const run::RunSettings& file = launch.parameters.session;
    if (!given("--robot")) args.robot = file.robot;
    if (!given("--hardware")) args.hardware = file.hardware;
    if (!given("--model")) args.model = file.model;
    if (!given("--seconds")) args.seconds = file.seconds;
    if (args.fit.fit.empty() && args.fit.time_scaling.empty()) args.fit.fit = file.fit;
    args.allow_limiting = args.allow_limiting || file.allow_limiting;
    args.force_command = args.force_command || file.play_refused;
    if (!launch.parameters.execute) args.no_execute = true;
    launch_sentences = launch.sentences;
    if (!launch_sentences) args.from_stdin = true;
  }
  const int inputs = (args.sentence.empty() ? 0 : 1) + (args.motion.empty() ? 0 : 1) +
                     (args.trajectory.empty() ? 0 : 1) +
                     (args.from_stdin || launch_sentences ? 1 : 0);
  if (inputs != 1) {
    throw InputError(
        "run",
        "give exactly one input: a sentence, --motion FILE, --trajectory FILE, --stdin "
        "or --launch FILE");
  }
  if (args.robot.empty())
    throw InputError("--robot", "is required (a robot name or mapping .yaml)");
  if (!args.csv.empty()) check_trajectory_file_type(args.csv);
  if (!args.render.empty()) viz::check_viewer_file_name(args.render);
  check_distinct_outputs({{"--csv", args.csv},
                          {"--log", args.log},
                          {"--render", args.render},
                          {"--bag", args.bag},
                          {"--plan", args.plan}});
#ifndef JL2P_HAVE_ROSBAG
  if (!args.bag.empty()) throw InputError("--bag", kNoRosbag);
#endif
  // A bag that exists is refused before anything runs (run_one checks each numbered one).
  refuse_existing(numbered(args.bag, args.from_stdin || !args.launch.empty() ? 1 : 0), args.force);
  if (!args.render.empty() && !args.trajectory.empty()) {
    throw InputError("--render",
                     "needs a human motion: give a sentence or --motion, not --trajectory");
  }

  const StopScope signals;  // Ctrl-C: the executor brakes, then exit 130
  run::RunSettings settings;
  settings.robot = resolve_robot_mapping(args.robot, "--robot").string();  // a name or a file
  settings.hardware = args.hardware;
  settings.model = args.model;
  settings.seconds = args.seconds;
  settings.dry_run = args.dry_run;
  settings.allow_limiting = args.allow_limiting;
  settings.fit = std::string(fit_mode_name(parse_fit_mode(args.fit.resolved(), "--fit")));
  settings.play_refused = args.force_command;
  run::RunSession session(settings);
  // The session's end switches the drives off (they hold between sentences): a failure to is
  // said, whatever else ended the run.
  struct SwitchOffAtTheEnd {
    run::RunSession& session;
    bool said = false;
    void now() {
      said = true;
      if (const hw::HardwareResult off = session.close(); !off) {
        std::cout << hw::drives_may_be_enabled(session.backend(), off.message) << "\n";
        throw RuntimeError(session.backend(),
                           "the drives may still be enabled (the torque-off "
                           "was not confirmed: " +
                               off.message + ")");
      }
    }
    ~SwitchOffAtTheEnd() {
      if (said) return;
      if (const hw::HardwareResult off = session.close(); !off)
        log_warn(hw::drives_may_be_enabled(session.backend(), off.message));
    }
  } switch_off{session};
  std::cout << session.limits_text() << "\n";
  log_debug("robot ", session.mapping().robot->name(), " on ", session.backend(),
            args.dry_run ? " (dry run)" : "", args.no_execute ? " (not executing)" : "");

  bool ok = true;
  if (!args.motion.empty()) {
    ok = run_one(
        session, args,
        [&] {
          return session.plan_motion(
              read_motion_file(args.motion, motion_read_options(args.motion_input)), args.motion);
        },
        0);
  } else if (!args.trajectory.empty()) {
    ok = run_one(
        session, args,
        [&] {
          return session.plan_trajectory(read_trajectory_file(args.trajectory), args.trajectory);
        },
        0);
  } else if (!args.sentence.empty()) {
    ok = run_one(
        session, args, [&] { return session.plan_sentence(args.sentence, "sentence"); }, 0);
  } else if (launch_sentences) {
    session.load_model();  // before the first sentence: a missing model is one error
    std::size_t next = 0;
    run_sentences(session, args, [&]() -> std::optional<std::string> {
      if (next >= launch_sentences->size() || stop_requested()) return std::nullopt;
      return (*launch_sentences)[next++];
    });
  } else {
    session.load_model();  // before the first line: a missing model is an error at once
    std::cerr << "jl2p run: reading sentences from standard input, one per line (Ctrl-D ends)\n";
    run_sentences(session, args, []() -> std::optional<std::string> {
      std::string line;
      if (stop_requested() || !std::getline(std::cin, line)) return std::nullopt;
      return line;
    });
  }
  switch_off.now();
  if (!ok) throw RuntimeError("run", "the execution did not complete (see the summary above)");
}

}  // namespace

void register_run_command(CommandRegistry& registry) {
  auto args = std::make_shared<RunArgs>();
  auto app_of_run = std::make_shared<const CLI::App*>(nullptr);  // set below, read when run
  CLI::App& app = registry.add(
      "run",
      "Sentence to robot: generate, retarget within limits, execute (sim by default), summarise",
      [args, app_of_run] { run_run(*args, **app_of_run); });
  *app_of_run = &app;
  app.add_option("sentence", args->sentence, "What the robot should do, e.g. \"a person waves\"");
  app.add_option("--robot", args->robot,
                 "Robot name (config/robots/NAME_mapping.yaml) or a mapping .yaml");
  app.add_option("--hardware", args->hardware,
                 "Hardware config (config/hardware/*.yaml; default: the sim of the robot's own "
                 "joints)");
  app.add_option("--model", args->model, "Trained model (.jl2pmodel)")->capture_default_str();
  app.add_option("--seconds", args->seconds,
                 "Length of the generated motion, s (default: the model's predicted duration of "
                 "the command; 4 s for a JL2P model)")
      ->check(number_in(0, model::kMaxMotionSeconds, "seconds", true));
  app.add_option("--motion", args->motion,
                 std::string("Play a human motion file instead: ") + kMotionFormats);
  add_motion_input_options(app, args->motion_input);
  app.add_option("--trajectory", args->trajectory,
                 "Play a joint trajectory instead (.csv, .json; rad)");
  app.add_flag("--stdin", args->from_stdin,
               "Read sentences from standard input, one per line, run each in turn");
  app.add_option("--launch", args->launch, "Run as a standalone launch file says (launch/*.yaml)");
  app.add_flag("--dry-run", args->dry_run,
               "Execute on the sim, faster than real time and deterministic");
  app.add_flag(
      "--allow-limiting", args->allow_limiting,
      "Play a --trajectory the limits cannot follow, slowed within them (default: refuse it)");
  add_fit_option(app, args->fit);
  app.add_flag("--no-execute", args->no_execute, "Plan (and write --csv) but do not execute");
  app.add_option("--csv", args->csv,
                 "Write the planned trajectory (.csv or .json, rad): positions, velocities and "
                 "accelerations");
  app.add_flag("--positions-only", args->positions_only, "Write --csv with positions only");
  app.add_option("--log", args->log,
                 "Write the execution log (CSV: commanded and measured per joint)");
  app.add_option("--bag", args->bag,
                 "Write a rosbag: /joint_trajectory, /joint_states (measured, per control "
                 "cycle), /human_motion (markers)");
  app.add_option("--render", args->render,
                 "Write the HTML view: the human motion and the robot, animated");
  app.add_option("--plan", args->plan,
                 "Also write what the plan model understood of each sentence, as JSON (before "
                 "anything moves)");
  app.add_flag("--force", args->force, "Replace output files that exist");
  app.add_flag("--force-command", args->force_command,
               "Play a sentence the plan model refused (no action understood, or too unsure), "
               "as it understood it");
}

}  // namespace jl2p::cli
