// `jl2p hw check` and `jl2p hw run` as a user runs them: exit codes, the summary, the log
// file, one-line errors, and nothing written or moved on bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

using testing::is_one_error_line;
using testing::run_jl2p;

using ::testing::HasSubstr;

std::string config(const std::string& name) {
  return std::string(JL2P_HARDWARE_CONFIG_DIR) + "/" + name;
}

class HwCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // Radians; elbow asks 3.0 at the end, beyond its upper limit 2.4.
    write("arm.csv",
          "# jl2p joint trajectory, format 1\ntime_s,shoulder_pitch,elbow\n"
          "0,0,1.2\n0.5,0.5,1.5\n1,0.2,3.0\n");
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  testing::TempDir dir_;
};

TEST_F(HwCli, CheckPrintsEveryJoint) {
  const auto r = run_jl2p({"hw", "check", "--hardware", config("sim.yaml")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("hardware: sim (4 joints)"));
  for (const char* joint : {"shoulder_pitch", "shoulder_roll", "elbow", "wrist"}) {
    EXPECT_THAT(r.out, HasSubstr(joint));
  }
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(HwCli, CheckMatchesTheRobotAndNamesAMissingBus) {
  const auto dry = run_jl2p({"hw", "check", "--hardware", config("so100_feetech.yaml"), "--robot",
                             std::string(JL2P_ROBOTS_DIR) + "/so100_arm.yaml", "--dry-run"});
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_THAT(dry.out, HasSubstr("wrist_roll"));
  const auto wrong_robot =
      run_jl2p({"hw", "check", "--hardware", config("so100_feetech.yaml"), "--robot",
                std::string(JL2P_ROBOTS_DIR) + "/upper_body_11dof.yaml"});
  EXPECT_EQ(wrong_robot.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(wrong_robot));
  EXPECT_THAT(
      wrong_robot.err,
      HasSubstr(
          "so100_feetech.yaml:15:12: joints[0].name: 'shoulder_pan' is not a joint of the robot"));
  write("bus.yaml", "backend: dynamixel\ndynamixel: {device: " + path("no-such-tty") +
                        "}\njoints: [{name: a, id: 1, limits: {lower: -1, upper: 1, velocity: 1, "
                        "acceleration: 5}}]\n");
  const auto no_bus = run_jl2p({"hw", "check", "--hardware", path("bus.yaml")});
  EXPECT_EQ(no_bus.exit_code, 1);
  EXPECT_TRUE(is_one_error_line(no_bus));
  EXPECT_THAT(no_bus.err, HasSubstr("no-such-tty: cannot open the serial port"));
}

TEST_F(HwCli, DryRunPlaysWithinLimitsAndWritesTheLog) {
  // arm.csv is faster than the robot and goes past the elbow's limit: refused before anything
  // moves, naming the joint, time and figure.
  const auto refused = run_jl2p({"hw", "run", "--hardware", config("sim.yaml"), "--trajectory",
                                 path("arm.csv"), "--dry-run", "--log", path("run.csv")});
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_TRUE(is_one_error_line(refused));
  EXPECT_THAT(refused.err,
              HasSubstr("cannot be followed within the limits at 200 Hz: joint 'shoulder_pitch' at "
                        "t=0.01 s needs an acceleration of 11.76, its limit is 10"));
  EXPECT_FALSE(std::filesystem::exists(path("run.csv")));

  const auto r =
      run_jl2p({"hw", "run", "--hardware", config("sim.yaml"), "--trajectory", path("arm.csv"),
                "--dry-run", "--log", path("run.csv"), "--allow-limiting"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("outcome: completed"));
  EXPECT_THAT(r.out, HasSubstr("within velocity and acceleration limits: yes; commands limited: "));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("position-clamped: 0\n")));
  EXPECT_THAT(r.out,
              ::testing::ContainsRegex("shoulder_pitch +[0-9.]+ +2.00 +[0-9]+% +[0-9.]+ +10.0"));
  const NumericTable log = read_numeric_csv(path("run.csv"));
  const std::size_t elbow = log.column_index("cmd_elbow");
  double highest = 0.0;
  for (const auto& row : log.rows) highest = std::max(highest, row[elbow]);
  EXPECT_EQ(highest, 2.4);  // clamped to the elbow's upper limit, never beyond
  EXPECT_EQ(log.rows.back()[log.column_index("cmd_shoulder_pitch")], 0.2);

  // Deterministic: the same run again gives the same log, byte for byte.
  const auto again =
      run_jl2p({"hw", "run", "--hardware", config("sim.yaml"), "--trajectory", path("arm.csv"),
                "--dry-run", "--log", path("run2.csv"), "--allow-limiting"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_file(path("run.csv")), read_file(path("run2.csv")));
}

TEST_F(HwCli, CtrlCBrakesWithinTheLimitsAndExits130WithTheLog) {
  // 6 s of real-time motion on the sim (no --dry-run: the clock is real), up to 0.45 rad/s;
  // SIGINT 1 s after it starts. The joint must brake at its acceleration limit, not stop dead.
  write("accel.yaml",
        "backend: sim\nexecutor: {rate_hz: 200}\njoints:\n"
        "  - {name: shoulder_pitch, limits: {lower: -1.5, upper: 1.5, velocity: 0.5, acceleration: "
        "1.0}}\n");
  write("long.csv", "# jl2p joint trajectory, format 1\ntime_s,shoulder_pitch\n0,0\n3,0.9\n6,0\n");
  const auto r =
      testing::run_process_and_signal({JL2P_CLI_PATH, "hw", "run", "--hardware", path("accel.yaml"),
                                       "--trajectory", path("long.csv"), "--log", path("log.csv")},
                                      "playing ", SIGINT, 1.0);
  EXPECT_EQ(r.exit_code, 130) << r.err << r.out;
  EXPECT_TRUE(is_one_error_line(r)) << r.err;
  EXPECT_THAT(r.err, HasSubstr("interrupted: the motion braked to a stop within the limits"));
  EXPECT_THAT(r.out, HasSubstr("outcome: stop_requested"));
  const NumericTable log = read_numeric_csv(path("log.csv"));
  const std::size_t column = log.column_index("cmd_shoulder_pitch");
  ASSERT_GT(log.rows.size(), 3u);
  const double dt = log.rows[1][0] - log.rows[0][0];
  double fastest = 0;
  for (std::size_t k = 1; k < log.rows.size(); ++k) {
    const double v = (log.rows[k][column] - log.rows[k - 1][column]) / dt;
    fastest = std::max(fastest, std::abs(v));
    EXPECT_LE(std::abs(v), 0.5 * 1.001) << "row " << k;
    if (k >= 2) {
      const double v_before = (log.rows[k - 1][column] - log.rows[k - 2][column]) / dt;
      EXPECT_LE(std::abs(v - v_before) / dt, 1.0 * 1.001 + 1e-6) << "row " << k;  // braking too
    }
  }
  EXPECT_GT(fastest, 0.3);  // it was moving when the signal came (0.4 rad/s at t = 1 s)
  // At rest at the end, well before the trajectory's 6 s.
  EXPECT_EQ(log.rows.back()[column], log.rows[log.rows.size() - 2][column]);
  EXPECT_LT(log.rows.back()[0], 3.0);
}

// The log is streamed as the run goes: a process killed with SIGKILL (no handler, no clean-up)
// 1.5 s into a real-time run leaves a log whose rows reach at least its last second.
TEST_F(HwCli, AKilledRunLeavesTheLogUpToItsLastSecond) {
  write("slow.csv", "# jl2p joint trajectory, format 1\ntime_s,shoulder_pitch\n0,0\n5,0.9\n10,0\n");
  const auto r =
      testing::run_process_and_signal({JL2P_CLI_PATH, "hw", "run", "--hardware", config("sim.yaml"),
                                       "--trajectory", path("slow.csv"), "--log", path("log.csv")},
                                      "playing ", SIGKILL, 1.5);
  EXPECT_NE(r.exit_code, 0);
  const NumericTable log = read_numeric_csv(path("log.csv"));
  ASSERT_FALSE(log.rows.empty());
  EXPECT_GE(log.rows.back()[0], 0.4);  // 200 Hz rows flushed at least once a second
  EXPECT_LT(log.rows.back()[0], 2.0);
  EXPECT_THAT(read_file(path("log.csv")),
              HasSubstr("# event: cycle 0 t=0 s start: playing 3 steps"));
  EXPECT_THAT(read_file(path("log.csv")), ::testing::Not(HasSubstr("# outcome:")));  // cut short
}

TEST_F(HwCli, AFaultExitsOneWithTheLogWritten) {
  write("faulty.yaml",
        "backend: sim\nexecutor: {rate_hz: 100, tracking_tolerance: 0.1, stop_mode: torque_off}\n"
        "sim: {faults: {stuck_joint: {joint: elbow, after_cycles: 20}}}\njoints:\n"
        "  - {name: shoulder_pitch, limits: {lower: -1.5, upper: 1.5, velocity: 2, acceleration: "
        "10}}\n"
        "  - {name: elbow, limits: {lower: 0, upper: 2.4, velocity: 3, acceleration: 15}}\n");
  const auto r =
      run_jl2p({"hw", "run", "--hardware", path("faulty.yaml"), "--trajectory", path("arm.csv"),
                "--dry-run", "--log", path("run.csv"), "--allow-limiting"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(is_one_error_line(r));
  EXPECT_THAT(r.err, HasSubstr("tracking error: joint 'elbow'"));
  EXPECT_THAT(r.out, HasSubstr("hardware left inactive"));
  const std::string log = read_file(path("run.csv"));
  EXPECT_THAT(log, HasSubstr("outcome: tracking_error"));
  EXPECT_THAT(log, HasSubstr("stopped: hardware deactivated (torque off)"));
}

// A bus that stops answering cannot confirm the torque-off either: the summary and the error
// say the drives may still be enabled, never "inactive".
TEST_F(HwCli, AnUnconfirmedTorqueOffIsSaidAndExitsOne) {
  write("dead.yaml",
        "backend: sim\nexecutor: {rate_hz: 100, stop_mode: torque_off}\n"
        "sim: {faults: {stop_answering_after_cycles: 20}}\njoints:\n"
        "  - {name: shoulder_pitch, limits: {lower: -1.5, upper: 1.5, velocity: 2, acceleration: "
        "10}}\n"
        "  - {name: elbow, limits: {lower: 0, upper: 2.4, velocity: 3, acceleration: 15}}\n");
  const auto r = run_jl2p({"hw", "run", "--hardware", path("dead.yaml"), "--trajectory",
                           path("arm.csv"), "--dry-run", "--allow-limiting"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(is_one_error_line(r)) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the drives may still be enabled (the torque-off was not "
                               "confirmed: sim: the bus stopped answering"));
  EXPECT_THAT(r.out, HasSubstr("WARNING: the drives of sim may still be enabled"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("hardware left inactive")));
}

TEST_F(HwCli, BadInputExitsTwoAndWritesNothing) {
  write("run.csv", "keep me\n");
  const auto exists = run_jl2p({"hw", "run", "--hardware", config("sim.yaml"), "--trajectory",
                                path("arm.csv"), "--dry-run", "--log", path("run.csv")});
  EXPECT_EQ(exists.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(exists));
  EXPECT_THAT(exists.err, HasSubstr("exists; pass --force to replace it"));
  EXPECT_EQ(read_file(path("run.csv")), "keep me\n");

  write("other.csv", "time_s,knee\n0,0\n1,0.5\n");
  const auto unknown = run_jl2p({"hw", "run", "--hardware", config("sim.yaml"), "--trajectory",
                                 path("other.csv"), "--dry-run", "--log", path("new.csv")});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(unknown));
  EXPECT_THAT(unknown.err, HasSubstr("joint 'knee' is not a joint of the hardware"));
  EXPECT_FALSE(std::filesystem::exists(path("new.csv")));

  write("typo.yaml",
        "backend: sim\njoints:\n  - {name: a, limits: {lower: -1, upper: 1, veloctiy: 1}}\n");
  const auto typo = run_jl2p({"hw", "check", "--hardware", path("typo.yaml")});
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(typo));
  EXPECT_THAT(typo.err,
              HasSubstr("typo.yaml:3:45: joints[0].limits.veloctiy: unknown key 'veloctiy'"));

  // A control rate outside [10, 2000] Hz, 0 included, is refused, never ignored: at 0.5 Hz one
  // step at the velocity limit is a jump.
  for (const char* bad : {"-5", "0", "0.5", "1e9", "nan", "0x10", ""}) {
    const auto rate = run_jl2p({"hw", "run", "--hardware", config("sim.yaml"), "--trajectory",
                                path("arm.csv"), "--dry-run", "--rate", bad, "--allow-limiting"});
    EXPECT_EQ(rate.exit_code, 2) << bad;
    EXPECT_TRUE(is_one_error_line(rate)) << rate.err;
    EXPECT_THAT(rate.err, HasSubstr("--rate: must be a number in [10, 2000] Hz, got ")) << bad;
    EXPECT_THAT(rate.out, ::testing::Not(HasSubstr("playing"))) << bad;
  }
}

}  // namespace
}  // namespace jl2p
