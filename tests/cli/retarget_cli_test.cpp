// `jl2p retarget` as a user runs it: motion files in, trajectory files out, one-line errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "human_motion.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/mapping.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/process.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/trajectory/trajectory_io.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/read_file.hpp"
#include "limit_check.hpp"

namespace jl2p {
namespace {

using testing::is_one_error_line;
using testing::run_jl2p;

using ::testing::HasSubstr;

class RetargetCli : public ::testing::Test {
 protected:
  void SetUp() override {
    write_motion_file(dir_ / "wave.json", testing::arm_wave(4.0), Overwrite::kRefuse);
    write_motion_file(dir_ / "walk.csv", testing::walk(2.0), Overwrite::kRefuse);
    write_motion_file(dir_ / "collapsed.csv", Motion(10, 12.5), Overwrite::kRefuse);  // at 0
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  testing::TempDir dir_;
};

TEST_F(RetargetCli, WritesACsvAtTheControllerRateWithinTheRobotsLimits) {
  const auto r = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof", "--out",
                           path("traj.csv"), "--rate", "100", "--degrees"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("keypoint error (mm): median"));
  // Time scaling may stretch the 121 frames a little (the wave's peaks ask over 90% of a limit).
  const std::string count = "unreachable frames: 0 of ";
  ASSERT_THAT(r.out, HasSubstr(count));
  const int frames = std::stoi(r.out.substr(r.out.find(count) + count.size()));
  EXPECT_GE(frames, 121);
  EXPECT_LE(frames, 130);
  EXPECT_THAT(r.out, HasSubstr("fit: auto; "));
  EXPECT_THAT(r.out, HasSubstr("follows the human motion: yes"));
  EXPECT_THAT(read_file(path("traj.csv")), HasSubstr("revolute joints deg, deg/s, deg/s^2"));
  const JointTrajectory t = read_trajectory_file(path("traj.csv"));  // back in radians
  const Mapping m = load_mapping(resolve_robot_mapping("upper_body_11dof", "test"));
  EXPECT_EQ(t.joint_names, m.ik_model->dof_names());
  EXPECT_NEAR(t.times_s[1], 0.01, 1e-12);
  // Positions, velocities and accelerations by default, as a controller needs them.
  EXPECT_EQ(t.velocities.rows(), t.step_count());
  EXPECT_EQ(t.accelerations.rows(), t.step_count());
  EXPECT_TRUE(testing::within_limits(t, m.ik_model->dof_limits()));
  // The file starts at the rest pose.
  EXPECT_EQ(Eigen::VectorXd(t.positions.row(0).transpose()), m.ik_model->rest_pose());
}

// With --hardware the trajectory is planned within the tighter of the robot's and the file's
// limits, at the file's control rate, and the report says which limits those were. The same
// motion retargeted within the robot's limits alone breaks the file's: the test can fail.
TEST_F(RetargetCli, PlansWithinAHardwareConfigsTighterLimitsAtItsRate) {
  write_file_atomically(dir_ / "hw.yaml", Overwrite::kRefuse, [](std::ostream& o) {
    o << "backend: sim\nexecutor: {rate_hz: 50}\njoints:\n"
         "  - {name: r_shoulder_pitch, limits: {velocity: 1.0, acceleration: 4.0}}\n"
         "  - {name: r_elbow, limits: {lower: -1.2}}\n";
  });
  const auto r = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof",
                           "--hardware", path("hw.yaml"), "--out", path("traj.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("limits: the tighter of the robot model's (upper_body_11dof) and " +
                               path("hw.yaml") +
                               "'s (tighter on 2 joints: r_shoulder_pitch: velocity 1 "
                               "(robot 3), acceleration 4 (robot 15); r_elbow: lower -1.2 "
                               "(robot -2.3))"));
  const Mapping m = load_mapping(resolve_robot_mapping("upper_body_11dof", "test"));
  std::vector<JointLimits> tighter = m.ik_model->dof_limits();
  const auto at = [&](const char* joint) {
    return static_cast<std::size_t>(m.ik_model->find_dof(joint).value());
  };
  tighter[at("r_shoulder_pitch")].velocity = 1.0;
  tighter[at("r_shoulder_pitch")].acceleration = 4.0;
  tighter[at("r_elbow")].lower = -1.2;
  const JointTrajectory t = read_trajectory_file(path("traj.csv"));
  EXPECT_NEAR(t.times_s[1], 0.02, 1e-12);  // the file's 50 Hz
  EXPECT_TRUE(testing::within_limits(t, tighter));

