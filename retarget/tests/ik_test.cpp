#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "jl2p/retarget/ik_solver.hpp"
#include "jl2p/retarget/ik_trajectory.hpp"
#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/retarget/mapping.hpp"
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
    solver.solve(desired.data(), truth, truth, bounds, q);
    EXPECT_LT((q - truth).cwiseAbs().maxCoeff(), 1e-3) << "trial " << trial;
    for (double e : solver.target_errors(desired.data(), q)) EXPECT_LT(e, 0.01);  // mm
  }
}

// The residuals IkSolver documents, written once over the scalar type (the way a Ceres
// autodiff functor is), to check the solver's analytic Jacobian against automatic
// differentiation.
template <typename T>
std::vector<T> reference_residuals(const RobotModel& model, const std::vector<IkTarget>& targets,
                                   const IkOptions& options, const double* desired,
                                   const Eigen::VectorXd& prediction,
                                   const Eigen::VectorXd& previous, const T* q) {
  KinematicsWorkspace<T> ws(model);
  forward_kinematics(model, q, ws);
  std::vector<T> r;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const IkTarget& t = targets[i];
    Eigen::Matrix<T, 3, 1> v = frame_position(model, ws, t.frame);
    if (t.anchor >= 0) v -= frame_position(model, ws, t.anchor);
    double scale = t.weight / kIkPositionScaleM;
    if (t.kind == IkTargetKind::kDirection) {
      using std::sqrt;
      v /= sqrt(v.squaredNorm() + T(1e-18));
      scale = t.weight / kIkDirectionScale;
    }
    for (int a = 0; a < (t.horizontal_only ? 2 : 3); ++a) {
      r.push_back(scale * (v[a] - desired[3 * i + static_cast<std::size_t>(a)]));
    }
  }
  const Eigen::VectorXd rest = model.rest_pose();
  for (int j = 0; j < model.dof_count(); ++j) {
    const double posture = options.posture_weights.empty()
                               ? options.rest_weight
                               : options.posture_weights[static_cast<std::size_t>(j)];
    r.push_back(options.smoothness_weight * (q[j] - prediction[j]));
    r.push_back(options.damping_weight * (q[j] - previous[j]));
    r.push_back(posture * (q[j] - rest[j]));
  }
  return r;
}

// Random values for every joint: inside finite limits, within +-1 (rad or m) otherwise.
Eigen::VectorXd random_configuration(const RobotModel& model, std::mt19937& rng) {
  Eigen::VectorXd q(model.dof_count());
  const auto limits = model.dof_limits();
  for (int j = 0; j < model.dof_count(); ++j) {
    const JointLimits& l = limits[static_cast<std::size_t>(j)];
    q[j] = std::uniform_real_distribution<double>(std::max(l.lower, -1.0),
                                                  std::min(l.upper, 1.0))(rng);
  }
  return q;
}

