#include "jl2p/retarget/robot_model.hpp"

#include <ceres/jet.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/mutations.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "test_robots.hpp"

namespace jl2p {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

Eigen::Vector3d position_of(const RobotModel& model, const std::string& frame,
                            const Eigen::VectorXd& q) {
  return frame_positions(model, q)[static_cast<std::size_t>(model.frame_index(frame, "test"))];
}

TEST(RobotModel, YamlBuildsTheTreeInConfigurationOrder) {
  const RobotModel model = parse_robot_yaml(testing::kArmYaml, "arm.yaml");
  EXPECT_EQ(model.name(), "test_arm");
  EXPECT_EQ(model.dof_count(), 4);
  EXPECT_EQ(model.dof_names(), (std::vector<std::string>{"elbow", "yaw", "shoulder", "slide"}));
  EXPECT_EQ(model.dof_kinds()[3], JointKind::kPrismatic);
  EXPECT_DOUBLE_EQ(model.dof_limits()[1].velocity, 2.0);
  EXPECT_EQ(model.rest_pose(), (Eigen::Vector4d(0, 0, 0.5, 0)));
  // Parents first, whatever the file order.
  for (const RobotJoint& j : model.joints()) {
    const int parent_joint = model.links()[static_cast<std::size_t>(j.parent_link)].parent_joint;
    if (parent_joint >= 0) {
      EXPECT_LT(&model.joints()[static_cast<std::size_t>(parent_joint)], &j) << j.name;
    }
  }
  EXPECT_TRUE(model.find_frame("tool"));
  EXPECT_TRUE(model.find_frame("fore"));  // links are frames too
  EXPECT_DOUBLE_EQ(model.joints()[0].axis.norm(), 1.0);
}

TEST(RobotModel, ForwardKinematicsMatchesHandComputedPoses) {
  const RobotModel model = parse_robot_yaml(testing::kArmYaml, "arm.yaml");
  // All zero: the arm lies along +x at height 0.1, the slider at x = 0.3 + 0.2. The fixed
  // mount turns the flange 90 deg about z, so the tool's 0.02 offset (x of the flange) points
  // along y of the slider.
  Eigen::Vector4d q(0, 0, 0, 0);  // elbow, yaw, shoulder, slide
  EXPECT_TRUE(position_of(model, "tool", q).isApprox(Eigen::Vector3d(0.5, 0.02, 0.1), 1e-12));
  // Yaw 90 deg: the arm points along +y.
  q << 0, kPi / 2, 0, 0;
  EXPECT_TRUE(position_of(model, "fore", q).isApprox(Eigen::Vector3d(0, 0.3, 0.1), 1e-12));
  // Shoulder +90 deg about y turns +x into -z: the elbow hangs 0.3 below the shoulder.
  q << 0, 0, kPi / 2, 0;
  EXPECT_TRUE(position_of(model, "fore", q).isApprox(Eigen::Vector3d(0, 0, -0.2), 1e-12));
  // Shoulder 0, elbow -90 deg: the forearm points up; slide 0.05 extends it.
  q << -kPi / 2, 0, 0, 0.05;
  EXPECT_TRUE(position_of(model, "slider", q).isApprox(Eigen::Vector3d(0.3, 0, 0.1 + 0.25), 1e-12));
  // A pitch about y leaves the slider's y axis on world y.
  EXPECT_TRUE(position_of(model, "tool", q).isApprox(Eigen::Vector3d(0.3, 0.02, 0.35), 1e-12));
}

TEST(RobotModel, UrdfAndYamlOfTheSameRobotGiveIdenticalKinematics) {
  const RobotModel yaml = parse_robot_yaml(testing::kArmYaml, "arm.yaml");
  const RobotModel urdf = parse_robot_urdf(testing::kArmUrdf, "arm.urdf", 20.0 / 3.0);
  EXPECT_EQ(urdf.dof_names(), yaml.dof_names());
  EXPECT_DOUBLE_EQ(urdf.dof_limits()[0].acceleration, 20.0);  // 20/3 per second x 3 rad/s
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(4);
    for (int i = 0; i < 4; ++i) {
      const JointLimits l = yaml.dof_limits()[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
    }
    const auto a = frame_positions(yaml, q);
    const auto b = frame_positions(urdf, q);
    for (const RobotLink& link : yaml.links()) {
      const auto fa = *yaml.find_frame(link.name);
      const auto fb = *urdf.find_frame(link.name);
      EXPECT_LE((a[static_cast<std::size_t>(fa)] - b[static_cast<std::size_t>(fb)]).norm(), 1e-12)
          << link.name;
    }
  }
}

TEST(RobotModel, ForwardKinematicsWorksOnAutodiffScalars) {
  // The Jet instantiation must agree with doubles, and its derivative with finite differences.
  const RobotModel model = parse_robot_yaml(testing::kArmYaml, "arm.yaml");
  Eigen::Vector4d q(0.3, -0.4, 0.2, 0.01);
  using Jet = ceres::Jet<double, 4>;
  std::array<Jet, 4> qj;
  for (int i = 0; i < 4; ++i) qj[static_cast<std::size_t>(i)] = Jet(q[i], i);
  KinematicsWorkspace<Jet> ws(model);
  forward_kinematics(model, qj.data(), ws);
  const int tool = *model.find_frame("tool");
  const auto pj = frame_position(model, ws, tool);
  const Eigen::Vector3d p = position_of(model, "tool", q);
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(pj[r].a, p[r], 1e-14);
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector4d h = q;
      h[i] += 1e-6;
      const double fd = (position_of(model, "tool", h)[r] - p[r]) / 1e-6;
      EXPECT_NEAR(pj[r].v[i], fd, 1e-5);
    }
  }
}

