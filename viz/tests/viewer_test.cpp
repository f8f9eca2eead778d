// The viewer page: self-contained, the scene embedded intact, the robot's stick figure from
// forward kinematics.
#include "jl2p/viz/viewer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "human_motion.hpp"
#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p::viz {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The JSON inside <script id="jl2p-scene" ...> ... </script>.
nlohmann::json embedded_scene(const std::string& page) {
  const std::string open = "<script id=\"jl2p-scene\" type=\"application/json\">";
  const std::size_t begin = page.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t start = begin + open.size();
  const std::size_t end = page.find("</script>", start);
  return nlohmann::json::parse(page.substr(start, end - start));
}

TEST(Viewer, ThePageFetchesNothingAndEmbedsTheMotionToATenthOfAMillimetre) {
  const Motion wave = testing::arm_wave(2.0, 12.5);
  const std::string page = viewer_html({"wave", wave, std::nullopt}, "wave.json");
  // Offline: no external scripts, styles, images or fetches.
  EXPECT_THAT(page, Not(HasSubstr("src=")));
  EXPECT_THAT(page, Not(HasSubstr("<link")));
  EXPECT_THAT(page, Not(HasSubstr("http:")));
  EXPECT_THAT(page, Not(HasSubstr("https:")));
  EXPECT_THAT(page, Not(HasSubstr("fetch(")));
  EXPECT_THAT(page, Not(HasSubstr("@@JL2P_SCENE@@")));
  const auto scene = embedded_scene(page);
  EXPECT_EQ(scene["title"], "wave");
  EXPECT_TRUE(scene["robot"].is_null());
  const auto& human = scene["human"];
  EXPECT_EQ(human["fps"].get<double>(), 12.5);
  ASSERT_EQ(human["frames"].size(), static_cast<std::size_t>(wave.frame_count()));
  EXPECT_EQ(human["joints"][10], "RW");
  EXPECT_EQ(human["parents"][10], 9);
  EXPECT_EQ(human["sides"][10], "right");
  EXPECT_EQ(human["sides"][5], "left");
  EXPECT_EQ(human["sides"][4], "centre");
  for (int f = 0; f < wave.frame_count(); ++f) {
    for (int c = 0; c < 63; ++c) {
      ASSERT_NEAR(human["frames"][f][c].get<double>(), wave.positions()(f, c), 0.05 + 1e-9);
    }
  }
}

TEST(Viewer, ATitleWithAClosingScriptTagCannotEndTheDataEarly) {
  const std::string title = "a person </script><script>alert(1)</script> waves";
  const std::string page = viewer_html({title, testing::arm_wave(1.0, 12.5), std::nullopt}, "t");
  EXPECT_THAT(page, Not(HasSubstr("</script><script>alert")));
  EXPECT_EQ(embedded_scene(page)["title"], title);
}

TEST(Viewer, RobotPointsAreTheForwardKinematicsOfEveryStepInTheViewersFrame) {
  const Mapping mapping = load_mapping(JL2P_ROBOTS_DIR "/upper_body_11dof_mapping.yaml");
  const Motion wave = testing::arm_wave(2.0, 12.5);
  const RetargetResult result = retarget_motion(mapping, wave, "wave");
  const RobotAnimation robot = animate_robot(mapping, result);
  const JointTrajectory& t = result.ik.trajectory;
  ASSERT_EQ(robot.point_positions.rows(), t.step_count());
  ASSERT_EQ(robot.point_names.size(), robot.point_parents.size());
  ASSERT_EQ(robot.point_positions.cols(), 3 * static_cast<Eigen::Index>(robot.point_names.size()));
  // Every named frame of the model is a point, at FK(q) converted to mm with y up.
  const RobotModel& model = *mapping.ik_model;
  for (const int step : {0, t.step_count() / 2, t.step_count() - 1}) {
    const auto world = frame_positions(model, t.positions.row(step).transpose());
    for (std::size_t f = 0; f < model.frames().size(); ++f) {
      const auto it =
          std::find(robot.point_names.begin(), robot.point_names.end(), model.frames()[f].name);
      ASSERT_NE(it, robot.point_names.end()) << model.frames()[f].name;
      const auto p = static_cast<Eigen::Index>(it - robot.point_names.begin());
      const Eigen::Vector3d shown = robot.point_positions.block<1, 3>(step, 3 * p).transpose();
      EXPECT_NEAR(
          (shown - 1000.0 * Eigen::Vector3d(world[f].y(), world[f].z(), world[f].x())).norm(), 0.0,
          1e-9);
    }
  }
  // Each step shows the last human frame solved at or before it: 0 during the ramp, then
  // frame k at its step, the last frame while braking.
  ASSERT_EQ(robot.human_frame.size(), static_cast<std::size_t>(t.step_count()));
  ASSERT_EQ(result.human_frames.size(), result.ik.frames.size());
  for (std::size_t k = 0; k < result.ik.frames.size(); ++k) {
    EXPECT_EQ(robot.human_frame[static_cast<std::size_t>(result.ik.frames[k].step)],
              static_cast<int>(std::lround(result.human_frames[k])));
  }
  EXPECT_EQ(robot.human_frame.back(), wave.frame_count() - 1);
  // The embedded joints carry their limits, revolute ones in degrees.
  const auto scene = embedded_scene(viewer_html({"wave", wave, robot}, "wave"));
  const auto& joints = scene["robot"]["joints"];
  ASSERT_EQ(joints.size(), static_cast<std::size_t>(t.joint_count()));
  const JointLimits& limits = t.limits[0];
  EXPECT_EQ(joints[0]["unit"], "deg");
  EXPECT_NEAR(joints[0]["upper"].get<double>(), limits.upper * 180.0 / 3.14159265358979323846,
              1e-9);
  EXPECT_NEAR(joints[0]["values"][5].get<double>(),
              t.positions(5, 0) * 180.0 / 3.14159265358979323846, 1e-3);
}

