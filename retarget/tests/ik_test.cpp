#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "jl2p/retarget/ik_solver.hpp"
#include "jl2p/retarget/ik_trajectory.hpp"
#include "jl2p/retarget/kinematics.hpp"
#include "limit_check.hpp"
#include "test_robots.hpp"

namespace jl2p {
namespace {

RobotModel test_arm() {
  return parse_robot_yaml(testing::kArmYaml, "arm.yaml");
}

// Targets that determine every joint of the test arm: the elbow point in the world fixes yaw
// and shoulder, the tool relative to the elbow fixes elbow and slide.
std::vector<IkTarget> arm_targets(const RobotModel& model) {
  return {{IkTargetKind::kPosition, *model.find_frame("fore"), -1, false, 1.0, "elbow point"},
          {IkTargetKind::kPosition, *model.find_frame("tool"), *model.find_frame("fore"), false,
           1.0, "tool from elbow"}};
}

// A smooth path through random configurations well inside the limits, slow enough for them,
// and standing still at its start (cosines), as a robot does.
Eigen::MatrixXd smooth_random_path(const RobotModel& model, int frames, double dt,
                                   std::mt19937& rng) {
  const int dof = model.dof_count();
  const auto limits = model.dof_limits();
  Eigen::MatrixXd q(frames, dof);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int j = 0; j < dof; ++j) {
    const JointLimits& l = limits[static_cast<std::size_t>(j)];
    const double mid = 0.5 * (l.lower + l.upper);
    const double half = 0.35 * (l.upper - l.lower);
    // Amplitude * frequency stays under a third of the velocity limit.
    const double w = std::min(1.5, 0.3 * l.velocity / half);
    const double a1 = 0.6 * unit(rng), a2 = 0.4 * unit(rng),
                 w2 = w * (0.3 + 0.5 * std::abs(unit(rng)));
    for (int k = 0; k < frames; ++k) {
      const double t = k * dt;
      q(k, j) = mid + half * (a1 * std::cos(w * t) + a2 * std::cos(w2 * t));
    }
  }
  return q;
}

IkTargetFrames measured_targets(const IkSolver& solver, const Eigen::MatrixXd& q) {
  IkTargetFrames out(q.rows(), solver.desired_size());
  for (Eigen::Index k = 0; k < q.rows(); ++k) {
    const auto m = solver.measure(q.row(k).transpose());
    for (int i = 0; i < solver.desired_size(); ++i) out(k, i) = m[static_cast<std::size_t>(i)];
  }
  return out;
}

TEST(IkSolver, RecoversConfigurationsFromTheirOwnKinematics) {
  const RobotModel model = test_arm();
  IkSolver solver(model, arm_targets(model));
  std::mt19937 rng(3);
  const double dt = 0.02;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::MatrixXd truth = smooth_random_path(model, 200, dt, rng);
    IkTrajectoryOptions options;
    options.start_pose = truth.row(0).transpose();
    const auto result = solve_ik_trajectory(solver, measured_targets(solver, truth), dt, options);
    ASSERT_EQ(result.frames.size(), 200u);
    double worst = 0.0;
    for (int f = 0; f < 200; ++f) {
      const auto row =
          result.trajectory.positions.row(result.frames[static_cast<std::size_t>(f)].step);
      Eigen::Index joint = 0;
      const double e = (row - truth.row(f)).cwiseAbs().maxCoeff(&joint);
      if (e > 1e-3) ADD_FAILURE() << "frame " << f << " joint " << joint << " error " << e;
      worst = std::max(worst, e);
    }
    EXPECT_LT(worst, 1e-3) << "trial " << trial;
    EXPECT_TRUE(result.unreachable_frames.empty());
    EXPECT_TRUE(testing::within_limits(result.trajectory, model.dof_limits()));
  }
}

TEST(IkSolver, SingleFrameSolvesConvergeFromANearbyWarmStart) {
  const RobotModel model = test_arm();
  IkSolver solver(model, arm_targets(model));
  std::mt19937 rng(11);
  const auto limits = model.dof_limits();
  std::vector<StepBounds> bounds;
  for (const auto& l : limits) bounds.push_back({l.lower, l.upper});
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd truth(model.dof_count()), q(model.dof_count());
    for (int j = 0; j < model.dof_count(); ++j) {
      const JointLimits& l = limits[static_cast<std::size_t>(j)];
      truth[j] = std::uniform_real_distribution<double>(l.lower + 0.2 * (l.upper - l.lower),
                                                        l.upper - 0.2 * (l.upper - l.lower))(rng);
      q[j] = l.clamp(truth[j] + std::uniform_real_distribution<double>(-0.2, 0.2)(rng) *
                                    (l.upper - l.lower) / 6.0);
    }
    const auto desired = solver.measure(truth);
    solver.solve(desired.data(), truth, bounds, q);
    EXPECT_LT((q - truth).cwiseAbs().maxCoeff(), 1e-3) << "trial " << trial;
    for (double e : solver.target_errors(desired.data(), q)) EXPECT_LT(e, 0.01);  // mm
  }
}

