#include "jl2p/trajectory/joint_trajectory.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

JointTrajectory two_joint_trajectory() {
  JointTrajectory t;
  t.joint_names = {"shoulder", "elbow"};
  t.times_s = {0.0, 0.01, 0.02};
  t.positions = Eigen::MatrixXd::Zero(3, 2);
  return t;
}

std::string validation_error(const JointTrajectory& t) {
  try {
    t.validate("traj.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JointTrajectory, AWellFormedTrajectoryValidates) {
  const auto t = two_joint_trajectory();
  EXPECT_EQ(validation_error(t), "");
  EXPECT_EQ(t.joint_column("elbow"), 1);
  EXPECT_EQ(t.joint_column("wrist"), -1);
  EXPECT_DOUBLE_EQ(t.duration_s(), 0.02);
}

TEST(JointTrajectory, ValidationNamesWhatIsWrong) {
  auto t = two_joint_trajectory();
  t.times_s[2] = 0.01;
  EXPECT_EQ(validation_error(t), "traj.csv: time at step 2 is not after step 1");
  t = two_joint_trajectory();
  t.positions(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(validation_error(t),
            "traj.csv: position of joint 'elbow' at step 1 is not a finite number");
  t = two_joint_trajectory();
  t.joint_names[1] = "shoulder";
  EXPECT_EQ(validation_error(t), "traj.csv: joint 'shoulder' appears twice");
  t = two_joint_trajectory();
  t.velocities = Eigen::MatrixXd::Zero(2, 2);
  EXPECT_EQ(validation_error(t), "traj.csv: velocity is 2 x 2, expected 3 x 2");
  // A step to t = 1e300 s (a unit error, or a corrupt file) is refused; a day is the most.
  t = two_joint_trajectory();
  t.times_s[2] = 1e300;
  EXPECT_EQ(validation_error(t),
            "traj.csv: lasts 1e+300 s, more than the 86400 s (one day) a trajectory may last");
  t.times_s[2] = 86400.0;
  EXPECT_EQ(validation_error(t), "");
}

}  // namespace
}  // namespace jl2p