TEST(Viewer, AFloatingBaseHidesItsVirtualLinks) {
  const Mapping mapping = load_mapping(JL2P_ROBOTS_DIR "/humanoid_20dof_mapping.yaml");
  const Motion walk = testing::walk(1.0, 12.5);
  const RobotAnimation robot = animate_robot(mapping, retarget_motion(mapping, walk, "walk"));
  const RobotModel& model = *mapping.ik_model;
  const std::string& root = mapping.robot->links()[0].name;
  for (std::size_t p = 0; p < robot.point_names.size(); ++p) {
    const bool virtual_link =
        p < model.links().size() && !mapping.robot->find_link(robot.point_names[p]);
    EXPECT_EQ(robot.point_visible[p], !virtual_link) << robot.point_names[p];
    if (robot.point_names[p] == root) {
      EXPECT_EQ(robot.point_parents[p], -1);
    }
  }
}

// A robot without URDF visuals is drawn as capsules along its chain; one with visuals (the
// SO-100's URDF) by its boxes, cylinders and spheres, placed by forward kinematics.
TEST(Viewer, RobotsAreDrawnByTheirUrdfVisualsOrAsCapsules) {
  const Motion wave = testing::arm_wave(2.0, 12.5);
  const Mapping upper = load_mapping(JL2P_ROBOTS_DIR "/upper_body_11dof_mapping.yaml");
  const RobotAnimation capsules = animate_robot(upper, retarget_motion(upper, wave, "wave"));
  EXPECT_TRUE(capsules.visuals.empty());
  EXPECT_GE(capsules.bodies.size(), 11u);
  int left = 0, right = 0;
  for (const RobotBody& b : capsules.bodies) {
    left += b.side == "left";
    right += b.side == "right";
    EXPECT_GT(b.radius_mm, 9.9);
  }
  EXPECT_GT(left, 2);
  EXPECT_EQ(left, right);

  const Mapping arm = load_mapping(JL2P_ROBOTS_DIR "/so100_arm_mapping.yaml");
  const RetargetResult result = retarget_motion(arm, wave, "wave");
  const RobotAnimation a = animate_robot(arm, result);
  ASSERT_EQ(a.visuals.size(), 7u);  // one per link of so100_arm.urdf
  EXPECT_TRUE(a.bodies.empty());    // every link has its visual
  const RobotModel& model = *arm.ik_model;
  ASSERT_EQ(a.visuals[0].shape, "box");  // the base's
  // The base box (0.11 x 0.09 x 0.06 m, centred 0.03 m up; the base never moves): its corner
  // + + + at (55, 45, 60) mm in the robot's frame, i.e. (45, 60, 55) in the viewer's.
  const RobotVisual& box = a.visuals[0];
  EXPECT_EQ(box.points.cols(), 24);
  ASSERT_EQ(box.points.rows(), result.ik.trajectory.step_count());
  EXPECT_NEAR((box.points.block<1, 3>(0, 21) - Eigen::RowVector3d(45, 60, 55)).norm(), 0.0, 1e-6);
  // The gripper tip's sphere sits on the tip frame at every step.
  const RobotVisual& tip = a.visuals.back();
  EXPECT_EQ(tip.shape, "sphere");
  EXPECT_NEAR(tip.radius_mm, 8.0, 1e-9);
  const int tip_frame = *model.find_frame("gripper_tip");
  for (const int step : {0, result.ik.trajectory.step_count() / 2}) {
    const auto world = frame_positions(model, result.ik.trajectory.positions.row(step).transpose());
    const Eigen::Vector3d p = world[static_cast<std::size_t>(tip_frame)];
    EXPECT_NEAR((tip.points.row(step) - 1000.0 * Eigen::RowVector3d(p.y(), p.z(), p.x())).norm(),
                0.0, 1e-6);
  }
  // In the page: the visuals' shapes and frames.
  const auto scene = embedded_scene(viewer_html({"wave", wave, a}, "wave"));
  ASSERT_EQ(scene["robot"]["visuals"].size(), 7u);
  EXPECT_EQ(scene["robot"]["visuals"][1]["shape"], "cylinder");
  EXPECT_EQ(scene["robot"]["visuals"][0]["frames"].size(),
            static_cast<std::size_t>(result.ik.trajectory.step_count()));
}

TEST(Viewer, WritesOnlyHtmlAndKeepsExistingFiles) {
  testing::TempDir dir;
  const ViewerScene scene{"wave", testing::arm_wave(1.0, 12.5), std::nullopt};
  EXPECT_THROW(write_viewer_html(dir / "v.png", scene, "wave", Overwrite::kRefuse), InputError);
  write_viewer_html(dir / "v.html", scene, "wave", Overwrite::kRefuse);
  EXPECT_THAT(read_file(dir / "v.html"), HasSubstr("<!DOCTYPE html>"));
  try {
    write_viewer_html(dir / "v.html", scene, "wave", Overwrite::kRefuse);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("v.html"));
  }
  Motion empty;
  EXPECT_THROW(write_viewer_html(dir / "w.html", {"e", empty, std::nullopt}, "empty.csv",
                                 Overwrite::kRefuse),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "w.html"));
}

}  // namespace
}  // namespace jl2p::viz
