#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "jl2p/retarget/start_pose.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kRobots = std::filesystem::path(JL2P_CONFIG_DIR) / "robots";

void write(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, Overwrite::kRefuse, [&](std::ostream& o) { o << text; });
}

// Every joint of the 20-DOF humanoid, bent knees and elbows (radians).
std::string humanoid_pose_yaml() {
  std::string yaml;
  const Mapping m = load_mapping(kRobots / "humanoid_20dof_mapping.yaml");
  for (const std::string& name : m.robot->dof_names()) {
    const bool knee = name.find("knee") != std::string::npos;
    const bool elbow = name.find("elbow") != std::string::npos;
    yaml += name + ": " + (knee ? "0.4" : elbow ? "-0.6" : "0") + "\n";
  }
  return yaml;
}

TEST(StartPose, AMovingBaseStartsAtRestUnlessGiven) {
  const Mapping m = load_mapping(kRobots / "humanoid_20dof_mapping.yaml");
  testing::TempDir dir;
  write(dir / "pose.yaml", humanoid_pose_yaml());
  const Eigen::VectorXd pose = load_start_pose(dir / "pose.yaml", m);
  ASSERT_EQ(pose.size(), m.ik_model->dof_count());
  const Eigen::VectorXd rest = m.ik_model->rest_pose();
  const std::vector<std::string> names = m.ik_model->dof_names();
  for (int j = 0; j < m.ik_model->dof_count(); ++j) {
    const std::string& name = names[static_cast<std::size_t>(j)];
    if (name.rfind("base_", 0) == 0) {
      EXPECT_EQ(pose[j], rest[j]) << name;  // standing height, origin, heading +x
    } else {
      EXPECT_EQ(pose[j], name.find("knee") != std::string::npos    ? 0.4
                         : name.find("elbow") != std::string::npos ? -0.6
                                                                   : 0.0)
          << name;
    }
  }
  write(dir / "turned.yaml", humanoid_pose_yaml() + "base_yaw: 1.25\nbase_x: -0.5\n");
  const Eigen::VectorXd turned = load_start_pose(dir / "turned.yaml", m);
  EXPECT_EQ(turned[*m.ik_model->find_dof("base_yaw")], 1.25);
  EXPECT_EQ(turned[*m.ik_model->find_dof("base_x")], -0.5);
  // A tilt beyond the base's max_tilt is outside the base's limits.
  write(dir / "tilted.yaml", humanoid_pose_yaml() + "base_pitch: 1.5\n");
  EXPECT_THAT(testing::input_error_of([&] { load_start_pose(dir / "tilted.yaml", m); }),
              HasSubstr("tilted.yaml:21:13: base_pitch: joint 'base_pitch' = 1.5 is outside its "
                        "position limits [-1.2, 1.2]"));
}

TEST(StartPose, ACsvRowNamesItsColumnsAndRejectsRepeats) {
  const Mapping m = load_mapping(kRobots / "so100_arm_mapping.yaml");
  testing::TempDir dir;
  std::string header, row;
  for (const std::string& name : m.robot->dof_names()) {
    header += (header.empty() ? "" : ",") + name;
    row += (row.empty() ? "" : ",") + std::string("0.1");
  }
  write(dir / "pose.csv", header + "\n" + row + "\n");
  EXPECT_EQ(load_start_pose(dir / "pose.csv", m), Eigen::VectorXd::Constant(5, 0.1));
  const std::string first = m.robot->dof_names()[0];
  write(dir / "twice.csv", header + "," + first + "\n" + row + ",0.2\n");
  EXPECT_EQ(testing::input_error_of([&] { load_start_pose(dir / "twice.csv", m); }),
            (dir / "twice.csv").string() + ": column '" + first + "': joint '" + first +
                "' is given twice");
  write(dir / "empty.csv", header + "\n");
  EXPECT_THAT(testing::input_error_of([&] { load_start_pose(dir / "empty.csv", m); }),
              HasSubstr("exactly one row of joint values, this file has 0"));
  write(dir / "list.yaml", "[0.1, 0.2]\n");
  EXPECT_THAT(testing::input_error_of([&] { load_start_pose(dir / "list.yaml", m); }),
              HasSubstr("list.yaml:1:1: expected a map of joint name: value"));
}

}  // namespace
}  // namespace jl2p