TEST(IkSolver, JacobianMatchesAutomaticDifferentiation) {
  constexpr int kJetSize = 32;  // enough for every robot below
  using Jet = ceres::Jet<double, kJetSize>;
  struct Case {
    std::shared_ptr<const RobotModel> model;
    std::vector<IkTarget> targets;
    IkOptions options;
  };
  std::vector<Case> cases;
  const RobotModel arm = test_arm();
  for (const BaseMotion base : {BaseMotion::kFixed, BaseMotion::kPlanar, BaseMotion::kFloating}) {
    auto model = std::make_shared<const RobotModel>(arm.with_base(base));
    std::vector<IkTarget> targets = arm_targets(*model);
    targets.push_back({IkTargetKind::kDirection, *model->find_frame("slider"),
                       *model->find_frame("upper"), false, 0.5, "forearm direction"});
    targets.push_back({IkTargetKind::kPosition, *model->find_frame("tool"), -1, true, 2.0, "xy"});
    IkOptions options;
    options.smoothness_weight = 0.3;
    options.damping_weight = 0.7;
    options.rest_weight = 0.05;
    for (int j = 0; j < model->dof_count(); ++j) options.posture_weights.push_back(0.1 * j);
    cases.push_back({model, targets, options});
  }
  const auto robots = std::filesystem::path(JL2P_CONFIG_DIR) / "robots";
  for (const char* name : {"upper_body_11dof", "humanoid_20dof", "so100_arm", "wheeled_arm"}) {
    const Mapping m = load_mapping(robots / (std::string(name) + "_mapping.yaml"));
    cases.push_back({m.ik_model, m.ik_targets, m.ik});
  }
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const Case& c : cases) {
    const RobotModel& model = *c.model;
    const int dof = model.dof_count();
    ASSERT_LE(dof, kJetSize);
    IkSolver solver(model, c.targets, c.options);
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::VectorXd q = random_configuration(model, rng);
      const Eigen::VectorXd prediction = random_configuration(model, rng);
      const Eigen::VectorXd previous = random_configuration(model, rng);
      std::vector<double> desired(static_cast<std::size_t>(solver.desired_size()));
      for (double& d : desired) d = unit(rng);
      Eigen::VectorXd residuals;
      IkJacobian jacobian;
      solver.evaluate(desired.data(), prediction, previous, q, residuals, jacobian);

      std::vector<Jet> q_jet(static_cast<std::size_t>(dof));
      for (int j = 0; j < dof; ++j) q_jet[static_cast<std::size_t>(j)] = Jet(q[j], j);
      const std::vector<Jet> reference = reference_residuals(
          model, c.targets, c.options, desired.data(), prediction, previous, q_jet.data());
      ASSERT_EQ(residuals.size(), static_cast<Eigen::Index>(reference.size())) << model.name();
      ASSERT_EQ(jacobian.cols(), dof);
      for (Eigen::Index r = 0; r < residuals.size(); ++r) {
        const Jet& e = reference[static_cast<std::size_t>(r)];
        EXPECT_NEAR(residuals[r], e.a, 1e-12 * (1.0 + std::abs(e.a))) << model.name() << " " << r;
        for (int j = 0; j < dof; ++j) {
          EXPECT_NEAR(jacobian(r, j), e.v[j], 1e-9 * (1.0 + std::abs(e.v[j])))
              << model.name() << " residual " << r << " joint " << j;
        }
      }
    }
  }
}

