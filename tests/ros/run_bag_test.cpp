// `jl2p run --bag`: the bag holds the planned trajectory (equal to the --csv file), one
// measured joint state per control cycle of the dry run, and the human skeleton per motion
// frame, read back with rosbag; an existing bag is refused before anything runs. C++17 (the
// ROS message headers); built where librosbag is.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/process.hpp"
#include "jl2p/testing/temp_dir.hpp"

namespace jl2p {
namespace {

// The rows of a trajectory CSV (comment lines skipped): the header's names, then numbers.
std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream cell_stream(line);
    for (std::string cell; std::getline(cell_stream, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(RunBag, HoldsTheTrajectoryTheJointStatesAndTheHumanMotion) {
  testing::TempDir dir;
  const std::string bag_path = (dir / "run.bag").string();
  const std::string csv_path = (dir / "run.csv").string();
  const auto result = testing::run_jl2p({"run", "a person waves with the right hand", "--robot",
                                         "upper_body_11dof", "--dry-run", "--bag", bag_path,
                                         "--csv", csv_path, "--log", (dir / "log.csv").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, ::testing::HasSubstr("wrote " + bag_path));

  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  std::vector<trajectory_msgs::JointTrajectory> trajectories;
  std::vector<sensor_msgs::JointState> states;
  std::size_t skeletons = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    if (auto t = m.instantiate<trajectory_msgs::JointTrajectory>()) trajectories.push_back(*t);
    if (auto s = m.instantiate<sensor_msgs::JointState>()) states.push_back(*s);
    if (auto h = m.instantiate<visualization_msgs::MarkerArray>()) {
      ASSERT_EQ(h->markers.size(), 2u);
      EXPECT_EQ(h->markers[1].points.size(), 21u);  // the KIT joints
      ++skeletons;
    }
  }
  // The planned trajectory, once, equal to the --csv file (positions in the same order).
  ASSERT_EQ(trajectories.size(), 1u);
  const auto rows = csv_rows(csv_path);
  const trajectory_msgs::JointTrajectory& t = trajectories[0];
  ASSERT_EQ(t.points.size() + 1, rows.size());
  const std::size_t n = t.joint_names.size();
  for (std::size_t j = 0; j < n; ++j) EXPECT_EQ(rows[0][1 + j], t.joint_names[j]);
  for (std::size_t k = 0; k < t.points.size(); k += 17) {
    EXPECT_NEAR(t.points[k].time_from_start.toSec(), std::stod(rows[k + 1][0]), 1e-9);
    for (std::size_t j = 0; j < n; ++j) {
      EXPECT_DOUBLE_EQ(t.points[k].positions[j], std::stod(rows[k + 1][1 + j]));
      EXPECT_DOUBLE_EQ(t.points[k].accelerations[j], std::stod(rows[k + 1][1 + 2 * n + j]));
    }
  }
  // One measured state per logged control cycle (the --log file's rows), in time order.
  EXPECT_EQ(csv_rows((dir / "log.csv").string()).size() - 1, states.size());
  ASSERT_GT(states.size(), 100u);
  EXPECT_EQ(states.front().name.size(), states.front().position.size());
  for (std::size_t k = 1; k < states.size(); ++k)
    EXPECT_GT(states[k].header.stamp, states[k - 1].header.stamp);
  // Velocities with the positions: the central differences of the measured positions, so the
  // waving arm's are not all zero.
  double fastest = 0.0;
  for (std::size_t k = 1; k + 1 < states.size(); ++k) {
    ASSERT_EQ(states[k].velocity.size(), states[k].position.size());
    const double dt = (states[k + 1].header.stamp - states[k - 1].header.stamp).toSec();
    for (std::size_t j = 0; j < states[k].position.size(); ++j) {
      const double v = (states[k + 1].position[j] - states[k - 1].position[j]) / dt;
      EXPECT_NEAR(states[k].velocity[j], v, 1e-6 * (1.0 + std::abs(v)));
      fastest = std::max(fastest, std::abs(states[k].velocity[j]));
    }
  }
  EXPECT_GT(fastest, 0.5);  // rad/s
  EXPECT_GT(skeletons, 10u);
  // The bag lasts as long as its joint states (what `rosbag info` reports as its duration).
  rosbag::View all(bag);
  EXPECT_NEAR((all.getEndTime() - all.getBeginTime()).toSec(),
              (states.back().header.stamp - trajectories[0].header.stamp).toSec(), 1e-6);
}

TEST(RunBag, AnExistingBagIsRefusedBeforeAnythingRuns) {
  testing::TempDir dir;
  const std::string bag_path = (dir / "run.bag").string();
  std::ofstream(bag_path) << "mine";
  const auto result =
      testing::run_jl2p({"run", "a person waves", "--robot", "upper_body_11dof", "--dry-run",
                         "--bag", bag_path, "--csv", (dir / "run.csv").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(testing::is_one_error_line(result));
  EXPECT_THAT(result.err, ::testing::HasSubstr("exists; pass --force to replace it"));
  std::ifstream in(bag_path);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "mine");
  EXPECT_FALSE(std::ifstream((dir / "run.csv").string()).good());  // nothing was written
}

// A disk that fills while the bag is written (here the file-size limit, as `ulimit -f` sets
// it): one error line naming the bag, exit 1, neither the bag nor its temporary left.
TEST(RunBag, AFullDiskIsOneErrorAndLeavesNoFile) {
  testing::TempDir dir;
  const std::string bag_path = (dir / "run.bag").string();
  const auto result = testing::run_process(
      {"/bin/sh", "-c",
       "ulimit -f 64 && exec \"$0\" -q run 'a person waves with the right hand' --robot "
       "upper_body_11dof --dry-run --bag \"$1\"",
       JL2P_CLI_PATH, bag_path});
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_TRUE(testing::is_one_error_line(result)) << result.err;
  EXPECT_THAT(result.err, ::testing::HasSubstr(bag_path + ": could not write the bag"));
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace jl2p
