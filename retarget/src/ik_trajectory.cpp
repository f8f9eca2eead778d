#include "jl2p/retarget/ik_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "jl2p/util/error.hpp"
#include "jl2p/util/stop_signal.hpp"

namespace jl2p {
namespace {

constexpr int kMaxBrakingSteps = 1000000;

// Steps of a synchronised trapezoidal move over `distance` per joint: accelerate for a quarter
// of the time, cruise for half, decelerate for a quarter. Peak speed is 4/3 * d / T and
// acceleration 16/3 * d / T^2 per joint, so T is the largest of what each joint needs.
int ramp_step_count(const Eigen::VectorXd& distance, const std::vector<JointLimits>& limits,
                    double dt) {
  double duration = 0.0;
  for (Eigen::Index j = 0; j < distance.size(); ++j) {
    const double d = std::abs(distance[j]);
    if (d == 0.0) continue;
    const JointLimits& l = limits[static_cast<std::size_t>(j)];
    const double v = l.velocity * (1.0 - kLimitMargin);
    const double a = l.acceleration * (1.0 - kLimitMargin);
    duration = std::max({duration, 4.0 * d / (3.0 * v), std::sqrt(16.0 * d / (3.0 * a))});
  }
  return duration == 0.0 ? 0 : static_cast<int>(std::ceil(duration / dt - 1e-9));
}

// Fraction of the move done at time t of a trapezoid lasting `total` (quarter ramps).
double trapezoid_fraction(double t, double total) {
  const double ta = total / 4.0;
  const double peak = 1.0 / (total - ta);
  const double accel = peak / ta;
  if (t <= 0.0) return 0.0;
  if (t >= total) return 1.0;
  if (t < ta) return 0.5 * accel * t * t;
  if (t <= total - ta) return 0.5 * accel * ta * ta + peak * (t - ta);
  const double left = total - t;
  return 1.0 - 0.5 * accel * left * left;
}

}  // namespace

void finite_difference_derivatives(JointTrajectory& t, double dt) {
  const Eigen::Index steps = t.positions.rows();
  const Eigen::Index n = t.positions.cols();
  t.velocities = Eigen::MatrixXd::Zero(steps, n);
  t.accelerations = Eigen::MatrixXd::Zero(steps, n);
  for (Eigen::Index k = 1; k < steps; ++k) {
    t.velocities.row(k) = (t.positions.row(k) - t.positions.row(k - 1)) / dt;
    t.accelerations.row(k) = (t.velocities.row(k) - t.velocities.row(k - 1)) / dt;
  }
}

namespace {

// The start pose of a solve (the rest pose unless given), checked against the model.
Eigen::VectorXd checked_start_pose(const RobotModel& model, const Eigen::VectorXd& given) {
  const int dof = model.dof_count();
  const std::vector<JointLimits> limits = model.dof_limits();
  Eigen::VectorXd start = given.size() ? given : model.rest_pose();
  if (start.size() != dof) {
    throw InputError("start pose", "has " + std::to_string(start.size()) + " values, robot '" +
                                       model.name() + "' has " + std::to_string(dof) + " joints");
  }
  for (int j = 0; j < dof; ++j) {
    if (!limits[static_cast<std::size_t>(j)].contains(start[j])) {
      throw InputError("start pose", "joint '" + model.dof_names()[static_cast<std::size_t>(j)] +
                                         "' is outside its position limits");
    }
  }
  return start;
}

std::vector<StepBounds> position_bounds(const std::vector<JointLimits>& limits) {
  std::vector<StepBounds> bounds;
  for (const JointLimits& l : limits) bounds.push_back({l.lower, l.upper});
  return bounds;
}

// The first frame's solution under position limits only, refined from `start`.
Eigen::VectorXd solve_first_frame(IkSolver& solver, const double* desired,
                                  const std::vector<StepBounds>& bounds,
                                  const Eigen::VectorXd& start) {
  Eigen::VectorXd first = start;
  // No frame before it: undamped (the ramp brings the robot there).
  for (int pass = 0; pass < 3; ++pass)
    solver.solve(desired, first, Eigen::VectorXd(), bounds, first);
  return first;
}

// The ramp from `start` to `first` after the step at `start`: ramp_step_count steps dt apart
// along the trapezoid.
void append_ramp(const Eigen::VectorXd& start, const Eigen::VectorXd& first,
                 const std::vector<JointLimits>& limits, double dt,
                 std::vector<Eigen::VectorXd>& steps) {
  const int ramp = ramp_step_count(first - start, limits, dt);
  for (int k = 1; k <= ramp; ++k) {
    const double s = trapezoid_fraction(k * dt, ramp * dt);
    steps.push_back(start + s * (first - start));
  }
}

// The report of a frame solved at q (trajectory row `step`): its target errors and whether
// they make it unreachable.
IkFrameReport frame_report(const IkSolver& solver, const double* desired, const Eigen::VectorXd& q,
                           int step, const IkTrajectoryOptions& options) {
  IkFrameReport report;
  report.step = step;
  report.target_errors = solver.target_errors(desired, q);
  for (std::size_t t = 0; t < report.target_errors.size(); ++t) {
    const double e = report.target_errors[t];
    if (solver.targets()[t].kind == IkTargetKind::kPosition) {
      report.max_position_error_mm = std::max(report.max_position_error_mm, e);
    } else {
      report.max_direction_error_deg = std::max(report.max_direction_error_deg, e);
    }
  }
  report.unreachable = report.max_position_error_mm > options.unreachable_position_mm ||
                       report.max_direction_error_deg > options.unreachable_direction_deg;
  return report;
}

// Brakes from (q, velocity per second) to a stop at the acceleration limits, appending the
// steps (dt apart); returns how many.
int append_braking(const std::vector<JointLimits>& limits, double dt, Eigen::VectorXd q,
                   Eigen::VectorXd velocity, std::vector<Eigen::VectorXd>& steps) {
  const auto dof = static_cast<int>(q.size());
  int braking_steps = 0;
  for (int k = 0; k < kMaxBrakingSteps && velocity.cwiseAbs().maxCoeff() > 0.0; ++k) {
    Eigen::VectorXd next(dof);
    for (int j = 0; j < dof; ++j) {
      next[j] = braking_step(limits[static_cast<std::size_t>(j)], q[j], velocity[j], dt);
    }
    velocity = (next - q) / dt;
    q = next;
    steps.push_back(q);
    ++braking_steps;
  }
  return braking_steps;
}

// The trajectory through `steps` (dt apart), with finite-difference derivatives.
JointTrajectory trajectory_through(const RobotModel& model, const std::vector<JointLimits>& limits,
                                   const std::vector<Eigen::VectorXd>& steps, double dt) {
  JointTrajectory t;
  t.joint_names = model.dof_names();
  t.joint_kinds = model.dof_kinds();
  t.limits = limits;
  t.positions.resize(static_cast<Eigen::Index>(steps.size()), model.dof_count());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    t.times_s.push_back(static_cast<double>(k) * dt);
    t.positions.row(static_cast<Eigen::Index>(k)) = steps[k].transpose();
  }
  finite_difference_derivatives(t, dt);
  return t;
}

}  // namespace

