// Skeleton map files: what they say, and one error naming file:line:column for a bad one.
#include "jl2p/motion/skeleton_map.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "jl2p/testing/input_error.hpp"

namespace jl2p {
namespace {

using ::testing::HasSubstr;

std::string map_text(const std::string& joints_extra = "", const std::string& units = "10") {
  std::string text = "name: test\nmm_per_unit: " + units + "\njoints:\n";
  for (const auto name : kit::kJointNames) {
    if (name == "LF") continue;
    text += "  " + std::string(name) + ": X" + std::string(name) + "\n";
  }
  return text + joints_extra;
}

TEST(SkeletonMap, ReadsJointsAlternativesAndUnits) {
  const SkeletonMap map =
      parse_skeleton_map(map_text("  LF: [Toe_End, Toe.end]\ndropped: [Spine1]\n"), "t.yaml");
  EXPECT_EQ(map.name, "test");
  EXPECT_EQ(map.mm_per_unit, 10.0);
  EXPECT_TRUE(map.face_forward);
  EXPECT_EQ(map.joints[kit::kRoot], std::vector<std::string>{"Xroot"});
  EXPECT_EQ(map.joints[kit::kLF], (std::vector<std::string>{"Toe_End", "Toe.end"}));
  EXPECT_EQ(map.dropped, std::vector<std::string>{"Spine1"});
  const SkeletonMap kit = kit_skeleton_map();
  EXPECT_FALSE(kit.face_forward);
  EXPECT_EQ(kit.joints[kit::kLMrot], std::vector<std::string>{"LMrot"});
  EXPECT_EQ(without_namespace("mixamorig:LeftArm"), "LeftArm");
  EXPECT_EQ(without_namespace("LeftArm"), "LeftArm");
}

TEST(SkeletonMap, BadFilesAreOneErrorNamingTheSpot) {
  const auto error = [](const std::string& text) {
    return testing::input_error_of([&] { parse_skeleton_map(text, "t.yaml"); });
  };
  EXPECT_THAT(error(map_text()), HasSubstr("KIT joint 'LF' is missing"));
  EXPECT_THAT(error(map_text("  LF: Toe\n  Wrist: Hand\n")),
              HasSubstr("unknown KIT joint 'Wrist'"));
  EXPECT_THAT(error(map_text("  LF: []\n")), HasSubstr("expected a BVH joint name or a list"));
  EXPECT_THAT(error(map_text("  LF: Toe\n", "0")), HasSubstr("t.yaml:2:"));
  EXPECT_THAT(error(map_text("  LF: Toe\n", "1e300")),
              HasSubstr("millimetres per unit in (0, 1e6]"));
  EXPECT_THAT(error(map_text("  LF: Toe\nscale: 2\n")), HasSubstr("scale"));
  EXPECT_THAT(testing::input_error_of([] { load_skeleton_map("/nonexistent/x.yaml"); }),
              HasSubstr("/nonexistent/x.yaml"));
}

}  // namespace
}  // namespace jl2p
