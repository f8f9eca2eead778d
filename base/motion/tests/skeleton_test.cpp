#include "jl2p/motion/skeleton.hpp"

#include <gtest/gtest.h>

#include "jl2p/util/error.hpp"

namespace jl2p::kit {
namespace {

TEST(Skeleton, ParentsComeBeforeTheirChildren) {
  EXPECT_EQ(kParents[0], -1);
  for (int j = 1; j < kJointCount; ++j) {
    EXPECT_GE(kParents[static_cast<std::size_t>(j)], 0);
    EXPECT_LT(kParents[static_cast<std::size_t>(j)], j);
  }
}

TEST(Skeleton, MirrorIsAnInvolutionThatSwapsSidesAndKeepsTheSpine) {
  for (int j = 0; j < kJointCount; ++j) {
    const int m = kMirror[static_cast<std::size_t>(j)];
    EXPECT_EQ(kMirror[static_cast<std::size_t>(m)], j);
    const auto name = kJointNames[static_cast<std::size_t>(j)];
    const auto mirrored = kJointNames[static_cast<std::size_t>(m)];
    if (name[0] == 'L' || name[0] == 'R') {
      EXPECT_NE(name[0], mirrored[0]) << name;
      EXPECT_EQ(name.substr(1), mirrored.substr(1)) << name;
      // The mirror of a joint's parent is the parent of its mirror.
      const int parent = kParents[static_cast<std::size_t>(j)];
      EXPECT_EQ(kMirror[static_cast<std::size_t>(parent)], kParents[static_cast<std::size_t>(m)]);
    } else {
      EXPECT_EQ(m, j) << name;
    }
  }
}

TEST(Skeleton, JointLookupByNameAndAClearErrorForUnknownNames) {
  EXPECT_EQ(joint_index("RW", "test"), kRW);
  EXPECT_EQ(find_joint("LMrot"), kLMrot);
  EXPECT_FALSE(find_joint("rw").has_value());
  try {
    joint_index("RightWrist", "mapping.yaml:4:9: targets[0].human");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "mapping.yaml:4:9: targets[0].human: unknown KIT joint 'RightWrist'", 0),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace jl2p::kit