Eigen::MatrixXd solve_ik_path(IkSolver& solver, const IkTargetFrames& targets, double dt,
                              const Eigen::VectorXd& start_pose,
                              const std::function<void(std::size_t, std::size_t)>& on_frame) {
  const RobotModel& model = solver.model();
  solver.set_time_step(dt);
  if (targets.rows() < 1 || targets.cols() != solver.desired_size()) {
    throw std::invalid_argument("solve_ik_path: targets have the wrong shape");
  }
  const Eigen::VectorXd start = checked_start_pose(model, start_pose);
  const std::vector<StepBounds> bounds = position_bounds(model.dof_limits());
  solver.forget_held_joints();
  Eigen::MatrixXd path(targets.rows(), model.dof_count());
  Eigen::VectorXd q = solve_first_frame(solver, targets.row(0).data(), bounds, start);
  path.row(0) = q.transpose();
  Eigen::VectorXd velocity = Eigen::VectorXd::Zero(model.dof_count());  // per frame
  for (Eigen::Index f = 1; f < targets.rows(); ++f) {
    const Eigen::VectorXd previous = q;
    const Eigen::VectorXd prediction = q + velocity;
    solver.solve(targets.row(f).data(), prediction, previous, bounds, q);
    velocity = q - previous;
    path.row(f) = q.transpose();
    if (on_frame)
      on_frame(static_cast<std::size_t>(f) + 1, static_cast<std::size_t>(targets.rows()));
    stop_point("solving the IK");
  }
  return path;
}

IkTrajectoryResult solve_ik_trajectory(IkSolver& solver, const IkTargetFrames& targets, double dt,
                                       const IkTrajectoryOptions& options) {
  const RobotModel& model = solver.model();
  const int dof = model.dof_count();
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("solve_ik_trajectory: bad dt");
  if (targets.rows() < 1 || targets.cols() != solver.desired_size()) {
    throw std::invalid_argument("solve_ik_trajectory: targets have the wrong shape");
  }
  const std::vector<JointLimits> limits = model.dof_limits();
  const Eigen::VectorXd start = checked_start_pose(model, options.start_pose);

  std::vector<Eigen::VectorXd> steps;
  steps.push_back(start);
  solver.forget_held_joints();
  solver.set_time_step(dt);

  std::vector<StepBounds> bounds = position_bounds(limits);
  const Eigen::VectorXd first = solve_first_frame(solver, targets.row(0).data(), bounds, start);

  append_ramp(start, first, limits, dt, steps);

  IkTrajectoryResult result;
  result.ramp_steps = static_cast<int>(steps.size());
  Eigen::VectorXd q = steps.back();
  // The ramp's last step still moves a little (the mean speed of its last dt).
  Eigen::VectorXd velocity = steps.size() > 1 ? Eigen::VectorXd((q - steps[steps.size() - 2]) / dt)
                                              : Eigen::VectorXd::Zero(dof);
  for (Eigen::Index f = 0; f < targets.rows(); ++f) {
    for (int j = 0; j < dof; ++j) {
      bounds[static_cast<std::size_t>(j)] =
          step_bounds(limits[static_cast<std::size_t>(j)], q[j], velocity[j], dt);
    }
    const Eigen::VectorXd prediction = q + dt * velocity;
    // Warm start: the constant-velocity prediction (inside the bounds but for rounding).
    Eigen::VectorXd next = prediction;
    solver.solve(targets.row(f).data(), prediction, q, bounds, next);
    result.mean_iterations += solver.last_iterations() / static_cast<double>(targets.rows());
    velocity = (next - q) / dt;
    q = next;
    steps.push_back(q);

    IkFrameReport report =
        frame_report(solver, targets.row(f).data(), q, static_cast<int>(steps.size()) - 1, options);
    if (report.unreachable) result.unreachable_frames.push_back(static_cast<int>(f));
    result.frames.push_back(std::move(report));
    if (options.on_frame) {
      options.on_frame(static_cast<std::size_t>(f) + 1, static_cast<std::size_t>(targets.rows()));
    }
    stop_point("solving the IK");
  }

  result.braking_steps = append_braking(limits, dt, q, velocity, steps);
  result.trajectory = trajectory_through(model, limits, steps, dt);
  return result;
}

}  // namespace jl2p
