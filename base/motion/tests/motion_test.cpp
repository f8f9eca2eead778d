#include "jl2p/motion/motion.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

std::string validation_error(const Motion& motion) {
  try {
    motion.validate("walk.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Motion, StoresJointsPerFrameInMillimetres) {
  Motion motion(3, 12.5);
  motion.set_joint(2, kit::kRW, {100.0, 1200.0, -5.0});
  EXPECT_EQ(motion.joint(2, kit::kRW), Eigen::Vector3d(100.0, 1200.0, -5.0));
  EXPECT_EQ(motion.positions()(2, 3 * kit::kRW + 1), 1200.0);
  EXPECT_DOUBLE_EQ(motion.duration_s(), 2 / 12.5);
  EXPECT_DOUBLE_EQ(motion.time_s(1), 0.08);
  EXPECT_EQ(validation_error(motion), "");
}

TEST(Motion, ValidationNamesTheBadFrameAndJoint) {
  Motion motion(4, 12.5);
  motion.set_joint(3, kit::kLK, {0.0, std::numeric_limits<double>::quiet_NaN(), 0.0});
  EXPECT_EQ(validation_error(motion),
            "walk.csv: frame 3, joint LK: coordinate is not a finite number");
  EXPECT_EQ(validation_error(Motion(0, 12.5)), "walk.csv: motion has no frames");
  EXPECT_NE(validation_error(Motion(2, 0.0)).find("frame rate"), std::string::npos);
  // What no capture is: 10^30 frames per second, a joint 10^30 mm away.
  EXPECT_EQ(validation_error(Motion(2, 1e30)),
            "walk.csv: frame rate must be 1 to 2000 frames per second, got 1e+30");
  Motion far(2, 12.5);
  far.set_joint(1, kit::kRoot, {1e30, 0.0, 0.0});
  EXPECT_EQ(validation_error(far),
            "walk.csv: frame 1, joint root: coordinate 1e+30 mm is beyond 1 km");
  Motion labelled(2, 12.5);
  labelled.labels() = {"walk"};
  EXPECT_EQ(validation_error(labelled), "walk.csv: 1 frame labels for 2 frames");
}

}  // namespace
}  // namespace jl2p