// Frames whose targets pull joints against their boxes (targets of a configuration up to
// 0.3 rad or m away, narrow boxes): the answer is always at least as good as the feasible
// points at hand (the box centre, the goal clamped into the box), and in at least 95% of
// these hard frames it meets the KKT conditions of the box optimum: the gradient vanishes for
// joints inside the box and points outward at an active bound (to 1% of the gradient at the
// start: Ceres stops at a relative cost change of 1e-4 or its iteration cap, so the gradient
// is small, not zero).
TEST(IkSolver, BoxSolutionsAreBoxOptima) {
  const RobotModel model = test_arm().with_base(BaseMotion::kPlanar);
  std::vector<IkTarget> targets = arm_targets(model);
  targets.push_back({IkTargetKind::kDirection, *model.find_frame("slider"),
                     *model.find_frame("upper"), false, 0.5, "forearm direction"});
  IkSolver solver(model, targets);
  std::mt19937 rng(23);
  int active = 0;      // joints ending on a bound
  int kkt_points = 0;  // trials ending at a KKT point
  const auto cost_and_gradient = [&](const double* desired, const Eigen::VectorXd& prediction,
                                     const Eigen::VectorXd& q, Eigen::VectorXd* gradient) {
    Eigen::VectorXd residuals;
    IkJacobian jacobian;
    solver.evaluate(desired, prediction, prediction, q, residuals, jacobian);
    if (gradient != nullptr) *gradient = jacobian.transpose() * residuals;
    return 0.5 * residuals.squaredNorm();
  };
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd centre = random_configuration(model, rng);
    Eigen::VectorXd goal = centre;
    std::vector<StepBounds> bounds;
    for (int j = 0; j < model.dof_count(); ++j) {
      const JointLimits l = model.dof_limits()[static_cast<std::size_t>(j)];
      goal[j] = l.clamp(centre[j] + std::uniform_real_distribution<double>(-0.3, 0.3)(rng));
      const double half = std::uniform_real_distribution<double>(0.005, 0.1)(rng);
      bounds.push_back({std::max(l.lower, centre[j] - half), std::min(l.upper, centre[j] + half)});
    }
    const auto desired = solver.measure(goal);
    Eigen::VectorXd q = centre;
    solver.solve(desired.data(), centre, centre, bounds, q);
    Eigen::VectorXd gradient, start_gradient;
    const double cost = cost_and_gradient(desired.data(), centre, q, &gradient);
    const double start_cost = cost_and_gradient(desired.data(), centre, centre, &start_gradient);
    Eigen::VectorXd clamped_goal = goal;
    for (int j = 0; j < model.dof_count(); ++j)
      clamped_goal[j] = bounds[static_cast<std::size_t>(j)].clamp(goal[j]);
    EXPECT_LE(cost, start_cost) << "trial " << trial;
    EXPECT_LE(cost, cost_and_gradient(desired.data(), centre, clamped_goal, nullptr) + 1e-9)
        << "trial " << trial;
    const double scale = start_gradient.cwiseAbs().maxCoeff();
    bool kkt = true;
    for (int j = 0; j < model.dof_count(); ++j) {
      const StepBounds& b = bounds[static_cast<std::size_t>(j)];
      ASSERT_GE(q[j], b.lower);
      ASSERT_LE(q[j], b.upper);
      double projected = gradient[j];
      if (q[j] <= b.lower) projected = std::min(projected, 0.0);
      if (q[j] >= b.upper) projected = std::max(projected, 0.0);
      active += q[j] <= b.lower || q[j] >= b.upper;
      kkt = kkt && std::abs(projected) <= 1e-2 * scale;
    }
    kkt_points += kkt;
  }
  EXPECT_GE(kkt_points, 190);
  EXPECT_GT(active, 200);  // the boxes did bind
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

// Singularity damping: with the arms hanging straight, a shoulder's twist moves the hand
// nowhere (zero leverage) and gets damping + singular_damping; the elbow, with the forearm as its
// lever, gets the plain damping. Read off the damping rows of the Jacobian (weight / time step).
TEST(IkSolver, AJointWithoutLeverageIsDampedMore) {
  const Mapping m =
      load_mapping(std::filesystem::path(JL2P_CONFIG_DIR) / "robots/upper_body_11dof_mapping.yaml");
  IkOptions options = m.ik;
  options.damping_weight = 0.1;
  options.singular_damping = 3.0;
  IkSolver solver(*m.ik_model, m.ik_targets, options);
  solver.set_time_step(0.08);
  const Eigen::VectorXd rest = m.ik_model->rest_pose();
  const std::vector<double> desired = solver.measure(rest);
  std::vector<StepBounds> bounds;
  for (const JointLimits& l : m.ik_model->dof_limits()) bounds.push_back({l.lower, l.upper});
  Eigen::VectorXd q = rest;
  solver.solve(desired.data(), rest, rest, bounds, q);
  Eigen::VectorXd residuals;
  IkJacobian jacobian;
  solver.evaluate(desired.data(), rest, rest, q, residuals, jacobian);
  const int dof = m.ik_model->dof_count();
  const Eigen::Index first_regulariser = jacobian.rows() - 3 * dof;
  const auto damping_of = [&](const char* joint) {
    const int j = *m.ik_model->find_dof(joint);
    return jacobian(first_regulariser + 3 * j + 1, j) * 0.08;  // rows: smoothness, damping, rest
  };
  EXPECT_NEAR(damping_of("l_shoulder_yaw"), 0.1 + 3.0, 1e-6);
  EXPECT_NEAR(damping_of("l_elbow"), 0.1, 1e-9);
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