TEST(RobotModel, MovingBasesAddVirtualJointsBeforeTheRoot) {
  const RobotModel arm = parse_robot_yaml(testing::kArmYaml, "arm.yaml");
  const RobotModel planar = arm.with_base(BaseMotion::kPlanar);
  EXPECT_EQ(planar.dof_names(), (std::vector<std::string>{"base_x", "base_y", "base_yaw", "elbow",
                                                          "yaw", "shoulder", "slide"}));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q << 1.0, 2.0, kPi / 2, 0, 0, 0, 0;
  // Yaw 90 deg: the arm along +y from (1, 2), the tool offset (slider y) along world -x.
  EXPECT_TRUE(
      position_of(planar, "tool", q).isApprox(Eigen::Vector3d(1.0 - 0.02, 2.5, 0.1), 1e-12));
  const RobotModel floating = arm.with_base(BaseMotion::kFloating);
  EXPECT_EQ(floating.dof_count(), 10);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(10);
  f[2] = 0.5;      // base_z
  f[4] = kPi / 2;  // base_pitch: (x, y, z) turns into (z, y, -x)
  EXPECT_TRUE(
      position_of(floating, "tool", f).isApprox(Eigen::Vector3d(0.1, 0.02, 0.5 - 0.5), 1e-12));
  EXPECT_DOUBLE_EQ(floating.dof_limits()[4].upper, BaseLimits{}.max_tilt_rad);
}

