// `jl2p retarget` as a user runs it: motion files in, trajectory files out, one-line errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "human_motion.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/retarget/mapping.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/retarget/trajectory_io.hpp"
#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/temp_dir.hpp"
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
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  testing::TempDir dir_;
};

TEST_F(RetargetCli, WritesACsvAtTheControllerRateWithinTheRobotsLimits) {
  const auto r = run_jl2p({"retarget", path("wave.json"), "--robot", "upper_body_11dof", "--out",
                       path("traj.csv"), "--rate", "100", "--degrees", "--velocities"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("keypoint error (mm): median"));
  EXPECT_THAT(r.out, HasSubstr("unreachable frames: 0 of 121"));
  EXPECT_THAT(read_file(path("traj.csv")), HasSubstr("revolute joints deg, deg/s, deg/s^2"));
  const JointTrajectory t = read_trajectory_file(path("traj.csv"));  // back in radians
  const Mapping m = load_mapping(resolve_robot_mapping("upper_body_11dof", "test"));
  EXPECT_EQ(t.joint_names, m.model->dof_names());
  EXPECT_NEAR(t.times_s[1], 0.01, 1e-12);
  EXPECT_EQ(t.velocities.rows(), t.step_count());
  EXPECT_TRUE(testing::within_limits(t, m.model->dof_limits()));
  // The file starts at the rest pose.
  EXPECT_EQ(Eigen::VectorXd(t.positions.row(0).transpose()), m.model->rest_pose());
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
  EXPECT_EQ(rows, t.step_count());
}

TEST_F(RetargetCli, ReadsBvhMotions) {
  write_motion_file(dir_ / "wave.bvh", testing::arm_wave(3.0), Overwrite::kRefuse);
  const auto r =
      run_jl2p({"retarget", path("wave.bvh"), "--robot", "so100_arm", "--out", path("arm.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_trajectory_file(path("arm.csv")).joint_count(), 5);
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
       "--rate: must be a positive"},
      {{path("walk.csv"), "--robot", "so100_arm", "--out", path("o.csv"), "--rate", "0"},
       "--rate: must be a positive"},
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
