// `jl2p run` as a user runs it: a trajectory, a motion file and sentences (on an untrained
// model file, see run_test_model.hpp) retargeted and executed on the sim within the robot's
// limits; --stdin runs sentences in a row and skips a bad one; --launch; Ctrl-C brakes within
// the acceleration limits and exits 130; bad input is one error line and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>

#include "jl2p/corpus/procedural.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/robot_model.hpp"
#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/read_file.hpp"
#include "run_test_model.hpp"

namespace jl2p {
namespace {

using ::testing::HasSubstr;
using testing::is_one_error_line;
using ::testing::Not;
using testing::run_jl2p;
using testing::run_process;

const std::string kRobot = "upper_body_11dof";
const std::string kSim = std::string(JL2P_HARDWARE_CONFIG_DIR) + "/sim.yaml";

int count(const std::string& text, const std::string& word) {
  int n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

class RunCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_dir_ = new testing::TempDir();
    run::write_untrained_model(model_dir_->path() / "untrained.jl2pmodel", 64, 7);
  }
  static void TearDownTestSuite() {
    delete model_dir_;
    model_dir_ = nullptr;
  }
  static std::string model() { return (model_dir_->path() / "untrained.jl2pmodel").string(); }

  std::string path(const std::string& name) const { return (dir_.path() / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }
  // `jl2p run` with the robot, the sim and the untrained model, unless `extra` gives them.
  std::vector<std::string> run_args(std::vector<std::string> extra) const {
    std::vector<std::string> args = {"run", "--hardware", kSim};
    const auto given = [&](const char* option) {
      return std::find(extra.begin(), extra.end(), option) != extra.end();
    };
    if (!given("--robot")) args.insert(args.end(), {"--robot", kRobot});
    if (!given("--model")) args.insert(args.end(), {"--model", model()});
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  // A procedural wave of the right hand (`count` waves; 0: as many as the animator draws) at
  // 12.5 Hz, written as a motion file.
  void write_right_wave(const std::string& name, unsigned seed, int count) const {
    std::mt19937_64 rng(seed);
    Clause wave;
    wave.action = Action::kWave;
    wave.side = Side::kRight;
    wave.count = count;
    Meaning meaning;
    meaning.clauses = {wave};
    write_motion_file(path(name), animate(meaning, make_body(1700, rng), 12.5, rng).motion,
                      Overwrite::kRefuse);
  }
  // The robot model's limits by joint name.
  static JointLimits limits_of(const std::string& joint) {
    static const RobotModel robot =
        load_robot_model(std::string(JL2P_ROBOTS_DIR) + "/upper_body_11dof.yaml");
    const auto dof = robot.find_dof(joint);
    EXPECT_TRUE(dof.has_value()) << joint;
    return robot.dof_limits()[static_cast<std::size_t>(dof.value_or(0))];
  }
  // Every step of the trajectory file within the robot's position and velocity limits.
  static void expect_within_limits(const std::string& file) {
    const JointTrajectory t = read_trajectory_file(file);
    EXPECT_EQ(t.joint_count(), 11);
    for (int j = 0; j < t.joint_count(); ++j) {
      const JointLimits lim = limits_of(t.joint_names[static_cast<std::size_t>(j)]);
      for (int k = 0; k < t.step_count(); ++k) {
        EXPECT_TRUE(lim.contains(t.positions(k, j))) << t.joint_names[static_cast<std::size_t>(j)];
        if (k == 0) continue;
        const double dt =
            t.times_s[static_cast<std::size_t>(k)] - t.times_s[static_cast<std::size_t>(k - 1)];
        EXPECT_LE(std::abs(t.positions(k, j) - t.positions(k - 1, j)) / dt,
                  lim.velocity * (1 + 1e-9));
      }
    }
  }

  static testing::TempDir* model_dir_;
  testing::TempDir dir_;
};
testing::TempDir* RunCli::model_dir_ = nullptr;

// The shipped plan model: a sentence it cannot do is refused before anything moves, naming the
// words it did not understand; one it can do is played, with what it understood said first.
TEST_F(RunCli, TheShippedModelRefusesWhatItCannotDoBeforeAnyMotion) {
  const std::string shipped = std::string(JL2P_SOURCE_DIR) + "/models/plan_procedural.jl2pmodel";
  const auto refused = run_jl2p(
      run_args({"zzz qqq xyzzy", "--model", shipped, "--dry-run", "--csv", path("refused.csv")}));
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_TRUE(is_one_error_line(refused.err)) << refused.err;
  EXPECT_THAT(refused.err, HasSubstr("refused before any motion"));
  EXPECT_THAT(refused.err, HasSubstr("zzz"));
  EXPECT_THAT(refused.err, HasSubstr("jl2p can: stand, walk"));
  EXPECT_FALSE(std::filesystem::exists(path("refused.csv")));
  for (const char* sentence : {"juggle three balls", "please", "and then and then"}) {
    const auto other = run_jl2p(run_args({sentence, "--model", shipped, "--dry-run"}));
    EXPECT_EQ(other.exit_code, 2) << sentence << ": " << other.err;
  }
  // Understood, but not in the posture the clause before leaves: walking while seated.
  const auto seated = run_jl2p(run_args({"sit down, then walk forward", "--model", shipped,
                                         "--dry-run", "--csv", path("seated.csv")}));
  EXPECT_EQ(seated.exit_code, 2) << seated.err;
  EXPECT_THAT(seated.err, HasSubstr("clause 2 (walk): not while seated: stand up first"));
  EXPECT_FALSE(std::filesystem::exists(path("seated.csv")));
  const auto forced =
      run_jl2p(run_args({"zzz qqq xyzzy", "--model", shipped, "--dry-run", "--force-command"}));
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  const auto wave =
      run_jl2p(run_args({"wave your right hand twice", "--model", shipped, "--dry-run", "--csv",
                         path("wave.csv"), "--plan", path("wave.json")}));
  EXPECT_EQ(wave.exit_code, 0) << wave.err;
  EXPECT_THAT(wave.err + wave.out, HasSubstr("understood: wave right hand, 2 times"));
  expect_within_limits(path("wave.csv"));
  // --plan: what was understood, as JSON; never over a file that exists, never from a file.
  const std::string plan = read_file(path("wave.json"));
  EXPECT_THAT(plan, HasSubstr("\"format\": \"jl2p-plan\""));
  EXPECT_THAT(plan, HasSubstr("\"action\": \"wave\""));
  EXPECT_THAT(plan, HasSubstr("\"count\": 2"));
  const auto again = run_jl2p(run_args({"wave your right hand twice", "--model", shipped,
                                        "--dry-run", "--plan", path("wave.json")}));
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_EQ(read_file(path("wave.json")), plan);
  const auto from_file = run_jl2p(
      run_args({"--trajectory", path("wave.csv"), "--dry-run", "--plan", path("file.json")}));
  EXPECT_EQ(from_file.exit_code, 2) << from_file.err;
  EXPECT_THAT(from_file.err, HasSubstr("--plan"));
  EXPECT_FALSE(std::filesystem::exists(path("file.json")));
}

// A trajectory file the robot cannot follow (it starts at 2 rad/s from rest, r_elbow asks up to
// 1.5 rad above its upper limit 0) is refused before anything moves; with --allow-limiting it
// is played slowed and clamped within the limits, and the summary says how much.
TEST_F(RunCli, RefusesATrajectoryBeyondTheLimitsOrPlaysItLimited) {
  write("wave.csv",
        "# jl2p joint trajectory, format 1\ntime_s,r_shoulder_pitch,r_elbow\n"
        "0,0,0.2\n0.5,-1.0,1.0\n1.0,-1.5,1.5\n1.5,-1.0,0.5\n");
  const auto refused =
      run_jl2p(run_args({"--trajectory", path("wave.csv"), "--dry-run", "--log", path("log.csv")}));
  EXPECT_EQ(refused.exit_code, 2) << refused.err << refused.out;
  EXPECT_THAT(refused.err,
              HasSubstr("cannot be followed within the limits at 200 Hz: joint 'r_elbow' at t=0 s "
                        "is at 0.2, outside its limits [-2.3, 0]"));
  EXPECT_THAT(refused.out, Not(HasSubstr("executed")));
  EXPECT_FALSE(std::filesystem::exists(path("log.csv")));

  const auto r = run_jl2p(run_args({"--trajectory", path("wave.csv"), "--dry-run", "--log",
                                    path("log.csv"), "--allow-limiting"}));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("executed on sim: completed"));
  EXPECT_THAT(r.out, HasSubstr("joints: 11"));
  EXPECT_THAT(r.out, HasSubstr("within velocity and acceleration limits: yes; commands limited: "));
  EXPECT_THAT(r.out, Not(HasSubstr("position-clamped: 0;")));
  // The executor's peaks: r_shoulder_pitch at most its 3 rad/s and 15 rad/s^2.
  const NumericTable log = read_numeric_csv(path("log.csv"));
  EXPECT_GT(log.rows.size(), 300u);  // 1.5 s at 200 Hz
  const auto column =
      std::find(log.columns.begin(), log.columns.end(), "cmd_r_elbow") - log.columns.begin();
  for (const auto& row : log.rows) EXPECT_LE(row[static_cast<std::size_t>(column)], 0.0);
}

// `jl2p retarget` at the motion's own rate (12.5 Hz) writes samples of one curve within the
// limits, which the executor redraws at 200 Hz: nothing refused, nothing limited. (Its IK steps
// with their finite differences were refused: l_elbow needed 19.06 rad/s^2, limit 18.)
TEST_F(RunCli, ARetargetExportAtTheMotionsRateIsPlayedAsWritten) {
  const std::string shipped = std::string(JL2P_SOURCE_DIR) + "/models/plan_procedural.jl2pmodel";
  ASSERT_EQ(run_jl2p({"generate", "a person waves with the right hand", "--model", shipped, "--out",
                      path("wave_motion.csv")})
                .exit_code,
            0);
  const auto exported = run_jl2p(
      {"retarget", path("wave_motion.csv"), "--robot", kRobot, "--out", path("wave12.csv")});
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  ASSERT_NEAR(read_trajectory_file(path("wave12.csv")).times_s[1], 0.08, 1e-12);
  const auto r =
      run_jl2p({"run", "--robot", kRobot, "--trajectory", path("wave12.csv"), "--dry-run"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("commands limited: 0, position-clamped: 0"));
}

TEST_F(RunCli, RetargetsAMotionFileWithinTheRobotsLimits) {
  write_right_wave("idle.csv", 3, 0);
  const auto r =
      run_jl2p(run_args({"--motion", path("idle.csv"), "--dry-run", "--csv", path("traj.csv")}));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("wrote " + path("traj.csv")));
  EXPECT_THAT(r.out, HasSubstr("completed"));
  expect_within_limits(path("traj.csv"));
}

// The shipped SO-100 Feetech config (tighter than the robot model in velocity and acceleration)
// plays what was planned for it: planned within its limits, nothing limited, nothing refused.
// Planned within the robot model's limits alone, the same wave was refused (wrist_flex needed an
// acceleration of 15.3 against the servos' 15).
TEST_F(RunCli, PlansWithinTheHardwareConfigsLimitsSoNothingIsLimited) {
  write_right_wave("wave.csv", 5, 3);
  const auto r = run_jl2p({"run", "--robot", "so100_arm", "--hardware",
                           std::string(JL2P_HARDWARE_CONFIG_DIR) + "/so100_feetech.yaml",
                           "--motion", path("wave.csv"), "--dry-run"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("limits: the tighter of the robot model's (so100_arm) and "));
  EXPECT_THAT(r.out, HasSubstr("so100_feetech.yaml's (tighter on "));
  EXPECT_THAT(r.out, HasSubstr("executed on sim: completed"));
  EXPECT_THAT(r.out, HasSubstr("commands limited: 0, position-clamped: 0; faults: none"));
}

TEST_F(RunCli, TurnsASentenceIntoAnExecutedTrajectory) {
  const auto r =
      run_jl2p(run_args({"a person walks forward, then waves with the right hand", "--seconds", "3",
                         "--dry-run", "--csv", path("traj.csv"), "--render", path("view.html")}));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(read_file(path("view.html")),
              HasSubstr("a person walks forward, then waves with the right hand"));
  EXPECT_THAT(r.out, HasSubstr("motion: 38 frames at 12.5 Hz"));  // ceil(3 x 12.5)
  EXPECT_THAT(r.out, HasSubstr("executed on sim: completed"));
  EXPECT_THAT(r.out, HasSubstr("within velocity and acceleration limits: yes; commands limited: 0, "
                               "position-clamped: 0; faults: none"));
  expect_within_limits(path("traj.csv"));
}

// Without --hardware, `jl2p run` simulates the robot's own joints: every shipped robot runs
// (config/hardware/sim.yaml simulates a 4-joint arm whose names half overlap the wheeled arm's).
TEST_F(RunCli, WithoutAHardwareConfigEveryShippedRobotRunsOnItsOwnSimulatedJoints) {
  int robots = 0;
  for (const auto& entry : std::filesystem::directory_iterator(JL2P_ROBOTS_DIR)) {
    const std::string file = entry.path().filename().string();
    const std::string suffix = "_mapping.yaml";
    if (file.size() <= suffix.size() || !file.ends_with(suffix)) continue;
    const std::string robot = file.substr(0, file.size() - suffix.size());
    const auto r = run_jl2p({"run", "a person walks forward", "--robot", robot, "--model", model(),
                             "--seconds", "2", "--dry-run"});
    EXPECT_EQ(r.exit_code, 0) << robot << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr("executed on sim: completed")) << robot;
    EXPECT_THAT(r.out, HasSubstr("within velocity and acceleration limits: yes")) << robot;
    ++robots;
  }
  EXPECT_GE(robots, 4);
}

TEST_F(RunCli, StdinRunsSentencesInARowAndSkipsABadOne) {
  const std::string not_utf8 = "a person \xff\xfe waves";
  auto args = run_args({"--stdin", "--dry-run", "--seconds", "2", "--csv", path("t.csv")});
  args.insert(args.begin(), JL2P_CLI_PATH);
  const auto good =
      run_process(args, "a person walks forward\n\na person waves\nsomeone turns left slowly\n");
  ASSERT_EQ(good.exit_code, 0) << good.err << good.out;
  EXPECT_EQ(count(good.out, "executed on sim: completed"), 3) << good.out;
  for (const char* file : {"t-1.csv", "t-2.csv", "t-3.csv"}) expect_within_limits(path(file));

  args.push_back("--force");
  const auto mixed = run_process(args, "a person waves\n" + not_utf8 + "\na man jumps twice\n");
  EXPECT_EQ(mixed.exit_code, 1) << mixed.err;
  EXPECT_EQ(count(mixed.out, "executed on sim: completed"), 2) << mixed.out;
  EXPECT_THAT(mixed.err, HasSubstr("jl2p: error: sentence 2: "));
  EXPECT_THAT(mixed.err, HasSubstr("(skipped)"));
  EXPECT_THAT(mixed.err, HasSubstr("1 of 3 sentences failed"));
}

TEST_F(RunCli, LaunchFileRunsItsSentences) {
  write("params.yaml",
        "robot: " + kRobot + "\nhardware: " + kSim + "\nmodel: " + model() + "\nseconds: 2\n");
  write("launch.yaml",
        "parameters: params.yaml\nsentences: [\"a person waves\", \"a person walks forward\"]\n");
  const auto r = run_jl2p({"run", "--launch", path("launch.yaml"), "--dry-run"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(count(r.out, "executed on sim: completed"), 2) << r.out;
  write("typo.yaml", "parameters: params.yaml\nrobott: x\n");
  const auto typo = run_jl2p({"run", "--launch", path("typo.yaml")});
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(typo));
  EXPECT_THAT(typo.err, HasSubstr("typo.yaml:2:1"));
}

// A parameter file's `fit`, and the old `time_scaling` read as `fit: time|none` with a warning;
// both at once, or a fit that is not known, is one error naming the file, before anything runs.
TEST_F(RunCli, LaunchFileFitAndItsOldName) {
  const std::string params =
      "robot: " + kRobot + "\nhardware: " + kSim + "\nmodel: " + model() + "\nseconds: 2\n";
  write("launch.yaml", "parameters: params.yaml\nsentences: [\"a person waves\"]\n");
  write("params.yaml", params + "fit: amplitude\n");
  const auto amplitude = run_jl2p({"run", "--launch", path("launch.yaml"), "--dry-run"});
  ASSERT_EQ(amplitude.exit_code, 0) << amplitude.err << amplitude.out;
  EXPECT_THAT(amplitude.out, HasSubstr("fit: amplitude; timing kept over "));
  write("params.yaml", params + "time_scaling: none\n");
  const auto old = run_jl2p({"run", "--launch", path("launch.yaml"), "--dry-run"});
  ASSERT_EQ(old.exit_code, 0) << old.err << old.out;
  EXPECT_THAT(old.err, HasSubstr("time_scaling is deprecated: use fit: none"));
  EXPECT_THAT(old.out, HasSubstr("fit: none (the human's timing and size"));
  for (const auto& [bad, where] : {std::pair{"fit: fast\n", "params.yaml:5:"},
                                   {"fit: time\ntime_scaling: none\n", "params.yaml:6:"}}) {
    write("params.yaml", params + bad);
    const auto r = run_jl2p({"run", "--launch", path("launch.yaml"), "--dry-run"});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_TRUE(is_one_error_line(r)) << r.err;
    EXPECT_THAT(r.err, HasSubstr(where)) << r.err;
    EXPECT_THAT(r.out, Not(HasSubstr("executed on sim"))) << bad;
  }
}

// A parameter file fills the same settings as the options: `play_refused` plays a refused
// sentence as --force-command does; a value that is not a boolean is one error naming the file.
TEST_F(RunCli, LaunchFileSettingsAreTheOptionsSettings) {
  const std::string shipped = std::string(JL2P_SOURCE_DIR) + "/models/plan_procedural.jl2pmodel";
  const std::string params =
      "robot: " + kRobot + "\nhardware: " + kSim + "\nmodel: " + shipped + "\n";
  write("launch.yaml", "parameters: params.yaml\nsentences: [\"zzz qqq xyzzy\"]\n");
  write("params.yaml", params);
  const auto refused = run_jl2p({"run", "--launch", path("launch.yaml"), "--dry-run"});
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_THAT(refused.err, HasSubstr("refused before any motion"));
  write("params.yaml", params + "play_refused: true\nallow_limiting: true\n");
  const auto played = run_jl2p({"run", "--launch", path("launch.yaml"), "--dry-run"});
  EXPECT_EQ(played.exit_code, 0) << played.err << played.out;
  EXPECT_EQ(count(played.out, "executed on sim: completed"), 1) << played.out;
  write("params.yaml", params + "allow_limiting: sometimes\n");
  const auto bad = run_jl2p({"run", "--launch", path("launch.yaml"), "--dry-run"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(bad)) << bad.err;
  EXPECT_THAT(bad.err, HasSubstr("params.yaml:4:"));
}

TEST_F(RunCli, CtrlCBrakesWithinTheAccelerationLimitAndExits130) {
  // 6 s of real-time motion; SIGINT 1 s after the plan is printed (just before it moves).
  write("long.csv",
        "# jl2p joint trajectory, format 1\ntime_s,r_shoulder_pitch\n0,0\n3,-2.5\n6,0\n");
  std::vector<std::string> args = {JL2P_CLI_PATH};
  for (const auto& a : run_args({"--trajectory", path("long.csv"), "--log", path("log.csv")}))
    args.push_back(a);
  const auto r = testing::run_process_and_signal(args, "trajectory: ", SIGINT, 1.0);
  EXPECT_EQ(r.exit_code, 130) << r.err << r.out;
  EXPECT_THAT(r.err, HasSubstr("interrupted: the motion braked to a stop within the limits"));
  EXPECT_THAT(r.out, HasSubstr("stop_requested"));
  const NumericTable log = read_numeric_csv(path("log.csv"));
  const auto column = std::find(log.columns.begin(), log.columns.end(), "cmd_r_shoulder_pitch") -
                      log.columns.begin();
  const JointLimits lim = limits_of("r_shoulder_pitch");
  ASSERT_GT(log.rows.size(), 3u);
  const double dt = log.rows[1][0] - log.rows[0][0];
  for (std::size_t k = 2; k < log.rows.size(); ++k) {
    const double v1 = (log.rows[k - 1][column] - log.rows[k - 2][column]) / dt;
    const double v2 = (log.rows[k][column] - log.rows[k - 1][column]) / dt;
    EXPECT_LE(std::abs(v2 - v1) / dt, lim.acceleration * 1.001 + 1.0) << "row " << k;
  }
  // At rest at the end, well before the trajectory's 6 s.
  EXPECT_EQ(log.rows.back()[column], log.rows[log.rows.size() - 2][column]);
  EXPECT_LT(log.rows.back()[0], 3.0);
}

TEST_F(RunCli, BadInputIsOneErrorLineAndWritesNothing) {
  const auto no_robot =
      run_jl2p(run_args({"a person waves", "--robot", "robot_that_does_not_exist"}));
  EXPECT_EQ(no_robot.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(no_robot));
  EXPECT_THAT(no_robot.err, HasSubstr("robot_that_does_not_exist"));

  const auto no_model = run_jl2p(
      run_args({"a person waves", "--model", path("missing.jl2pmodel"), "--csv", path("t.csv")}));
  EXPECT_EQ(no_model.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(no_model));
  EXPECT_THAT(no_model.err, HasSubstr("missing.jl2pmodel"));
  EXPECT_FALSE(std::filesystem::exists(path("t.csv")));

  const auto zero = run_jl2p(run_args({"a person waves", "--seconds", "0"}));
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_THAT(zero.err, HasSubstr("--seconds"));

  const auto empty = run_jl2p(run_args({"   ", "--dry-run"}));
  EXPECT_EQ(empty.exit_code, 2) << empty.out;
  EXPECT_TRUE(is_one_error_line(empty));

  write("alien.csv", "# jl2p joint trajectory, format 1\ntime_s,tail\n0,0\n1,0.5\n");
  const auto alien = run_jl2p(run_args({"--trajectory", path("alien.csv"), "--dry-run"}));
  EXPECT_EQ(alien.exit_code, 2);
  EXPECT_THAT(alien.err, HasSubstr("joint 'tail' is not a joint of robot 'upper_body_11dof'"));
  EXPECT_THAT(alien.out, Not(HasSubstr("executed")));

  write("keep.csv", "mine\n");
  const auto exists =
      run_jl2p(run_args({"a person waves", "--dry-run", "--csv", path("keep.csv")}));
  EXPECT_EQ(exists.exit_code, 2);
  EXPECT_THAT(exists.err, HasSubstr("exists; pass --force"));
  EXPECT_EQ(read_file(path("keep.csv")), "mine\n");

  const auto render_of_trajectory =
      run_jl2p(run_args({"--trajectory", path("alien.csv"), "--render", path("v.html")}));
  EXPECT_EQ(render_of_trajectory.exit_code, 2);
  EXPECT_THAT(render_of_trajectory.err, HasSubstr("--render: needs a human motion"));
  EXPECT_FALSE(std::filesystem::exists(path("v.html")));

  const auto two_inputs = run_jl2p(run_args({"a person waves", "--trajectory", path("alien.csv")}));
  EXPECT_EQ(two_inputs.exit_code, 2);
  EXPECT_THAT(two_inputs.err, HasSubstr("exactly one input"));
}

}  // namespace
}  // namespace jl2p