std::string yaml_error(const std::string& text) {
  return testing::input_error_of([&] { parse_robot_yaml(text, "bad.yaml"); });
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// A hardware config's limits tighten the model field by field (never loosen it); what changed is
// reported per joint; a joint it does not have, ranges that do not overlap and a rest position
// left outside are errors naming the file and the joint.
TEST(RobotModel, TighterLimitsTightenFieldByFieldAndRefuseWhatCannotHold) {
  const RobotModel arm = parse_robot_yaml(testing::kArmYaml, "arm.yaml");
  const auto limits_of = [](const RobotModel& m, const char* joint) {
    return m.dof_limits()[static_cast<std::size_t>(m.find_dof(joint).value())];
  };
  JointLimits shoulder{-1.0, 4.0, 1.0, 50.0};  // lower, upper, velocity, acceleration
  const RobotJointLimits given[] = {{"shoulder", shoulder}, {"slide", {-1.0, 1.0, 9.0, 0.5}}};
  const RobotModel tight = arm.with_tighter_limits(given, "hw.yaml");
  const JointLimits s = limits_of(tight, "shoulder");
  EXPECT_EQ(s.lower, -1.0);
  EXPECT_EQ(s.upper, 1.5);  // the model's
  EXPECT_EQ(s.velocity, 1.0);
  EXPECT_EQ(s.acceleration, 10.0);  // the model's
  EXPECT_EQ(limits_of(tight, "slide").acceleration, 0.5);
  EXPECT_EQ(limits_of(tight, "yaw").velocity, limits_of(arm, "yaw").velocity);
  EXPECT_EQ(limits_of(arm, "shoulder").lower, -1.5);  // the original is untouched
  EXPECT_THAT(tightened_limits(arm, tight),
              ::testing::ElementsAre("shoulder: lower -1 (robot -1.5), velocity 1 (robot 2)",
                                     "slide: acceleration 0.5 (robot 1)"));
  EXPECT_EQ(limits_used_text(arm, tight, "hw.yaml"),
            "limits: the tighter of the robot model's (test_arm) and hw.yaml's (tighter on 2 "
            "joints: shoulder: lower -1 (robot -1.5), velocity 1 (robot 2); slide: "
            "acceleration 0.5 (robot 1))");
  EXPECT_EQ(limits_used_text(arm, arm, ""), "limits: the robot model's (test_arm)");

  const auto error = [&](const RobotJointLimits& one) {
    return testing::input_error_of([&] { arm.with_tighter_limits({&one, 1}, "hw.yaml"); });
  };
  EXPECT_THAT(error({"mount", shoulder}),
              HasSubstr("hw.yaml: joint 'mount' is not a movable joint of robot 'test_arm'"));
  EXPECT_EQ(error({"shoulder", {2.0, 3.0, 1.0, 1.0}}),
            "hw.yaml: joint 'shoulder': its range [2, 3] and the robot model's [-1.5, 1.5] do "
            "not overlap");
  EXPECT_THAT(error({"shoulder", {-1.0, 0.2, 1.0, 1.0}}),
              HasSubstr("hw.yaml: joint 'shoulder': the robot's rest position 0.5 is outside the "
                        "range [-1, 0.2]"));
}

TEST(RobotModel, BadYamlNamesTheFileAndElement) {
  EXPECT_EQ(yaml_error(testing::kArmYaml), "");
  EXPECT_EQ(
      yaml_error(replace(testing::kArmYaml, "lower: -1.5, upper: 1.5", "lower: 1.6, upper: 1.5")),
      "bad.yaml:24:21: joints[2].limits.lower: joint 'shoulder': lower limit 1.6 is above "
      "upper limit 1.5");
  EXPECT_EQ(yaml_error(replace(testing::kArmYaml, "axis: [0, 0, 1]", "axis: [0, 0, 0]")),
            "bad.yaml:17:11: joints[1].axis: joint 'yaw': axis is zero");
  EXPECT_EQ(
      yaml_error(replace(testing::kArmYaml, "parent: turret", "parent: turet")),
      "bad.yaml:19:5: joints[2]: joint 'shoulder': unknown parent link 'turet' (neither the root "
      "'base' nor the child of a joint)");
  // upper -> fore -> slider -> upper: a cycle.
  std::string cycle = replace(testing::kArmYaml, "parent: turret\n    child: upper",
                              "parent: turret\n    child: upper2");
  cycle = replace(replace(cycle, "child: flange", "child: upper"), "link: flange", "link: fore");
  EXPECT_THAT(yaml_error(cycle),
              HasSubstr("is part of a cycle (its links never reach the root 'base')"));
  EXPECT_EQ(
      yaml_error(replace(testing::kArmYaml, "type: prismatic", "type: hinge")),
      "bad.yaml:27:11: joints[3].type: unknown joint type 'hinge' (expected revolute, continuous, "
      "prismatic or fixed)");
  EXPECT_EQ(
      yaml_error(replace(testing::kArmYaml, "velocity: 3,", "velocty: 3,")),
      "bad.yaml:11:39: joints[0].limits.velocty: unknown key 'velocty' (expected one of: lower, "
      "upper, velocity, acceleration)");
  EXPECT_EQ(yaml_error(replace(testing::kArmYaml, "rest: 0.5", "rest: 2.5")),
            "bad.yaml:25:11: joints[2].rest: rest position is outside the limits");
  EXPECT_EQ(yaml_error(replace(testing::kArmYaml, "link: flange", "link: flang")),
            "bad.yaml:39:5: frames[0]: frame 'tool': unknown link 'flang'");
  EXPECT_THAT(yaml_error(replace(testing::kArmYaml, "child: slider", "child: fore")),
              HasSubstr("parent and child are the same link 'fore'"));
  EXPECT_THAT(yaml_error(replace(testing::kArmYaml, "name: slide", "name: yaw")),
              HasSubstr("joint 'yaw' is defined twice (first at bad.yaml:12:5: joints[1])"));
}

std::string urdf_error(const std::string& text) {
  return testing::input_error_of([&] { parse_robot_urdf(text, "bad.urdf"); });
}

TEST(RobotModel, BadUrdfNamesTheFileAndElement) {
  EXPECT_EQ(urdf_error(testing::kArmUrdf), "");
  EXPECT_EQ(urdf_error(replace(testing::kArmUrdf, R"(lower="-1.5" upper="1.5")",
                               R"(lower="1.6" upper="1.5")")),
            "bad.urdf: joint 'shoulder': lower limit 1.6 is above upper limit 1.5");
  EXPECT_EQ(
      urdf_error(replace(testing::kArmUrdf, R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0 0"/>)")),
      "bad.urdf: joint 'yaw': axis is zero");
  EXPECT_THAT(urdf_error(replace(testing::kArmUrdf, R"(<parent link="turret"/>)",
                                 R"(<parent link="turet"/>)")),
              HasSubstr("bad.urdf: invalid URDF: "));
  EXPECT_THAT(urdf_error("<robot"), HasSubstr("bad.urdf: invalid URDF: "));
}

TEST(RobotModel, UrdfVisualsAreKeptForViewersAndAMeshAsItsStlBoundingBox) {
  testing::TempDir dir;
  write_file_atomically(dir / "part.stl", Overwrite::kRefuse, [](std::ostream& o) {
    o << "solid part\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 0.2 0 0\n"
         "   vertex 0 0.1 0.05\n  endloop\n endfacet\nendsolid part\n";
  });
  write_file_atomically(dir / "r.urdf", Overwrite::kRefuse, [](std::ostream& o) {
    o << R"(<robot name="r">
  <link name="a"><visual><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.2 0.3"/></geometry></visual></link>
  <link name="b">
    <visual><geometry><cylinder radius="0.02" length="0.4"/></geometry></visual>
    <visual><origin xyz="1 0 0"/><geometry><mesh filename="part.stl" scale="2 2 2"/></geometry></visual>
    <visual><geometry><mesh filename="package://elsewhere/missing.dae"/></geometry></visual>
  </link>
  <link name="c"><visual><geometry><sphere radius="0.05"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>
</robot>)";
  });
  const RobotModel model = load_robot_model(dir / "r.urdf");
  const auto& a = model.visuals_of(*model.find_link("a"));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].shape, LinkVisual::Shape::kBox);
  EXPECT_TRUE(a[0].size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(a[0].origin_translation.isApprox(Eigen::Vector3d(0, 0, 0.1)));
  const auto& b = model.visuals_of(*model.find_link("b"));
  ASSERT_EQ(b.size(), 2u);  // the unreadable mesh is left out (with a warning), not an error
  EXPECT_EQ(b[0].shape, LinkVisual::Shape::kCylinder);
  EXPECT_TRUE(b[0].size.isApprox(Eigen::Vector3d(0.02, 0.02, 0.4)));
  // The STL spans (0..0.2, 0..0.1, 0..0.05), scaled by 2: a box 0.4 x 0.2 x 0.1 centred at
  // (0.2, 0.1, 0.05) from the visual's origin (1, 0, 0).
  EXPECT_EQ(b[1].shape, LinkVisual::Shape::kBox);
  EXPECT_TRUE(b[1].size.isApprox(Eigen::Vector3d(0.4, 0.2, 0.1)));
  EXPECT_TRUE(b[1].origin_translation.isApprox(Eigen::Vector3d(1.2, 0.1, 0.05)));
  EXPECT_EQ(model.visuals_of(*model.find_link("c"))[0].shape, LinkVisual::Shape::kSphere);
  // A moving base keeps them.
  const RobotModel moving = model.with_base(BaseMotion::kPlanar);
  EXPECT_EQ(moving.visuals_of(*moving.find_link("b")).size(), 2u);
}

TEST(RobotModel, LoadingPicksTheFormatByExtension) {
  EXPECT_THROW(load_robot_model("robot.sdf"), InputError);
  EXPECT_THROW(load_robot_model("/nonexistent/robot.yaml"), InputError);
}

// Mutants of every shipped robot model are parsed or refused with an InputError, never a crash
// or another exception.
TEST(RobotModel, MutantsOfTheShippedRobotsAreReadOrRefused) {
  std::size_t mutants = 0;
  for (const char* name : {"upper_body_11dof.yaml", "so100_arm.yaml", "humanoid_20dof.yaml"}) {
    const std::string seed = read_file(std::string(JL2P_CONFIG_DIR) + "/robots/" + name);
    for (const std::string& mutant : testing::mutations_of(seed, 200, mutants)) {
      ++mutants;
      try {
        (void)parse_robot_yaml(mutant, name);
      } catch (const InputError&) {
      }
    }
  }
  EXPECT_EQ(mutants, 600u);
}

}  // namespace
}  // namespace jl2p