// Targets that jump around: teleports, unreachable points far away, per-frame noise, a
// direction flipping back and forth. The robot lags and misses, but never leaves its limits.
TEST(IkTrajectory, AdversarialTargetsNeverBreakALimit) {
  const RobotModel fixed = test_arm();
  for (const BaseMotion base : {BaseMotion::kFixed, BaseMotion::kPlanar, BaseMotion::kFloating}) {
    const RobotModel model = fixed.with_base(base);
    std::vector<IkTarget> targets = arm_targets(model);
    targets.push_back({IkTargetKind::kDirection, *model.find_frame("slider"),
                       *model.find_frame("upper"), false, 0.5, "forearm direction"});
    IkSolver solver(model, targets);
    std::mt19937 rng(static_cast<unsigned>(base) + 5);
    std::uniform_real_distribution<double> wide(-3.0, 3.0);
    for (const double dt : {0.01, 0.08}) {
      const int frames = 150;
      IkTargetFrames desired(frames, solver.desired_size());
      for (int k = 0; k < frames; ++k) {
        const int mode = (k / 25) % 4;
        for (int i = 0; i < desired.cols(); ++i) {
          double v = 0;
          switch (mode) {
            case 0: v = wide(rng); break;                   // noise every frame
            case 1: v = (k % 2 ? 1.0 : -1.0) * 0.4; break;  // teleport each frame
            case 2: v = 50.0; break;                        // far out of reach
            default: v = 0.1 * std::sin(0.3 * k) + 1e-3 * i; break;
          }
          desired(k, i) = v;
        }
        for (int t = 0; t < 3; ++t) {
          if (targets[static_cast<std::size_t>(t)].kind == IkTargetKind::kDirection) {
            Eigen::Map<Eigen::Vector3d> u(desired.row(k).data() + 3 * t);
            if (u.norm() > 0) u.normalize();
          }
        }
      }
      const auto result = solve_ik_trajectory(solver, desired, dt);
      EXPECT_TRUE(testing::within_limits(result.trajectory, model.dof_limits()))
          << "base " << static_cast<int>(base) << " dt " << dt;
      EXPECT_FALSE(result.unreachable_frames.empty());
      // Ends standing still.
      const auto& p = result.trajectory.positions;
      EXPECT_EQ(p.row(p.rows() - 1), p.row(p.rows() - 2));
    }
  }
}

TEST(IkTrajectory, StartsAtTheStartPoseAndRampsWithinLimits) {
  const RobotModel model = test_arm();
  IkSolver solver(model, arm_targets(model));
  Eigen::VectorXd goal(4);
  goal << 1.0, -2.0, 0.8, 0.04;  // far from rest: the ramp takes a while
  IkTargetFrames desired(10, solver.desired_size());
  const auto m = solver.measure(goal);
  for (int k = 0; k < 10; ++k) {
    for (int i = 0; i < solver.desired_size(); ++i) desired(k, i) = m[static_cast<std::size_t>(i)];
  }
  const auto result = solve_ik_trajectory(solver, desired, 0.01);
  const auto& t = result.trajectory;
  EXPECT_EQ(Eigen::VectorXd(t.positions.row(0).transpose()), model.rest_pose());
  EXPECT_GT(result.ramp_steps, 50);  // 2 rad at 2 rad/s needs more than a second
  EXPECT_TRUE(testing::within_limits(t, model.dof_limits()));
  const auto last = t.positions.row(result.frames.back().step);
  EXPECT_LT((last.transpose() - goal).cwiseAbs().maxCoeff(), 1e-3);
  // Holding still on the goal: at most a step of solver noise to brake, then at rest.
  EXPECT_LE(result.braking_steps, 1);
  EXPECT_EQ(t.positions.row(t.step_count() - 1), t.positions.row(t.step_count() - 2));
  EXPECT_LT((t.positions.row(t.step_count() - 1) - last).cwiseAbs().maxCoeff(), 1e-6);
  t.validate("ik");
}

}  // namespace
}  // namespace jl2p
