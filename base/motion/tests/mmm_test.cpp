#include "jl2p/motion/mmm.hpp"

#include <gtest/gtest.h>

#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/shared_data.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

std::string mmm_error(const std::string& xml) {
  return testing::input_error_of([&] { parse_mmm_motion(xml, "m.xml"); });
}

// Bone length between `joint` and its parent over all frames: max - min, mm.
double bone_length_spread(const Motion& motion, int joint) {
  double lowest = 1e300;
  double highest = 0;
  for (int f = 0; f < motion.frame_count(); ++f) {
    const double length =
        (motion.joint(f, joint) - motion.joint(f, kit::kParents[static_cast<std::size_t>(joint)]))
            .norm();
    lowest = std::min(lowest, length);
    highest = std::max(highest, length);
  }
  return highest - lowest;
}

class KitMotion00001 : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto dir = testing::shared_data_dir();
    if (!dir) GTEST_SKIP() << "shared data not found (set JL2P_SHARED_DATA to ../shared/data)";
    model_ = load_mmm_model(*dir / "kit-ml/mmm_reference_model.xml");
    mmm_ = load_mmm_motion(*dir / "kit-ml/00001_mmm.xml");
  }
  MmmModel model_;
  MmmMotion mmm_;
};

TEST_F(KitMotion00001, ParsesTheReleaseFile) {
  EXPECT_EQ(mmm_.frame_count(), 378);
  EXPECT_DOUBLE_EQ(mmm_.height_m, 1.82);
  ASSERT_EQ(mmm_.joint_names.size(), 44u);
  EXPECT_EQ(mmm_.joint_names.front(), "BLNx_joint");
  EXPECT_EQ(mmm_.joint_names.back(), "RMrot_joint");
  EXPECT_DOUBLE_EQ(mmm_.root_position_mm(0, 2), 973.526);
  EXPECT_DOUBLE_EQ(mmm_.joint_angles(377, 43), -0.261794);
  EXPECT_EQ(model_.nodes.front().name, "root_joint");
  for (std::size_t n = 1; n < model_.nodes.size(); ++n)
    EXPECT_LT(model_.nodes[n].parent, static_cast<int>(n));
}

TEST_F(KitMotion00001, WalksForwardOnTheFloorWithConstantBones) {
  const Motion motion = kit_motion_from_mmm(model_, mmm_, KitScale::kSubjectHeight, "00001");
  ASSERT_EQ(motion.frame_count(), 378);
  EXPECT_NEAR(motion.fps(), 100.0, 1e-9);
  for (int j = 1; j < kit::kJointCount; ++j) {
    EXPECT_LT(bone_length_spread(motion, j), 0.1) << kit::kJointNames[static_cast<std::size_t>(j)];
  }
  // Starts at the origin facing +Z, travels ~1.4 m along +Z and little sideways.
  const Eigen::Vector3d travel = motion.joint(377, kit::kRoot) - motion.joint(0, kit::kRoot);
  EXPECT_NEAR(motion.joint(0, kit::kRoot).x(), 0.0, 1e-9);
  EXPECT_NEAR(motion.joint(0, kit::kRoot).z(), 0.0, 1e-9);
  EXPECT_NEAR(travel.z(), 1400.0, 150.0);
  EXPECT_LT(std::abs(travel.x()), 200.0);
  // Left is +X when facing +Z, the toes are ahead of the ankles, the head above the pelvis.
  EXPECT_GT(motion.joint(0, kit::kLH).x(), motion.joint(0, kit::kRH).x());
  EXPECT_GT(motion.joint(0, kit::kLF).z(), motion.joint(0, kit::kLA).z());
  EXPECT_GT(motion.joint(0, kit::kBUN).y(), motion.joint(0, kit::kBP).y() + 400.0);
  // Feet on the floor: each frame the lowest foot joint is within 0..100 mm of y = 0, and the
  // lowest over the whole walk touches it (joints sit above the soles).
  double lowest_overall = 1e300;
  for (int f = 0; f < motion.frame_count(); ++f) {
    double lowest = 1e300;
    for (const int j : {kit::kLA, kit::kLMrot, kit::kLF, kit::kRA, kit::kRMrot, kit::kRF})
      lowest = std::min(lowest, motion.joint(f, j).y());
    EXPECT_GT(lowest, 0.0) << f;
    EXPECT_LT(lowest, 100.0) << f;
    lowest_overall = std::min(lowest_overall, lowest);
  }
  EXPECT_LT(lowest_overall, 50.0);
  // A 1.82 m subject: head joint well above 1.5 m.
  EXPECT_GT(motion.joint(0, kit::kBUN).y(), 1450.0);
}

TEST_F(KitMotion00001, ReferenceScaleIsTheOneMetreModelStoodOnTheFloor) {
  const Motion scaled = kit_motion_from_mmm(model_, mmm_, KitScale::kSubjectHeight, "00001");
  const Motion reference = kit_motion_from_mmm(model_, mmm_, KitScale::kReference, "00001");
  // Bones are the subject's divided by the height; the hips are 2 x 52 mm apart.
  const double thigh = (reference.joint(10, kit::kLK) - reference.joint(10, kit::kLH)).norm();
  EXPECT_NEAR(thigh, 245.0, 1e-6);
  EXPECT_NEAR((scaled.joint(10, kit::kLK) - scaled.joint(10, kit::kLH)).norm(), 245.0 * 1.82, 1e-6);
  EXPECT_NEAR((reference.joint(0, kit::kLH) - reference.joint(0, kit::kRH)).norm(), 104.0, 1e-6);
  double lowest = 1e300;
  for (int f = 0; f < reference.frame_count(); ++f) {
    for (const int j : {kit::kLA, kit::kLMrot, kit::kLF, kit::kRA, kit::kRMrot, kit::kRF})
      lowest = std::min(lowest, reference.joint(f, j).y());
  }
  EXPECT_NEAR(lowest, 0.0, 1e-9);
}