  const auto robot_only = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof",
                                    "--rate", "50", "--out", path("robot.csv")});
  ASSERT_EQ(robot_only.exit_code, 0) << robot_only.err;
  EXPECT_THAT(robot_only.out, HasSubstr("limits: the robot model's (upper_body_11dof)\n"));
  EXPECT_FALSE(testing::within_limits(read_trajectory_file(path("robot.csv")), tighter));
}

// A walking humanoid's file holds its moving base's virtual joints: `hw run --robot` plays it
// without them, with one warning; --driven-only leaves them out of the file.
TEST_F(RetargetCli, AnExportedHumanoidFilePlaysBackAndDrivenOnlyLeavesTheBaseOut) {
  const auto full = run_jl2p({"retarget", path("walk.csv"), "--robot", "humanoid_20dof", "--out",
                              path("full.csv"), "--rate", "200"});
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const JointTrajectory with_base = read_trajectory_file(path("full.csv"));
  ASSERT_EQ(with_base.joint_count(), 26);  // 20 joints and 6 of the floating base
  const auto played = run_jl2p(
      {"hw", "run", "--robot", "humanoid_20dof", "--trajectory", path("full.csv"), "--dry-run"});
  EXPECT_EQ(played.exit_code, 0) << played.err;
  EXPECT_THAT(played.out, HasSubstr("outcome: completed"));
  EXPECT_THAT(played.err,
              HasSubstr(path("full.csv") + ": playing it without base_x, base_y, base_z, base_yaw, "
                                           "base_pitch, base_roll, the virtual joints of the "
                                           "moving base of robot 'humanoid_20dof'"));
  EXPECT_EQ(std::count(played.err.begin(), played.err.end(), '\n'), 1) << played.err;

  const auto driven = run_jl2p({"retarget", path("walk.csv"), "--robot", "humanoid_20dof", "--out",
                                path("driven.csv"), "--rate", "200", "--driven-only"});
  ASSERT_EQ(driven.exit_code, 0) << driven.err;
  EXPECT_THAT(driven.out, HasSubstr("left out of " + path("driven.csv") +
                                    ": base_x, base_y, base_z, base_yaw, base_pitch, base_roll"));
  const JointTrajectory own = read_trajectory_file(path("driven.csv"));
  EXPECT_EQ(own.joint_count(), 20);
  EXPECT_EQ(own.positions, with_base.select_joints(own.joint_names, "test").positions);
  const auto plays = run_jl2p(
      {"hw", "run", "--robot", "humanoid_20dof", "--trajectory", path("driven.csv"), "--dry-run"});
  EXPECT_EQ(plays.exit_code, 0) << plays.err;
  EXPECT_TRUE(plays.err.empty()) << plays.err;
}

// A hardware config that leaves a joint of the robot without a servo, or whose limits exclude
// the robot's rest pose: one error line naming the file and the joint, nothing written.
TEST_F(RetargetCli, AHardwareConfigTheRobotCannotPlanWithinIsOneClearError) {
  write_file_atomically(dir_ / "four_servos.yaml", Overwrite::kRefuse, [](std::ostream& o) {
    o << "backend: feetech\nfeetech: {device: /dev/null}\njoints:\n";
    int id = 1;
    for (const char* joint : {"shoulder_pan", "shoulder_lift", "elbow_flex", "wrist_flex"})
      o << "  - {name: " << joint << ", id: " << id++ << "}\n";
  });
  write_file_atomically(dir_ / "no_rest.yaml", Overwrite::kRefuse, [](std::ostream& o) {
    o << "backend: sim\njoints:\n  - {name: r_elbow, limits: {lower: -1.2, upper: -0.5}}\n";
  });
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"so100_arm", "four_servos.yaml",
       "four_servos.yaml: joint 'wrist_roll' of robot 'so100_arm' has no entry under joints"},
      {"upper_body_11dof", "no_rest.yaml",
       "no_rest.yaml: joint 'r_elbow': the robot's rest position 0 is outside the range [-1.2, "
       "-0.5]"},
  };
  for (const auto& [robot, file, message] : cases) {
    const auto r = run_jl2p({"retarget", path("wave.json"), "--robot", robot, "--hardware",
                             path(file), "--out", path("o.csv")});
    EXPECT_EQ(r.exit_code, 2) << file << r.out;
    EXPECT_TRUE(is_one_error_line(r)) << r.err;
    EXPECT_THAT(r.err, HasSubstr(message));
    EXPECT_FALSE(std::filesystem::exists(path("o.csv")));
  }
}

