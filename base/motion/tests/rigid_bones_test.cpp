#include "jl2p/motion/rigid_bones.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "jl2p/motion/bvh.hpp"
#include "jl2p/testing/input_error.hpp"
#include "test_motions.hpp"

namespace jl2p {
namespace {

double bone_length(const Motion& m, int frame, int joint) {
  return (m.joint(frame, joint) - m.joint(frame, kBvhParents[static_cast<std::size_t>(joint)]))
      .norm();
}

TEST(RigidBones, RigidMotionComesBackUnchanged) {
  const Motion motion = testing::make_rigid_motion(80, 12.5, kBvhParents, 360.0);
  const RigidBonesFit fit = fit_rigid_bones(motion, "walk.csv");
  EXPECT_LT(fit.max_change_mm, 1e-6);
}

TEST(RigidBones, StretchingBonesGetTheirMedianLengthAndKeepTheirDirections) {
  const Motion motion = testing::make_swaying_motion(40, 12.5);  // bones vary by tens of mm
  const RigidBonesFit fit = fit_rigid_bones(motion, "sway.csv");
  EXPECT_GT(fit.max_change_mm, 10.0);
  for (int j = 1; j < kit::kJointCount; ++j) {
    std::vector<double> input;
    for (int f = 0; f < motion.frame_count(); ++f) {
      EXPECT_NEAR(bone_length(fit.motion, f, j), bone_length(fit.motion, 0, j), 1e-9)
          << kit::kJointNames[static_cast<std::size_t>(j)] << " frame " << f;
      input.push_back(bone_length(motion, f, j));
    }
    std::sort(input.begin(), input.end());
    EXPECT_NEAR(bone_length(fit.motion, 0, j), input[input.size() / 2], 1e-9);
  }
  // A bone that is its parent's only child and not in a leg keeps its direction in every frame
  // (the foot from the ankle, the upper neck from the lower, the forearm from the elbow).
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (const auto& [from, to] :
         {std::pair{kit::kLA, kit::kLMrot}, std::pair{kit::kBLN, kit::kBUN},
          std::pair{kit::kLS, kit::kLE}, std::pair{kit::kRE, kit::kRW}}) {
      const Eigen::Vector3d in = motion.joint(f, to) - motion.joint(f, from);
      const Eigen::Vector3d out = fit.motion.joint(f, to) - fit.motion.joint(f, from);
      EXPECT_GT(in.normalized().dot(out.normalized()), 1.0 - 1e-12) << f;
    }
    EXPECT_EQ(fit.motion.joint(f, kit::kRoot), motion.joint(f, kit::kRoot));
  }
}

// A knee that wanders (the thigh and shin stretching) does not move the ankle: a planted foot
// stays where it was, the knee in its bend plane.
TEST(RigidBones, LegsKeepTheirAnklesWhereTheRigidLegReachesThem) {
  const Motion rigid = testing::make_rigid_motion(40, 12.5, kBvhParents, 90.0);
  Motion stretched = rigid;
  for (int f = 0; f < rigid.frame_count(); ++f) {
    // Along the bone: the thighs stretch, the shins shrink.
    for (const auto& [root, middle] :
         {std::pair{kit::kLH, kit::kLK}, std::pair{kit::kRH, kit::kRK}}) {
      const Eigen::Vector3d bone = (rigid.joint(f, middle) - rigid.joint(f, root)).normalized();
      stretched.set_joint(f, middle, rigid.joint(f, middle) + 30.0 * std::sin(0.7 * f) * bone);
    }
  }
  const RigidBonesFit fit = fit_rigid_bones(stretched, "stretched.csv");
  for (int f = 0; f < rigid.frame_count(); ++f) {
    for (const int end : {kit::kLA, kit::kLF, kit::kRA, kit::kRF}) {
      EXPECT_LT((fit.motion.joint(f, end) - rigid.joint(f, end)).norm(), 1e-6)
          << kit::kJointNames[static_cast<std::size_t>(end)] << " frame " << f;
    }
    // The knee is back on the rigid leg, to the median length of its stretched bones (within
    // 3 mm of the rigid ones here).
    EXPECT_LT((fit.motion.joint(f, kit::kLK) - rigid.joint(f, kit::kLK)).norm(), 5.0) << f;
  }
}

TEST(RigidBones, FittedMotionWrittenAsBvhReproducesItsPositions) {
  const Motion motion = testing::make_swaying_motion(30, 12.5);
  std::ostringstream before;
  ASSERT_GT(write_motion_bvh(before, motion).max_error_mm, 1.0);
  std::ostringstream after;
  EXPECT_LT(write_motion_bvh(after, fit_rigid_bones(motion, "sway.csv").motion).max_error_mm, 1e-6);
}

TEST(RigidBones, AMotionWithoutBonesIsRefusedNamingTheBone) {
  const Motion at_origin(5, 12.5);
  const std::string message =
      testing::input_error_of([&] { fit_rigid_bones(at_origin, "empty.csv"); });
  EXPECT_NE(message.find("empty.csv"), std::string::npos) << message;
  EXPECT_NE(message.find("the bone root -> BP has no length"), std::string::npos) << message;

  Motion collapsed = testing::make_rigid_motion(5, 12.5, kBvhParents);
  for (int f = 0; f < 5; ++f) collapsed.set_joint(f, kit::kLW, collapsed.joint(f, kit::kLE));
  EXPECT_NE(testing::input_error_of([&] {
              fit_rigid_bones(collapsed, "m.csv");
            }).find("the bone LE -> LW has no length"),
            std::string::npos);

  Motion nan = testing::make_rigid_motion(5, 12.5, kBvhParents);
  nan.set_joint(2, kit::kRW, {std::nan(""), 0, 0});
  EXPECT_NE(testing::input_error_of([&] { fit_rigid_bones(nan, "n.csv"); }).find("frame 2"),
            std::string::npos);
}

}  // namespace
}  // namespace jl2p
