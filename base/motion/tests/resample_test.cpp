#include "jl2p/motion/resample.hpp"

#include <gtest/gtest.h>

#include "jl2p/util/error.hpp"
#include "test_motions.hpp"

namespace jl2p {
namespace {

TEST(Resample, SubsamplingKeepsEveryStepthFrameExactly) {
  const Motion motion = testing::make_swaying_motion(378, 100.0);
  const Motion paper = subsample(motion, 8);  // 12.5 Hz
  EXPECT_DOUBLE_EQ(paper.fps(), 12.5);
  EXPECT_EQ(paper.frame_count(), 48);  // frames 0, 8, ..., 376
  EXPECT_EQ(paper.positions().row(47), motion.positions().row(376));
  const Motion code = subsample(motion, 12);  // 8.33 Hz
  EXPECT_NEAR(code.fps(), 8.3333333, 1e-6);
  EXPECT_EQ(code.frame_count(), 32);
  EXPECT_THROW(subsample(motion, 0), InputError);
}

TEST(Resample, LinearMotionResamplesExactlyAndKeepsDuration) {
  // Joints moving at constant velocity: linear interpolation must reproduce them exactly.
  Motion motion(101, 100.0);
  for (int f = 0; f < 101; ++f) {
    for (int c = 0; c < 63; ++c) motion.positions()(f, c) = 3.0 * c + 0.7 * f * (c % 5 - 2);
  }
  const Motion slow = resample(motion, 30.0);
  EXPECT_EQ(slow.frame_count(), 31);  // 0 .. 1.0 s inclusive
  EXPECT_DOUBLE_EQ(slow.fps(), 30.0);
  for (int k = 0; k < slow.frame_count(); ++k) {
    const double source = k * 100.0 / 30.0;
    for (int c = 0; c < 63; ++c) {
      EXPECT_NEAR(slow.positions()(k, c), 3.0 * c + 0.7 * source * (c % 5 - 2), 1e-9);
    }
  }
  const Motion fast = resample(slow, 120.0);
  EXPECT_EQ(fast.frame_count(), 121);
  EXPECT_NEAR(fast.positions()(120, 62), motion.positions()(100, 62), 1e-9);
}

TEST(Resample, SmoothMotionRoundTripsThroughAnotherRateWithinAMillimetre) {
  const Motion motion = testing::make_swaying_motion(200, 100.0);
  const Motion back = resample(resample(motion, 50.0), 100.0);
  ASSERT_EQ(back.frame_count(), 199);  // 1.98 s at 50 Hz ends at frame 99 = 1.98 s
  EXPECT_LT((back.positions() - motion.positions().topRows(199)).cwiseAbs().maxCoeff(), 1.0);
}

TEST(Resample, LabelsFollowTheNearestFrameAndBadRatesAreRejected) {
  Motion motion = testing::make_swaying_motion(5, 10.0);
  motion.labels() = {"a", "a", "b", "b", "c"};
  const Motion fine = resample(motion, 20.0);
  EXPECT_EQ(fine.labels(), (std::vector<std::string>{"a", "a", "a", "b", "b", "b", "b", "c", "c"}));
  EXPECT_THROW(resample(motion, 0.0), InputError);
  EXPECT_THROW(resample(motion, std::nan("")), InputError);
  EXPECT_THROW(resample(Motion(0, 10.0), 5.0), InputError);
}

}  // namespace
}  // namespace jl2p