// Ctrl-C during a long retarget stops it at once: exit 130, nothing written, no temporary file.
TEST_F(RetargetCli, CtrlCStopsALongRetargetAndWritesNothing) {
  write_motion_file(dir_ / "long.csv", testing::arm_wave(3600.0),
                    Overwrite::kRefuse);  // 108k frames, ~3 s
  const auto r = testing::run_process_and_signal({JL2P_CLI_PATH, "-q", "retarget", path("long.csv"),
                                                  "--robot", "so100_arm", "--out", path("o.csv")},
                                                 "retargeting ", SIGINT, 0.3);
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_TRUE(is_one_error_line(r)) << r.err;
  EXPECT_THAT(r.err, HasSubstr("interrupted: retargeting of 108001 frames stopped after "));
  EXPECT_THAT(r.err, HasSubstr(" IK solves; nothing written"));
  for (const auto& entry : std::filesystem::directory_iterator(dir_.path())) {
    EXPECT_EQ(entry.path().filename().string().find("o.csv"), std::string::npos) << entry.path();
  }
}

// ... and so does SIGTERM after the IK, while resampling to a high rate or writing (the phases a
// 600 s motion at 2000 Hz spends most of its time in): 130, neither output written.
TEST_F(RetargetCli, SigtermAfterTheIkStopsTheResamplingOrWritingAndWritesNothing) {
  write_motion_file(dir_ / "long.csv", testing::arm_wave(600.0), Overwrite::kRefuse);
  const auto r =
      testing::run_process_and_signal({JL2P_CLI_PATH, "-q", "retarget", path("long.csv"), "--robot",
                                       "so100_arm", "--out", path("o.json"), "--rate", "2000"},
                                      "retargeting ", SIGTERM, 1.5);
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_TRUE(is_one_error_line(r)) << r.err;
  EXPECT_THAT(r.err, HasSubstr("interrupted: retargeting of 18001 frames stopped "));
  EXPECT_THAT(r.err, HasSubstr("; nothing written"));
  for (const auto& entry : std::filesystem::directory_iterator(dir_.path())) {
    EXPECT_EQ(entry.path().filename().string().find("o.json"), std::string::npos) << entry.path();
  }
}