TEST(Mmm, MalformedMotionFilesNameFileAndElement) {
  const std::string head =
      "<?xml version='1.0'?>\n<MMM>\n<Motion "
      "name='s'>\n<ModelProcessorConfig><Height>1.8</Height></ModelProcessorConfig>\n"
      "<JointOrder><Joint name='BPx_joint'/><Joint "
      "name='BPy_joint'/></JointOrder>\n<MotionFrames>\n";
  const std::string frame0 =
      "<MotionFrame><Timestep>0</Timestep><RootPosition>1 2 3</RootPosition><RootRotation>0 0 "
      "0</RootRotation>"
      "<JointPosition>0.1 0.2</JointPosition></MotionFrame>\n";
  const std::string frame1 =
      "<MotionFrame><Timestep>0.01</Timestep><RootPosition>1 2 3</RootPosition><RootRotation>0 0 "
      "0</RootRotation>"
      "<JointPosition>0.1 0.2</JointPosition></MotionFrame>\n";
  const std::string tail = "</MotionFrames>\n</Motion>\n</MMM>\n";
  EXPECT_EQ(parse_mmm_motion(head + frame0 + frame1 + tail, "m.xml").frame_count(), 2);
  EXPECT_EQ(mmm_error(head + frame0 + frame1), "m.xml:8: malformed XML: Start-end tags mismatch")
      << mmm_error(head + frame0 + frame1);
  std::string short_row = frame1;
  short_row.replace(short_row.find("0.1 0.2"), 7, "0.1");
  EXPECT_EQ(mmm_error(head + frame0 + short_row + tail),
            "m.xml:8: MotionFrame[1]/JointPosition: 1 values, expected 2");
  std::string nan_root = frame1;
  nan_root.replace(nan_root.find("1 2 3"), 5, "1 nan 3");
  EXPECT_EQ(mmm_error(head + frame0 + nan_root + tail),
            "m.xml:8: MotionFrame[1]/RootPosition: 'nan' is not a finite number");
  EXPECT_EQ(mmm_error(head + tail), "m.xml:6: Motion/MotionFrames: no <MotionFrame>");
  std::string no_height = head;
  no_height.replace(no_height.find("<Height>1.8</Height>"), 20, "");
  EXPECT_EQ(mmm_error(no_height + frame0 + tail),
            "m.xml:4: Motion/ModelProcessorConfig: missing element <Height>");
  EXPECT_EQ(mmm_error(head + frame1 + frame0 + tail),
            "m.xml:6: MotionFrame[1]/Timestep: timesteps do not increase");
  EXPECT_EQ(mmm_error("<robot/>"), "m.xml: not an MMM motion file: no <MMM> element");
}

TEST(Mmm, MotionJointsMissingFromTheModelAreNamed) {
  const MmmModel model = parse_mmm_model(
      "<Robot RootNode='root_joint'><RobotNode name='root_joint'><Child "
      "name='BPx_joint'/></RobotNode>"
      "<RobotNode name='BPx_joint'><Joint type='revolute'><axis x='1' y='0' "
      "z='0'/></Joint></RobotNode></Robot>",
      "model.xml");
  MmmMotion motion;
  motion.height_m = 1.7;
  motion.joint_names = {"BPx_joint", "Tail_joint"};
  motion.timesteps_s = {0.0};
  motion.root_position_mm.setZero(1, 3);
  motion.root_rotation_rad.setZero(1, 3);
  motion.joint_angles.setZero(1, 2);
  try {
    kit_motion_from_mmm(model, motion, KitScale::kSubjectHeight, "x_mmm.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "x_mmm.xml: JointOrder: joint 'Tail_joint' is not in the MMM reference model");
  }
  motion.joint_names = {"BPx_joint", "BPx_joint"};
  motion.joint_names.pop_back();
  motion.joint_angles.setZero(1, 1);
  try {
    kit_motion_from_mmm(model, motion, KitScale::kSubjectHeight, "x_mmm.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "x_mmm.xml: MMM reference model has no node 'BTx_joint' for KIT joint BT");
  }
}

TEST(Mmm, MalformedModelsAreRejected) {
  const auto model_error = [](const std::string& xml) {
    return testing::input_error_of([&] { parse_mmm_model(xml, "model.xml"); });
  };
  EXPECT_EQ(
      model_error("<Robot RootNode='a'><RobotNode name='a'><Child name='b'/></RobotNode></Robot>"),
      "model.xml:1: RobotNode 'a'/Child: no RobotNode named 'b'");
  EXPECT_EQ(
      model_error("<Robot RootNode='a'><RobotNode name='a'><Child name='a'/></RobotNode></Robot>"),
      "model.xml:1: RobotNode 'a': is the child of two nodes (or of itself)");
  EXPECT_EQ(model_error(
                "<Robot RootNode='a'><RobotNode name='a'><Joint type='ball'/></RobotNode></Robot>"),
            "model.xml:1: RobotNode 'a'/Joint@type: unknown joint type 'ball' (expected revolute, "
            "prismatic or fixed)");
  EXPECT_EQ(
      model_error(
          "<Robot RootNode='a'><RobotNode name='a'><Transform><Matrix4x4><row1 c1='1'/></Matrix4x4>"
          "</Transform></RobotNode></Robot>"),
      "model.xml:1: RobotNode 'a'/Transform/Matrix4x4/row1: missing attribute 'c2'");
}

}  // namespace
}  // namespace jl2p
