#include "jl2p/motion/bvh.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <sstream>

#include "jl2p/motion/motion_io.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"
#include "test_motions.hpp"

namespace jl2p {
namespace {

double max_joint_error_mm(const Motion& a, const Motion& b) {
  double worst = 0;
  for (int f = 0; f < a.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j)
      worst = std::max(worst, (a.joint(f, j) - b.joint(f, j)).norm());
  }
  return worst;
}

std::string bvh_error(const std::string& text) {
  return testing::input_error_of([&] { parse_motion_bvh(text, "m.bvh"); });
}

std::string bvh_text(const Motion& motion) {
  std::ostringstream out;
  write_motion_bvh(out, motion);
  return out.str();
}

TEST(Bvh, RigidMotionRoundTripsThroughRotationsWithinAMicrometre) {
  // 1.5 turns of the root, so the Euler angles must unwrap across +-180 degrees.
  const Motion motion = testing::make_rigid_motion(120, 12.5, kBvhParents, 540.0);
  std::ostringstream out;
  const BvhExportStats stats = write_motion_bvh(out, motion);
  EXPECT_LT(stats.max_error_mm, 1e-6);
  const Motion back = parse_motion_bvh(out.str(), "walk.bvh");
  ASSERT_EQ(back.frame_count(), 120);
  EXPECT_DOUBLE_EQ(back.fps(), 12.5);
  EXPECT_LT(max_joint_error_mm(back, motion), 1e-6);
}

TEST(Bvh, ABoneTurnedNearlyOppositeToItsRestStillRoundTrips) {
  // Frame 1 folds the right shin (and the foot below it) back about the knee by nearly half a
  // turn, 3 microradians short of it: the knee's rotation then turns the rest shin onto a nearly
  // opposite direction, where a quaternion from two vectors loses half its digits.
  const Motion rigid = testing::make_rigid_motion(1, 12.5, kBvhParents);
  Motion motion(2, 12.5);
  const Eigen::Vector3d knee = rigid.joint(0, kit::kRK);
  const Eigen::Vector3d shin = rigid.joint(0, kit::kRA) - knee;
  const Eigen::AngleAxisd fold(std::numbers::pi - 3e-6, shin.unitOrthogonal());
  for (int j = 0; j < kit::kJointCount; ++j) {
    bool below_knee = false;
    for (int a = j; a >= 0; a = kBvhParents[static_cast<std::size_t>(a)])
      below_knee = below_knee || a == kit::kRA;
    motion.set_joint(0, j, rigid.joint(0, j));
    motion.set_joint(
        1, j,
        below_knee ? Eigen::Vector3d(knee + fold * (rigid.joint(0, j) - knee)) : rigid.joint(0, j));
  }
  std::ostringstream out;
  EXPECT_LT(write_motion_bvh(out, motion).max_error_mm, 1e-6);
  EXPECT_LT(max_joint_error_mm(parse_motion_bvh(out.str(), "fold.bvh"), motion), 1e-6);
}

TEST(Bvh, FileIsAStandardHierarchyInMetresWithContinuousAngles) {
  const Motion motion = testing::make_rigid_motion(60, 25.0, kBvhParents, 400.0);
  const std::string text = bvh_text(motion);
  EXPECT_EQ(
      text.rfind(
          "HIERARCHY\nROOT root\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
          "Zrotation Xrotation Yrotation\n  JOINT BP\n",
          0),
      0u)
      << text.substr(0, 300);
  EXPECT_NE(text.find("MOTION\nFrames: 60\nFrame Time: 0.04\n"), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '{'), std::count(text.begin(), text.end(), '}'));
  // 5 leaves (BUN, LW, RW, LF, RF) each end in an End Site.
  std::size_t end_sites = 0;
  for (auto at = text.find("End Site"); at != std::string::npos; at = text.find("End Site", at + 1))
    ++end_sites;
  EXPECT_EQ(end_sites, 5u);
  // Root translation in metres, and no Euler channel jumps by more than 30 degrees per frame.
  std::istringstream frames(text.substr(text.find("Frame Time:")));
  std::string skip;
  std::getline(frames, skip);
  std::vector<double> previous;
  for (int f = 0; f < 60; ++f) {
    std::vector<double> values(6 + 3 * 20);
    for (double& v : values) frames >> v;
    EXPECT_NEAR(values[2], motion.joint(f, kit::kRoot).z() / 1000.0, 1e-12);
    if (!previous.empty()) {
      for (std::size_t c = 3; c < values.size(); ++c)
        EXPECT_LT(std::abs(values[c] - previous[c]), 30.0) << f << " " << c;
    }
    previous = values;
  }
}