TEST_F(RetargetCli, WritesJsonWithLimitsAndTheLafanLayoutForAFloatingHumanoid) {
  const auto r = run_jl2p({"retarget", path("walk.csv"), "--robot", "humanoid_20dof", "--out",
                           path("walk.json"), "--lafan", path("walk_lafan.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const JointTrajectory t = read_trajectory_file(path("walk.json"));
  ASSERT_EQ(t.limits.size(), 26u);
  EXPECT_TRUE(testing::within_limits(t, t.limits));
  std::istringstream lafan(read_file(path("walk_lafan.csv")));
  std::string line;
  int rows = 0;
  while (std::getline(lafan, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 7 + 20 - 1) << line;
  }
  // LAFAN1's 30 fps, stated in the output: the walk is at 30 Hz, so one row per IK step; the
  // trajectory samples the B-spline through those steps, two steps longer.
  EXPECT_THAT(r.out, HasSubstr("walk_lafan.csv (LAFAN1 layout at 30 fps)"));
  ASSERT_NEAR(t.times_s[1], 1.0 / 30, 1e-12);
  EXPECT_EQ(rows + 2, t.step_count());
  // Another rate resamples within the limits (the B-spline lasts two steps longer).
  const auto other = run_jl2p({"retarget", path("walk.csv"), "--robot", "humanoid_20dof", "--out",
                               path("walk2.json"), "--lafan", path("walk_lafan2.csv"),
                               "--lafan-fps", "12.5", "--positions-only"});
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_THAT(other.out, HasSubstr("walk_lafan2.csv (LAFAN1 layout at 12.5 fps)"));
  std::istringstream lafan2(read_file(path("walk_lafan2.csv")));
  rows = 0;
  while (std::getline(lafan2, line)) ++rows;
  EXPECT_NEAR(rows, (t.duration_s() + 2.0 / 30) * 12.5 + 1, 1.5);
  EXPECT_EQ(read_trajectory_file(path("walk2.json")).velocities.size(), 0);  // positions only
  EXPECT_EQ(run_jl2p({"retarget", path("walk.csv"), "--robot", "humanoid_20dof", "--out",
                      path("walk3.json"), "--lafan", path("walk_lafan3.csv"), "--lafan-fps", "0"})
                .exit_code,
            2);
}

TEST_F(RetargetCli, ReadsBvhMotions) {
  write_motion_file(dir_ / "wave.bvh", testing::arm_wave(3.0), Overwrite::kRefuse);
  const auto r =
      run_jl2p({"retarget", path("wave.bvh"), "--robot", "so100_arm", "--out", path("arm.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_trajectory_file(path("arm.csv")).joint_count(), 5);
}

// Mocap of other skeletons and formats reads directly; --skeleton names a map or a file.
TEST_F(RetargetCli, ReadsBvhOfOtherNamingsAndRefusesAnUnknownSkeleton) {
  write_motion_file(dir_ / "wave.bvh", testing::arm_wave(2.0), Overwrite::kRefuse);
  const auto kit = run_jl2p({"retarget", path("wave.bvh"), "--robot", "so100_arm", "--out",
                             path("a.csv"), "--skeleton", "kit"});
  ASSERT_EQ(kit.exit_code, 0) << kit.err;
  const auto wrong = run_jl2p({"retarget", path("wave.bvh"), "--robot", "so100_arm", "--out",
                               path("b.csv"), "--skeleton", "lafan1"});
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(wrong));
  EXPECT_THAT(wrong.err, HasSubstr("its joints match no known skeleton; it has root, BP, BT"));
  const auto unknown = run_jl2p({"retarget", path("wave.bvh"), "--robot", "so100_arm", "--out",
                                 path("c.csv"), "--skeleton", "vicon"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err,
              HasSubstr("--skeleton: unknown skeleton 'vicon' (known: kit, cmu, lafan1, mixamo"));
  const auto xml = run_jl2p(
      {"retarget", path("missing_mmm.xml"), "--robot", "so100_arm", "--out", path("d.csv")});
  EXPECT_EQ(xml.exit_code, 2);
  EXPECT_THAT(xml.err, HasSubstr("missing_mmm.xml: no such file"));
  EXPECT_FALSE(std::filesystem::exists(path("b.csv")));
}

TEST_F(RetargetCli, TwoOutputsNamingOneFileAreRefusedBeforeAnyIsWritten) {
  const auto r = run_jl2p({"retarget", path("walk.csv"), "--robot", "humanoid_20dof", "--out",
                           path("same.csv"), "--lafan", path("same.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(r));
  EXPECT_THAT(r.err, HasSubstr("--lafan: names the same file as --out: "));
  EXPECT_FALSE(std::filesystem::exists(path("same.csv")));
}

TEST_F(RetargetCli, ExistingOutputIsKeptUnlessForced) {
  const std::vector<std::string> args = {"retarget",    path("walk.csv"), "--robot",
                                         "wheeled_arm", "--out",          path("w.csv")};
  ASSERT_EQ(run_jl2p(args).exit_code, 0);
  write_file_atomically(dir_ / "w.csv", Overwrite::kReplace,
                        [](std::ostream& o) { o << "mine\n"; });
  const auto refused = run_jl2p(args);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(refused));
  EXPECT_THAT(refused.err, HasSubstr("w.csv: exists; pass --force to replace it"));
  EXPECT_EQ(read_file(path("w.csv")), "mine\n");
  auto forced = args;
  forced.push_back("--force");
  EXPECT_EQ(run_jl2p(forced).exit_code, 0);
  EXPECT_EQ(read_trajectory_file(path("w.csv")).joint_count(), 7);
}

TEST_F(RetargetCli, BadInputIsOneClearErrorAndNoOutput) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{path("walk.csv"), "--robot", "nao", "--out", path("o.csv")},
       "--robot: unknown robot 'nao' (known: "},
      {{path("missing.csv"), "--robot", "so100_arm", "--out", path("o.csv")},
       "missing.csv: no such file"},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.txt")},
       "unknown trajectory file type '.txt'"},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--rate", "-5"},
       "--rate: must be a number in [1, 2000] Hz, got "},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--rate", "0"},
       "--rate: must be a number in [1, 2000] Hz, got 0"},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--rate", "nan"},
       "--rate: must be a number in [1, 2000] Hz, got nan"},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--rate", "1e7"},
       "--rate: must be a number in [1, 2000] Hz, got 1e7"},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--rate", "1e-9"},
       "--rate: must be a number in [1, 2000] Hz, got 1e-9"},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--rate", "0x10"},
       "--rate: must be a number in [1, 2000] Hz, got 0x10"},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--rate", ""},
       "--rate: must be a number in [1, 2000] Hz, got "},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--rate", "inf"},
       "--rate: must be a number in [1, 2000] Hz, got inf"},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--fit", "fast"},
       "--fit: fast not in {time,amplitude,auto,none}"},
      {{path("collapsed.csv"), "--robot", "humanoid_20dof", "--out", path("o.csv")},
       "collapsed.csv: the bone root -> BP has no length"},
      {{path("walk.csv"), "--robot", "wheeled_arm", "--out", path("o.csv"), "--lafan",
        path("l.csv")},
       "--lafan: the LAFAN layout needs a floating-base humanoid; robot 'wheeled_arm' has a planar "
       "base"},
  };
  for (const Case& c : cases) {
    auto args = c.args;
    args.insert(args.begin(), "retarget");
    const auto r = run_jl2p(args);
    EXPECT_EQ(r.exit_code, 2) << c.message;
    EXPECT_TRUE(is_one_error_line(r));
    EXPECT_THAT(r.err, HasSubstr(c.message));
    EXPECT_FALSE(std::filesystem::exists(path("o.csv")));
    EXPECT_FALSE(std::filesystem::exists(path("l.csv")));
  }
}

