// The robots shipped in config/robots/, each with its mapping, on procedural human motions.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "human_motion.hpp"
#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/testing/input_error.hpp"
#include "jl2p/trajectory/resample.hpp"
#include "limit_check.hpp"
#include "shipped_mapping.hpp"

namespace jl2p {
namespace {

// Every exported sample of the knots and of the 100 Hz resampling is within limits.
void expect_within_limits(const Mapping& m, const RetargetResult& r) {
  const auto limits = m.ik_model->dof_limits();
  EXPECT_TRUE(testing::within_limits(r.ik.trajectory, limits));
  EXPECT_TRUE(testing::within_limits(resample_within_limits(r.ik.trajectory, 100.0), limits));
  EXPECT_TRUE(testing::within_limits(r.trajectory, limits));
}

double median_error_mm(const Mapping& m, const RetargetResult& r) {
  return quantile(sorted_position_errors_mm(m, r.ik), 0.5);
}

Eigen::Vector3d frame_at(const Mapping& m, const RetargetResult& r, int step,
                         const std::string& frame) {
  const Eigen::VectorXd q = r.ik.trajectory.positions.row(step).transpose();
  return frame_positions(*m.ik_model, q)[static_cast<std::size_t>(*m.ik_model->find_frame(frame))];
}

TEST(ExampleRobots, UpperBody11DofRaisesItsRightArmToWave) {
  const Mapping m = testing::shipped_mapping("upper_body_11dof");
  EXPECT_EQ(m.ik_model->dof_count(), 11);
  const RetargetResult r = retarget_motion(m, testing::arm_wave(), "wave");
  expect_within_limits(m, r);
  EXPECT_LT(median_error_mm(m, r), 15.0);
  // Mid-wave the right hand is above the right shoulder and out to the right; the left hangs.
  const int mid = r.ik.frames[r.ik.frames.size() / 2].step;
  const Eigen::Vector3d hand = frame_at(m, r, mid, "r_hand"),
                        shoulder = frame_at(m, r, mid, "r_shoulder");
  EXPECT_GT(hand.z(), shoulder.z());
  EXPECT_LT(hand.y(), shoulder.y() - 0.2);
  EXPECT_LT(frame_at(m, r, mid, "l_hand").z(), frame_at(m, r, mid, "l_shoulder").z() - 0.35);
  // The wave is within the robot's limits: every frame is reached.
  for (int f : r.ik.unreachable_frames) {
    const auto& errors = r.ik.frames[static_cast<std::size_t>(f)].target_errors;
    std::string what;
    for (std::size_t t = 0; t < errors.size(); ++t)
      what += " " + m.targets[t].label + ": " + std::to_string(errors[t]);
    ADD_FAILURE() << "frame " << f << " unreachable:" << what;
  }
}

// Where the trajectory shows each frame of the person: with time scaling the person's frames
// spread over the slowed motion, and at the time given for a frame the robot's hand is where
// the IK put it for that frame (the resampled curve runs one motion frame behind the IK steps).
TEST(ExampleRobots, TheTrajectoryTimeOfEachHumanFrameFollowsTheTimeScaling) {
  const Mapping m = testing::shipped_mapping("upper_body_11dof");
  RetargetOptions options;
  options.rate_hz = 100.0;
  const Motion wave = testing::arm_wave(4.0, 12.5, 2.0);  // 2 waves a second: faster than the arm
  const RetargetResult r = retarget_motion(m, wave, "wave", options);
  ASSERT_GT(r.time_scale, 1.1);
  const std::vector<double>& times = r.human_frame_times_s;
  ASSERT_EQ(static_cast<int>(times.size()), wave.frame_count());
  EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
  EXPECT_NEAR(times.back() - times.front(), r.time_scale * wave.duration_s(), 2.0 / wave.fps());
  EXPECT_LE(times.back(), r.trajectory.duration_s());
  // At each human frame's time the resampled trajectory is where the IK put the solved frame
  // nearest that human frame (the solved frames follow the slowed person at fractional frames).
  int compared = 0;
  for (std::size_t k = 0; k < r.ik.frames.size(); ++k) {
    const double h = r.human_frames[k];
    if (std::abs(h - std::round(h)) > 0.05) continue;
    ++compared;
    const auto step = static_cast<Eigen::Index>(
        std::lround(times[static_cast<std::size_t>(std::lround(h))] * 100.0));
    const Eigen::VectorXd shown =
        r.trajectory.positions.row(std::min(step, r.trajectory.positions.rows() - 1)).transpose();
    const Eigen::VectorXd solved = r.ik.trajectory.positions.row(r.ik.frames[k].step).transpose();
    EXPECT_LT((shown - solved).cwiseAbs().maxCoeff(), 0.05) << k;
  }
  EXPECT_GT(compared, 10);
}

// The same too-fast wave fitted four ways: time stretches it, amplitude keeps every frame at the
// person's timing and makes the wave smaller (within the limits, reported), auto keeps the
// timing only in the spans it is given (none: as time), none keeps timing and size and lags.
TEST(ExampleRobots, AWaveTooFastForTheArmIsFittedByTimeOrByAmplitude) {
  const Mapping m = testing::shipped_mapping("upper_body_11dof");
  const Motion wave = testing::arm_wave(4.0, 12.5, 2.0);
  const auto fitted = [&](FitMode mode, std::vector<TimeSpan> keep = {}) {
    RetargetOptions options;
    options.fit = mode;
    options.keep_timing = std::move(keep);
    return retarget_motion(m, wave, "wave", options);
  };
  const RetargetResult by_time = fitted(FitMode::kTime);
  const RetargetResult by_amplitude = fitted(FitMode::kAmplitude);
  const RetargetResult as_is = fitted(FitMode::kNone);
  EXPECT_GT(by_time.time_scale, 1.1);
  EXPECT_EQ(by_amplitude.time_scale, 1.0);
  ASSERT_EQ(by_amplitude.ik.frames.size(), as_is.ik.frames.size());
  for (std::size_t k = 0; k < by_amplitude.human_frames.size(); ++k)
    EXPECT_EQ(by_amplitude.human_frames[k], static_cast<double>(k));
  expect_within_limits(m, by_amplitude);
  EXPECT_EQ(by_amplitude.amplitude.kept_frames, wave.frame_count());
  EXPECT_LT(by_amplitude.amplitude.smallest(), 0.9);
  EXPECT_GE(by_amplitude.amplitude.smallest_joint(), 0);
  // The hand's side-to-side range during the waves: smaller, but still a wave.
  const auto hand_range = [&](const RetargetResult& r) {
    double lo = 1e9, hi = -1e9;
    for (const IkFrameReport& f : r.ik.frames) {
      if (f.step < r.ik.trajectory.step_count() / 4) continue;
      const double y = frame_at(m, r, f.step, "r_hand").y();
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    return hi - lo;
  };
  EXPECT_LT(hand_range(by_amplitude), 0.95 * hand_range(as_is));
  EXPECT_GT(hand_range(by_amplitude), 0.3 * hand_range(as_is));
  EXPECT_EQ(fitted(FitMode::kAuto).time_scale, by_time.time_scale);
  const RetargetResult kept = fitted(FitMode::kAuto, {{0.0, wave.duration_s()}});
  EXPECT_EQ(kept.time_scale, 1.0);  // kept frames keep the pace in the time scaling too
  expect_within_limits(m, kept);
  EXPECT_EQ(kept.amplitude.kept_frames, wave.frame_count());
}

TEST(ExampleRobots, UpperBody11DofIgnoresTheWalkersHeading) {
  // A fixed base sees the body in its own heading: walking in a circle does not turn the torso.
  const Mapping m = testing::shipped_mapping("upper_body_11dof");
  const RetargetResult r = retarget_motion(m, testing::walk(4.0, 30.0, 800.0, 1.2), "walk");
  expect_within_limits(m, r);
  const int yaw = *m.ik_model->find_dof("torso_yaw");
  EXPECT_LT(r.ik.trajectory.positions.col(yaw).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT(median_error_mm(m, r), 15.0);
}

TEST(ExampleRobots, UpperBody11DofTurnsItsTorsoWhereTheShouldersTurnOverTheHips) {
  // Looking left turns the shoulders over the still hips: the torso's yaw shows all of it (a
  // heading of hips and shoulders together would take half of it away as a turn of the body).
  const Mapping m = testing::shipped_mapping("upper_body_11dof");
  const double twist_rad = 0.5;
  const RetargetResult r = retarget_motion(m, testing::look_left(twist_rad), "look left");
  expect_within_limits(m, r);
  const int yaw = *m.ik_model->find_dof("torso_yaw");
  EXPECT_NEAR(r.ik.trajectory.positions.col(yaw).maxCoeff(), twist_rad, 0.03);
  EXPECT_GT(r.ik.trajectory.positions.col(yaw).minCoeff(), -0.02);  // never turned right
  EXPECT_LT(median_error_mm(m, r), 15.0);
}

TEST(ExampleRobots, Humanoid20DofWalksForwardWithFeetOnTheFloor) {
  const Mapping m = testing::shipped_mapping("humanoid_20dof");
  EXPECT_EQ(m.robot->dof_count(), 20);
  EXPECT_EQ(m.ik_model->dof_count(), 26);  // + floating base
  const double seconds = 4.0;
  const RetargetResult r = retarget_motion(m, testing::walk(seconds), "walk");
  expect_within_limits(m, r);
  EXPECT_LT(median_error_mm(m, r), 25.0);
  // It starts standing on the floor and walks forward about scale x the human's distance.
  const auto& t = r.ik.trajectory;
  const int x = *m.ik_model->find_dof("base_x");
  const Eigen::Vector3d human_end = human_in_robot_frame(testing::walk(seconds)).back()[kit::kRoot];
  EXPECT_NEAR(t.positions(t.step_count() - 1, x), r.mapped.body_scale * human_end.x(), 0.15);
  EXPECT_GT(t.positions(t.step_count() - 1, x), 1.0);
  for (const auto& sole : {"l_sole", "r_sole"}) {
    double lowest = 1e9;
    for (int k = 0; k < t.step_count(); k += 3)
      lowest = std::min(lowest, frame_at(m, r, k, sole).z());
    EXPECT_NEAR(lowest, 0.0, 0.015) << sole;                      // neither floating nor sinking
    EXPECT_NEAR(frame_at(m, r, 0, sole).z(), 0.0, 1e-9) << sole;  // the rest pose stands
  }
}

TEST(ExampleRobots, So100ArmFollowsTheRightWristAndItsUrdfMatchesItsYaml) {
  const Mapping m = testing::shipped_mapping("so100_arm");
  EXPECT_EQ(m.ik_model->dof_count(), 5);
  EXPECT_EQ(std::filesystem::path(m.robot->source()).extension(), ".urdf");
  const RobotModel yaml = load_robot_model(testing::kShippedRobots / "so100_arm.yaml");
  EXPECT_EQ(yaml.dof_names(), m.robot->dof_names());
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(5);
    for (int j = 0; j < 5; ++j) {
      const JointLimits l = yaml.dof_limits()[static_cast<std::size_t>(j)];
      EXPECT_DOUBLE_EQ(l.acceleration,
                       m.robot->dof_limits()[static_cast<std::size_t>(j)].acceleration);
      q[j] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
    }
    const auto a = frame_positions(yaml, q), b = frame_positions(*m.robot, q);
    for (const RobotLink& link : yaml.links()) {
      EXPECT_LE((a[static_cast<std::size_t>(*yaml.find_frame(link.name))] -
                 b[static_cast<std::size_t>(*m.robot->find_frame(link.name))])
                    .norm(),
                1e-12);
    }
  }
  const RetargetResult r = retarget_motion(m, testing::arm_wave(), "wave");
  expect_within_limits(m, r);
  EXPECT_LT(median_error_mm(m, r), 10.0);
  // The wave raises the human's hand: the tip rises above its rest height.
  const int mid = r.ik.frames[r.ik.frames.size() / 2].step;
  EXPECT_GT(frame_at(m, r, mid, "gripper_tip").z(), frame_at(m, r, 0, "gripper_tip").z() + 0.05);
}

// The SO-100 can point its gripper only within the vertical plane its shoulder pan turns to:
// the gripper direction is asked within the plane of the tip's target, which leaves fewer
// frames out of reach than asking the forearm's own direction.
TEST(ExampleRobots, So100ArmPointsItsGripperWithinItsOwnPlane) {
  const Mapping m = testing::shipped_mapping("so100_arm");
  ASSERT_EQ(m.targets.size(), 2u);
  ASSERT_EQ(m.targets[1].vertical_plane_of, 0);
  const Motion wave = testing::arm_wave();
  const MappedMotion mapped = map_motion(m, wave, "wave");
  for (Eigen::Index f = 0; f < mapped.desired.rows(); ++f) {
    const Eigen::Vector3d tip = mapped.desired.block<1, 3>(f, 0).transpose();
    const Eigen::Vector3d d = mapped.desired.block<1, 3>(f, 3).transpose();
    const Eigen::Vector3d normal =
        Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(tip.x(), tip.y(), 0));
    EXPECT_NEAR(d.norm(), 1.0, 1e-12) << f;
    EXPECT_NEAR(d.dot(normal.normalized()), 0.0, 1e-12) << f;
  }
  Mapping unprojected = m;
  unprojected.targets[1].vertical_plane_of = -1;
  const RetargetResult in_plane = retarget_motion(m, wave, "wave");
  const RetargetResult forearm = retarget_motion(unprojected, wave, "wave");
  EXPECT_LT(in_plane.ik.unreachable_frames.size(), forearm.ik.unreachable_frames.size());

  const std::string text =
      "robot: so100_arm.urdf\ntargets:\n"
      "  - position: {robot: gripper_tip, human: RW, anchor: {robot: upper_arm, "
      "human: RS}}\n"
      "  - direction: {robot: [wrist, gripper_tip], human: [RE, RW], "
      "vertical_plane_of: wrist}\n";
  EXPECT_THAT(
      testing::input_error_of([&] { parse_mapping_yaml(text, "m.yaml", testing::kShippedRobots); }),
      ::testing::HasSubstr(
          "m.yaml:4:82: targets[1].direction.vertical_plane_of: no position target of "
          "the mapping moves 'wrist'"));
  // On a moving base, a floor target's plane would not turn with the arm: refused.
  const std::string planar =
      "robot: so100_arm.urdf\nbase: planar\ntargets:\n"
      "  - position: {robot: gripper_tip, human: RW, anchor: floor}\n"
      "  - direction: {robot: [wrist, gripper_tip], human: [RE, RW], "
      "vertical_plane_of: gripper_tip}\n";
  EXPECT_THAT(testing::input_error_of(
                  [&] { parse_mapping_yaml(planar, "m.yaml", testing::kShippedRobots); }),
              ::testing::HasSubstr("targets[1].direction.vertical_plane_of: needs a fixed base or "
                                   "an anchored position target"));
}

TEST(ExampleRobots, WheeledArmDrivesWhereTheHumanWalks) {
  const Mapping m = testing::shipped_mapping("wheeled_arm");
  EXPECT_EQ(m.ik_model->dof_count(), 7);  // base_x, base_y, base_yaw + 4 arm joints
  const RetargetResult straight = retarget_motion(m, testing::walk(4.0, 30.0, 800.0), "walk");
  expect_within_limits(m, straight);
  const auto& t = straight.ik.trajectory;
  const int x = *m.ik_model->find_dof("base_x"), y = *m.ik_model->find_dof("base_y"),
            yaw = *m.ik_model->find_dof("base_yaw");
  const double walked =
      human_in_robot_frame(testing::walk(4.0, 30.0, 800.0)).back()[kit::kRoot].x();
  EXPECT_NEAR(t.positions(t.step_count() - 1, x), walked, 0.05);
  EXPECT_NEAR(t.positions(t.step_count() - 1, y), 0.0, 0.05);
  // Its forward speed is a base-velocity trajectory within the base's limits.
  EXPECT_GT(t.velocities.col(x).maxCoeff(), 0.5);
  EXPECT_LE(t.velocities.col(x).maxCoeff(), m.base_limits.linear_velocity);
  // Walking in a left-hand curve turns the base left.
  const RetargetResult curve = retarget_motion(m, testing::walk(4.0, 30.0, 800.0, 0.5), "curve");
  expect_within_limits(m, curve);
  const auto& c = curve.ik.trajectory;
  EXPECT_GT(c.positions(c.step_count() - 1, yaw), 0.8);
}

}  // namespace
}  // namespace jl2p
