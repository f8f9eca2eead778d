// URDF export: every shipped robot written as URDF reads back (urdfdom) as the same robot:
// joints, kinds, position and velocity limits, and the same frame positions at random poses;
// `check_urdf` (liburdfdom-tools) accepts each file where it is installed.
#include "jl2p/retarget/urdf_export.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/testing/process.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "shipped_mapping.hpp"

namespace jl2p {
namespace {

TEST(UrdfExport, EveryShippedRobotReadsBackAsTheSameRobot) {
  std::mt19937 random(7);
  for (const std::string robot :
       {"upper_body_11dof", "humanoid_20dof", "so100_arm", "wheeled_arm"}) {
    SCOPED_TRACE(robot);
    const Mapping mapping = testing::shipped_mapping(robot);
    const RobotModel& model = *mapping.robot;
    std::ostringstream urdf;
    write_robot_urdf(urdf, model);
    const RobotModel back = parse_robot_urdf(urdf.str(), robot + ".urdf");
    EXPECT_EQ(back.name(), model.name());
    ASSERT_EQ(back.dof_names(), model.dof_names());
    EXPECT_EQ(back.dof_kinds(), model.dof_kinds());
    const auto a = model.dof_limits(), b = back.dof_limits();
    for (std::size_t j = 0; j < a.size(); ++j) {
      EXPECT_NEAR(a[j].lower, b[j].lower, 1e-12);
      EXPECT_NEAR(a[j].upper, b[j].upper, 1e-12);
      EXPECT_EQ(a[j].velocity, b[j].velocity);
    }
    // The same kinematics: every frame of the model (tool points are links of the URDF) in the
    // same place at random poses within the limits.
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q(model.dof_count());
      for (int j = 0; j < model.dof_count(); ++j) {
        const JointLimits& l = a[static_cast<std::size_t>(j)];
        const double lo = std::isfinite(l.lower) ? l.lower : -3.0;
        const double hi = std::isfinite(l.upper) ? l.upper : 3.0;
        q[j] = std::uniform_real_distribution<double>(lo, hi)(random);
      }
      const auto expected = frame_positions(model, q);
      const auto got = frame_positions(back, q);
      for (std::size_t f = 0; f < model.frames().size(); ++f) {
        const auto other = back.find_frame(model.frames()[f].name);
        ASSERT_TRUE(other.has_value()) << model.frames()[f].name;
        EXPECT_LT((expected[f] - got[static_cast<std::size_t>(*other)]).norm(), 1e-9)
            << model.frames()[f].name;
      }
    }
  }
}

TEST(UrdfExport, CheckUrdfAcceptsEveryShippedRobot) {
  const std::filesystem::path check_urdf = "/usr/bin/check_urdf";
  if (!std::filesystem::exists(check_urdf))
    GTEST_SKIP() << "check_urdf not installed (liburdfdom-tools: scripts/install-deps.sh)";
  testing::TempDir dir;
  for (const std::string robot :
       {"upper_body_11dof", "humanoid_20dof", "so100_arm", "wheeled_arm"}) {
    const auto path = dir / (robot + ".urdf");
    std::ofstream(path) << [&] {
      std::ostringstream urdf;
      write_robot_urdf(urdf, *testing::shipped_mapping(robot).robot);
      return urdf.str();
    }();
    const auto result = testing::run_process({check_urdf.string(), path.string()});
    EXPECT_EQ(result.exit_code, 0) << robot << ":\n" << result.out;
  }
}

}  // namespace
}  // namespace jl2p