// A pose of upper_body_11dof inside its limits and away from rest (radians).
const std::vector<std::pair<std::string, double>> kUpperBodyPose = {
    {"torso_yaw", 0.5},         {"head_pan", -0.3},         {"head_tilt", 0.2},
    {"l_shoulder_pitch", -1.0}, {"l_shoulder_roll", 0.5},   {"l_shoulder_yaw", 0.3},
    {"l_elbow", -1.0},          {"r_shoulder_pitch", -1.5}, {"r_shoulder_roll", -0.4},
    {"r_shoulder_yaw", -0.2},   {"r_elbow", -0.8}};

void write_yaml_pose(const std::filesystem::path& file,
                     const std::vector<std::pair<std::string, double>>& pose) {
  write_file_atomically(file, Overwrite::kRefuse, [&](std::ostream& o) {
    o << "# joint: radians\n";
    for (const auto& [name, value] : pose) o << name << ": " << value << "\n";
  });
}

TEST_F(RetargetCli, StartsFromAGivenPoseAndRampsIntoTheMotionWithinLimits) {
  const Mapping m = load_mapping(resolve_robot_mapping("upper_body_11dof", "test"));
  Eigen::VectorXd expected(m.ik_model->dof_count());
  for (const auto& [name, value] : kUpperBodyPose) expected[*m.ik_model->find_dof(name)] = value;
  write_yaml_pose(dir_ / "pose.yaml", kUpperBodyPose);
  // The same pose as a one-row CSV, with a time column as a trajectory CSV has.
  write_file_atomically(dir_ / "pose.csv", Overwrite::kRefuse, [&](std::ostream& o) {
    o << "# current pose\ntime_s";
    for (const auto& entry : kUpperBodyPose) o << "," << entry.first;
    o << "\n12.5";
    for (const auto& entry : kUpperBodyPose) o << "," << entry.second;
    o << "\n";
  });
  for (const std::string rate : {"", "100"}) {
    for (const std::string pose : {"pose.yaml", "pose.csv"}) {
      const std::string out = path("from_" + pose + rate + ".csv");
      std::vector<std::string> args = {"retarget",         path("wave.json"), "--robot",
                                       "upper_body_11dof", "--out",           out,
                                       "--start-pose",     path(pose)};
      if (!rate.empty()) args.insert(args.end(), {"--rate", rate});
      const auto r = run_jl2p(args);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_THAT(r.out, HasSubstr("from the start pose " + path(pose)));
      const JointTrajectory t = read_trajectory_file(out);
      ASSERT_EQ(t.joint_names, m.ik_model->dof_names());
      EXPECT_LT((t.positions.row(0).transpose() - expected).cwiseAbs().maxCoeff(), 1e-12)
          << pose << " at rate '" << rate << "'";
      EXPECT_TRUE(testing::within_limits(t, m.ik_model->dof_limits())) << pose << " " << rate;
      // It ramps away from the pose into the wave (the wave starts near rest, not there).
      EXPECT_GT((t.positions.row(t.step_count() / 2).transpose() - expected).norm(), 0.5);
    }
  }
  // "rest" is the default.
  const auto rest = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof", "--out",
                              path("rest.csv"), "--start-pose", "rest"});
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  EXPECT_EQ(Eigen::VectorXd(read_trajectory_file(path("rest.csv")).positions.row(0).transpose()),
            m.ik_model->rest_pose());
}