TEST(Bvh, NonRigidMotionIsApproximatedAndTheErrorIsReportedHonestly) {
  const Motion motion = testing::make_swaying_motion(30, 12.5);
  std::ostringstream out;
  const BvhExportStats stats = write_motion_bvh(out, motion);
  const Motion back = parse_motion_bvh(out.str(), "sway.bvh");
  EXPECT_NEAR(stats.max_error_mm, max_joint_error_mm(back, motion), 1e-6);
  EXPECT_GT(stats.max_error_mm, 1.0);  // bone lengths of this figure vary by tens of mm
}

TEST(Bvh, ReadMotionFileDispatchesOnTheExtension) {
  testing::TempDir dir;
  const Motion motion = testing::make_rigid_motion(10, 100.0, kBvhParents);
  write_motion_file(dir / "m.bvh", motion, Overwrite::kRefuse);
  EXPECT_LT(max_joint_error_mm(read_motion_file(dir / "m.bvh"), motion), 1e-6);
}

TEST(Bvh, ImportAcceptsOtherChannelOrdersExtraJointsAndUnits) {
  // A hand-written file in centimetres: root at (0, 100, 0) cm, every other KIT joint 10 cm
  // further up along a chain, with an extra joint that is ignored.
  std::string text =
      "HIERARCHY\nROOT root\n{\nOFFSET 0 0 0\nCHANNELS 6 Xrotation Yrotation Zrotation Xposition "
      "Yposition Zposition\n";
  int depth = 1;
  text += "JOINT Extra\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
  ++depth;
  for (int j = 1; j < kit::kJointCount; ++j) {
    text += "JOINT " + std::string(kit::kJointNames[static_cast<std::size_t>(j)]) +
            "\n{\nOFFSET 0 10 0\nCHANNELS 1 Yrotation\n";
    ++depth;
  }
  text += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (; depth > 0; --depth) text += "}\n";
  text += "MOTION\nFrames: 2\nFrame Time: 0.01\n";
  for (int f = 0; f < 2; ++f) {
    text +=
        "90 0 0 5 100 " + std::to_string(f);  // root pitched +90 deg about x: chain points along +z
    for (int j = 1; j < kit::kJointCount; ++j) text += " 0";
    text += "\n";
  }
  const Motion motion = parse_motion_bvh(text, "chain.bvh", 10.0);
  EXPECT_DOUBLE_EQ(motion.fps(), 100.0);
  EXPECT_TRUE(motion.joint(1, kit::kRoot).isApprox(Eigen::Vector3d(50, 1000, 10)));
  EXPECT_TRUE(motion.joint(0, kit::kRF).isApprox(Eigen::Vector3d(50, 1000, 2000), 1e-12));
}

TEST(Bvh, MalformedFilesGiveOneErrorWithTheLine) {
  const std::string good = bvh_text(testing::make_rigid_motion(3, 12.5, kBvhParents));
  EXPECT_EQ(bvh_error(""), "m.bvh:1: unexpected end of file, expected 'HIERARCHY'");
  EXPECT_NE(bvh_error(good.substr(0, good.size() / 3)).find("m.bvh:"), std::string::npos);
  std::string renamed = good;
  renamed.replace(renamed.find("JOINT LK"), 8, "JOINT LQ");
  EXPECT_EQ(bvh_error(renamed), "m.bvh: KIT joint 'LK' is not in the BVH hierarchy");
  std::string nan_value = good;
  nan_value.replace(nan_value.rfind('\n', nan_value.size() - 2) + 1, 1, "nan");
  EXPECT_NE(bvh_error(nan_value).find("channel value: 'nan"), std::string::npos)
      << bvh_error(nan_value);
  std::string short_frame = good;
  short_frame.erase(short_frame.rfind(' '));
  short_frame += "\n";
  EXPECT_NE(bvh_error(short_frame).find("needs 198 channel values, the file has 197"),
            std::string::npos)
      << bvh_error(short_frame);
  std::string bad_channel = good;
  bad_channel.replace(bad_channel.find("Zrotation"), 9, "Wrotation");
  EXPECT_EQ(bvh_error(bad_channel),
            "m.bvh:5: unknown channel 'Wrotation' (expected X/Y/Z position or rotation)");
  std::string zero_time = good;
  zero_time.replace(zero_time.find("Frame Time: 0.08"), 16, "Frame Time: 0");
  EXPECT_EQ(bvh_error(zero_time),
            "m.bvh:130: Frame Time must be 0.0005 to 1 s (1 to 2000 frames per second)");
  std::string tiny_time = good;  // 10^30 frames per second: refused, not retargeted
  tiny_time.replace(tiny_time.find("Frame Time: 0.08"), 16, "Frame Time: 1e-30");
  EXPECT_NE(bvh_error(tiny_time).find("Frame Time must be 0.0005 to 1 s"), std::string::npos);
  std::string twice = good;
  twice.replace(twice.find("JOINT LK"), 8, "JOINT LH");
  EXPECT_NE(bvh_error(twice).find("joint 'LH' defined twice"), std::string::npos);
}

}  // namespace
}  // namespace jl2p