TEST_F(RetargetCli, ABadStartPoseIsOneClearErrorNamingTheFileAndJoint) {
  auto with = [](std::vector<std::pair<std::string, double>> pose, const std::string& joint,
                 std::optional<double> value) {
    const auto it = std::find_if(pose.begin(), pose.end(),
                                 [&](const auto& entry) { return entry.first == joint; });
    if (it != pose.end()) pose.erase(it);
    if (value) pose.emplace_back(joint, *value);
    return pose;
  };
  write_yaml_pose(dir_ / "unknown.yaml", with(kUpperBodyPose, "r_elbw", 0.0));
  write_yaml_pose(dir_ / "missing.yaml", with(kUpperBodyPose, "r_elbow", std::nullopt));
  write_yaml_pose(dir_ / "outside.yaml", with(kUpperBodyPose, "r_elbow", 0.5));
  write_file_atomically(dir_ / "two_rows.csv", Overwrite::kRefuse,
                        [](std::ostream& o) { o << "torso_yaw\n0\n0.1\n"; });
  write_file_atomically(dir_ / "outside.csv", Overwrite::kRefuse,
                        [](std::ostream& o) { o << "head_tilt\n1.5\n"; });
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"unknown.yaml",
       "unknown.yaml:13:9: r_elbw: robot 'upper_body_11dof' has no movable "
       "joint 'r_elbw'"},
      {"missing.yaml", "missing.yaml:2:1: missing joint r_elbow of robot 'upper_body_11dof'"},
      {"outside.yaml",
       "outside.yaml:12:10: r_elbow: joint 'r_elbow' = 0.5 is outside its "
       "position limits [-2.3, 0]"},
      {"two_rows.csv", "two_rows.csv: a start pose has exactly one row"},
      {"outside.csv",
       "outside.csv: column 'head_tilt': joint 'head_tilt' = 1.5 is outside its "
       "position limits [-0.6, 0.8]"},
      {"absent.yaml", "absent.yaml"},
      {"pose.txt", "pose.txt: unknown start pose file type '.txt'"},
  };
  for (const auto& [file, message] : cases) {
    const auto r = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof", "--out",
                             path("o.csv"), "--start-pose", path(file)});
    EXPECT_EQ(r.exit_code, 2) << file;
    EXPECT_TRUE(is_one_error_line(r)) << r.err;
    EXPECT_THAT(r.err, HasSubstr(message));
    EXPECT_FALSE(std::filesystem::exists(path("o.csv")));
  }
}

TEST_F(RetargetCli, FitNoneKeepsTheHumansTimingAndSaysSo) {
  const auto r = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof", "--out",
                           path("traj.csv"), "--fit", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("unreachable frames: 0 of 121"));
  EXPECT_THAT(r.out, HasSubstr("fit: none (the human's timing and size"));
}

// --fit amplitude keeps every frame at the person's timing and says how small the motion got;
// the old --time-scaling still works (auto = --fit time), with a warning, and not beside --fit.
TEST_F(RetargetCli, FitAmplitudeKeepsTheTimingAndTheOldOptionStillWorks) {
  const auto amplitude = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof",
                                   "--out", path("a.csv"), "--fit", "amplitude"});
  ASSERT_EQ(amplitude.exit_code, 0) << amplitude.err;
  EXPECT_THAT(amplitude.out, HasSubstr("fit: amplitude; timing kept over 121 of the person's"));
  const auto old = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof", "--out",
                             path("t.csv"), "--time-scaling", "auto"});
  ASSERT_EQ(old.exit_code, 0) << old.err;
  EXPECT_THAT(old.err, HasSubstr("--time-scaling is deprecated: use --fit time"));
  EXPECT_THAT(old.out, HasSubstr("fit: time; "));
  const auto both = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof", "--out",
                              path("b.csv"), "--fit", "time", "--time-scaling", "none"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(both)) << both.err;
  EXPECT_FALSE(std::filesystem::exists(path("b.csv")));
}

TEST_F(RetargetCli, BadRegularisationAndPostureWeightsNameTheFileKeyAndValue) {
  const std::string robot = (std::filesystem::path(JL2P_ROBOTS_DIR) / "so100_arm.urdf").string();
  struct Case {
    std::string yaml;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"regularisation: {damping: -0.5}\n",
       "bad_mapping.yaml:2:27: regularisation.damping: must be 0 to 1e+06, got -0.5"},
      {"regularisation: {singular_damping: .nan}\n",
       "regularisation.singular_damping: expected a finite number"},
      {"regularisation: {smoothnes: 1}\n", "smoothnes"},
      {"posture: {torso_yaw: 1}\n",
       "posture.torso_yaw: robot 'so100_arm' has no joint 'torso_yaw'"},
      {"posture: {shoulder_pan: -2}\n",
       "posture.shoulder_pan: a weight must not be negative, got -2"},
      {"posture: [shoulder_pan]\n", "posture: expected a map of joint name to weight"},
  };
  for (const Case& c : cases) {
    std::filesystem::remove(dir_ / "bad_mapping.yaml");
    write_file_atomically(dir_ / "bad_mapping.yaml", Overwrite::kRefuse, [&](std::ostream& o) {
      o << "robot: " << robot << "\n"
        << c.yaml
        << "targets:\n  - position: {robot: gripper_tip, human: RW, anchor: {robot: upper_arm, "
           "human: RS}}\n";
    });
    const auto r = run_jl2p({"retarget", path("walk.csv"), "--robot", path("bad_mapping.yaml"),
                             "--out", path("o.csv")});
    EXPECT_EQ(r.exit_code, 2) << c.yaml;
    EXPECT_TRUE(is_one_error_line(r)) << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message));
    EXPECT_FALSE(std::filesystem::exists(path("o.csv")));
  }
}

TEST_F(RetargetCli, ABadMappingNamesItsFileAndKey) {
  write_file_atomically(dir_ / "bad_mapping.yaml", Overwrite::kRefuse, [](std::ostream& o) {
    o << "robot: " << (std::filesystem::path(JL2P_ROBOTS_DIR) / "so100_arm.urdf").string() << "\n"
      << "targets:\n  - position: {robot: gripper_tip, human: RWrist, anchor: {robot: upper_arm, "
         "human: RS}}\n";
  });
  const auto r = run_jl2p(
      {"retarget", path("walk.csv"), "--robot", path("bad_mapping.yaml"), "--out", path("o.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(r));
  EXPECT_THAT(r.err, HasSubstr("bad_mapping.yaml:3:"));
  EXPECT_THAT(r.err, HasSubstr("targets[0].position.human"));
  EXPECT_THAT(r.err, HasSubstr("RWrist"));
}

}  // namespace
}  // namespace jl2p
