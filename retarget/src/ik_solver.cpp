#include "jl2p/retarget/ik_solver.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

// Which bound a joint is held at while solving (the active set of the bound constraints).
enum class HeldAt : signed char { kFree, kLower, kUpper };

// What the cost function reads; owned by the solver, updated before each frame's solve.
struct FrameCostData {
  const RobotModel* model = nullptr;
  const std::vector<IkTarget>* targets = nullptr;
  const double* desired = nullptr;  // 3 per target
  Eigen::VectorXd prediction;
  Eigen::VectorXd previous;
  Eigen::VectorXd rest;
  double smoothness_weight = 0.0;
  Eigen::VectorXd damping_weights;  // per joint: IkOptions::damping_weight + singularity damping
  double inverse_time_step = 1.0;   // 1 / s: the damping weighs (q - previous) / time step
  bool damped = true;               // false: no previous frame (the damping residuals are 0)
  Eigen::VectorXd rest_weights;     // per joint
  // Joints held at a bound (IkSolver::solve): while `hold` is set their Jacobian columns are
  // zero, so every Ceres step leaves them exactly where they are.
  const std::vector<HeldAt>* held = nullptr;
  bool hold = false;
};

int residual_count(const std::vector<IkTarget>& targets, int dof) {
  int n = 3 * dof;  // per joint: smoothness, damping, rest
  for (const IkTarget& t : targets) n += t.horizontal_only ? 2 : 3;
  return n;
}

// The movable joints (indices into RobotModel::joints()) between a frame and the root.
std::vector<int> moving_joints_above(const RobotModel& model, int frame) {
  std::vector<int> out;
  int link = model.frames()[static_cast<std::size_t>(frame)].link;
  for (;;) {
    const int joint = model.links()[static_cast<std::size_t>(link)].parent_joint;
    if (joint < 0) return out;
    const RobotJoint& j = model.joints()[static_cast<std::size_t>(joint)];
    if (j.dof >= 0) out.push_back(joint);
    link = j.parent_link;
  }
}

// Residuals of one frame over the whole configuration, with their exact Jacobian from one FK
// (the geometric Jacobian: a revolute joint moves a point p at (R axis) x (p - joint origin)
// per radian, a prismatic one at R axis per metre; world frame, metres). The same residuals
// written over Ceres Jets agree to rounding (IkSolver.JacobianMatchesAutomaticDifferentiation),
// at a fraction of the cost of autodiff through the kinematic tree.
class FrameCost final : public ceres::CostFunction {
 public:
  explicit FrameCost(const FrameCostData* data)
      : data_(data), workspace_(*data->model), target_jacobian_(3, data->model->dof_count()) {
    const RobotModel& model = *data->model;
    set_num_residuals(residual_count(*data->targets, model.dof_count()));
    mutable_parameter_block_sizes()->push_back(model.dof_count());
    for (const IkTarget& t : *data->targets) {
      frame_joints_.push_back(moving_joints_above(model, t.frame));
      anchor_joints_.push_back(t.anchor >= 0 ? moving_joints_above(model, t.anchor)
                                             : std::vector<int>{});
    }
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const RobotModel& model = *data_->model;
    const int dof = model.dof_count();
    const double* q = parameters[0];
    forward_kinematics(model, q, workspace_);
    double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;  // row-major
    if (jacobian != nullptr) std::fill_n(jacobian, num_residuals() * dof, 0.0);
    int r = 0;
    const double* desired = data_->desired;
    for (std::size_t i = 0; i < data_->targets->size(); ++i, desired += 3)
      r += target_residuals(i, desired, r, residuals, jacobian);
    regulariser_residuals(q, r, residuals, jacobian);
    if (jacobian != nullptr && data_->hold) zero_held_columns(jacobian);
    return true;
  }

 private:
  // Writes target i's 2 or 3 residuals (and Jacobian rows, if `jacobian`) from row r, at the
  // configuration of the last forward_kinematics; returns how many rows it wrote.
  int target_residuals(std::size_t i, const double* desired, int r, double* residuals,
                       double* jacobian) const {
    const RobotModel& model = *data_->model;
    const int dof = model.dof_count();
    const IkTarget& target = (*data_->targets)[i];
    const Eigen::Vector3d frame = frame_position(model, workspace_, target.frame);
    Eigen::Vector3d v = frame;
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
    if (target.anchor >= 0) {
      anchor = frame_position(model, workspace_, target.anchor);
      v -= anchor;
    }
    // d(residual)/d(v): scale * I for positions; for directions the derivative of the
    // normalisation u = v / s, s = sqrt(|v|^2 + eps): (I - u u^T) / s.
    Eigen::Matrix3d d_residual = Eigen::Matrix3d::Identity();
    const bool position = target.kind == IkTargetKind::kPosition;
    if (!position) {
      const double s = std::sqrt(v.squaredNorm() + 1e-18);
      v /= s;
      d_residual = (Eigen::Matrix3d::Identity() - v * v.transpose()) / s;
    }
    const double scale = target.weight / (position ? kIkPositionScaleM : kIkDirectionScale);
    const int axes = target.horizontal_only ? 2 : 3;
    for (int a = 0; a < axes; ++a) residuals[r + a] = scale * (v[a] - desired[a]);
    if (jacobian != nullptr) {
      target_jacobian_.setZero();
      add_point_jacobian(frame_joints_[i], frame, 1.0);
      if (target.anchor >= 0) add_point_jacobian(anchor_joints_[i], anchor, -1.0);
      for (int a = 0; a < axes; ++a) {
        Eigen::Map<Eigen::RowVectorXd>(jacobian + (r + a) * dof, dof) =
            scale * (d_residual.row(a) * target_jacobian_);
      }
    }
    return axes;
  }

  // Writes the smoothness, damping and posture residual of each joint from row r (3 per joint,
  // the last rows); their Jacobian entries are the diagonal weights.
  void regulariser_residuals(const double* q, int r, double* residuals, double* jacobian) const {
    const int dof = data_->model->dof_count();
    for (int j = 0; j < dof; ++j) {
      residuals[r] = data_->smoothness_weight * (q[j] - data_->prediction[j]);
      if (jacobian != nullptr) jacobian[r * dof + j] = data_->smoothness_weight;
      ++r;
      const double damping =
          data_->damped ? data_->damping_weights[j] * data_->inverse_time_step : 0.0;
      residuals[r] = damping * (q[j] - data_->previous[j]);
      if (jacobian != nullptr) jacobian[r * dof + j] = damping;
      ++r;
      residuals[r] = data_->rest_weights[j] * (q[j] - data_->rest[j]);
      if (jacobian != nullptr) jacobian[r * dof + j] = data_->rest_weights[j];
      ++r;
    }
  }

  // Zeroes the Jacobian columns of the joints held at a bound (see FrameCostData::held).
  void zero_held_columns(double* jacobian) const {
    const int dof = data_->model->dof_count();
    for (int j = 0; j < dof; ++j) {
      if ((*data_->held)[static_cast<std::size_t>(j)] == HeldAt::kFree) continue;
      for (int row = 0; row < num_residuals(); ++row) jacobian[row * dof + j] = 0.0;
    }
  }

  // target_jacobian_ += sign * d(point)/dq, for a point on the link below `joints`.
  void add_point_jacobian(const std::vector<int>& joints, const Eigen::Vector3d& point,
                          double sign) const {
    const RobotModel& model = *data_->model;
    for (const int index : joints) {
      const RobotJoint& joint = model.joints()[static_cast<std::size_t>(index)];
      const auto child = static_cast<std::size_t>(joint.child_link);
      const Eigen::Vector3d axis = workspace_.link_rotation[child] * joint.axis;  // world
      if (joint.kind == JointKind::kRevolute) {
        target_jacobian_.col(joint.dof) +=
            sign * axis.cross(point - workspace_.link_translation[child]);
      } else {
        target_jacobian_.col(joint.dof) += sign * axis;
      }
    }
  }

  const FrameCostData* data_;
  std::vector<std::vector<int>> frame_joints_;   // per target
  std::vector<std::vector<int>> anchor_joints_;  // per target (empty: world origin)
  mutable KinematicsWorkspace<double> workspace_;
  mutable Eigen::Matrix<double, 3, Eigen::Dynamic> target_jacobian_;  // d(v)/dq of one target
};

// Ends a solve at its first rejected step. Ceres handles bounds by clamping its steps into the
// box, so a joint pressing against its bound makes the trust region shrink step after step
// (10 iterations for little progress); a rejected step is the sign to stop and hold the
// pressing joints at their bounds instead (see IkSolver::solve).
class StopAtRejectedStep final : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration > 0 && !summary.step_is_successful) {
      stopped = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool stopped = false;
};

// A position target nearer than this to a joint's origin gives it no lever (metres).
constexpr double kMinLeverArmM = 0.01;

// Active-set rounds per frame: each round is one Ceres solve with the held joints fixed (the
// held set of a walking humanoid settles within two rounds in most frames).
constexpr int kMaxActiveSetRounds = 4;

// Throws std::invalid_argument for a target whose frame or anchor is not a frame of the model
// (or a direction without a distinct anchor).
void check_target_frames(const RobotModel& model, const std::vector<IkTarget>& targets) {
  const int frame_count = static_cast<int>(model.frames().size());
  for (const IkTarget& t : targets) {
    if (t.frame < 0 || t.frame >= frame_count || t.anchor < -1 || t.anchor >= frame_count ||
        (t.kind == IkTargetKind::kDirection && (t.anchor < 0 || t.anchor == t.frame))) {
      throw std::invalid_argument("IkSolver: target '" + t.label + "' has bad frame indices");
    }
  }
}

// The regulariser weights and poses of the cost (prediction and previous start at zero).
void set_regularisers(const RobotModel& model, const IkOptions& options, FrameCostData& d) {
  const int dof = model.dof_count();
  d.prediction = Eigen::VectorXd::Zero(dof);
  d.previous = Eigen::VectorXd::Zero(dof);
  d.rest = model.rest_pose();
  d.smoothness_weight = options.smoothness_weight;
  d.damping_weights = Eigen::VectorXd::Constant(dof, options.damping_weight);
  d.rest_weights = Eigen::VectorXd::Constant(dof, options.rest_weight);
  for (std::size_t j = 0; j < options.posture_weights.size(); ++j)
    d.rest_weights[static_cast<Eigen::Index>(j)] = options.posture_weights[j];
}

// Per configuration value: whether it is a revolute joint with a lever on a position target.
// A frame at a joint's origin, with only joints at the same point in between, never moves
// with it (an ankle's target at the ankle): no lever. (Rigid offsets: measured at rest.)
std::vector<bool> joints_with_lever(const RobotModel& model, const std::vector<IkTarget>& targets) {
  std::vector<bool> has_lever(static_cast<std::size_t>(model.dof_count()), false);
  const auto rest = frame_positions(model, model.rest_pose());
  for (const IkTarget& t : targets) {
    if (t.kind != IkTargetKind::kPosition) continue;
    for (const int frame : {t.frame, t.anchor}) {
      if (frame < 0) continue;
      const std::vector<int> above = moving_joints_above(model, frame);
      // Joints from the frame's nearest upwards: while every joint so far sits within
      // kMinLeverArmM of the frame (an ankle's pitch and roll at the ankle), none has a lever.
      bool all_at_frame = true;
      for (const int index : above) {
        const RobotJoint& joint = model.joints()[static_cast<std::size_t>(index)];
        // A link's own frame has the link's index.
        const Eigen::Vector3d origin = rest[static_cast<std::size_t>(joint.child_link)];
        all_at_frame =
            all_at_frame && (rest[static_cast<std::size_t>(frame)] - origin).norm() < kMinLeverArmM;
        if (joint.kind == JointKind::kRevolute && !all_at_frame)
          has_lever[static_cast<std::size_t>(joint.dof)] = true;
      }
    }
  }
  return has_lever;
}

// The residual rows of the position targets (in FrameCost's order).
std::vector<Eigen::Index> position_target_rows(const std::vector<IkTarget>& targets) {
  std::vector<Eigen::Index> rows;
  Eigen::Index row = 0;
  for (const IkTarget& t : targets) {
    const int axes = t.horizontal_only ? 2 : 3;
    for (int a = 0; a < axes; ++a, ++row) {
      if (t.kind == IkTargetKind::kPosition) rows.push_back(row);
    }
  }
  return rows;
}

// Ceres' settings for one frame's solve.
void set_solver_options(int max_iterations, ceres::Solver::Options& o) {
  // The normal equations (dof x dof) are much cheaper than a QR of the residual rows here,
  // and the problem is well conditioned (the regularisers keep J^T J positive definite).
  o.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  o.max_num_iterations = max_iterations;
  o.function_tolerance = 1e-4;
  o.gradient_tolerance = 1e-10;
  o.parameter_tolerance = 1e-8;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
}

}  // namespace

struct IkSolver::Problem {
  FrameCostData data;
  Eigen::VectorXd x;  // the parameter block Ceres works on
  ceres::Problem problem;
  ceres::Solver::Options options;
  const FrameCost* cost = nullptr;  // owned by `problem`
  // Joints held at a bound, carried from frame to frame (a joint at its limit stays there for
  // a while); FrameCost reads it.
  std::vector<HeldAt> held;
  StopAtRejectedStep stop_at_rejected_step;
  // Scratch of the KKT test.
  Eigen::VectorXd residuals;
  IkJacobian jacobian;
  Eigen::VectorXd gradient;
  std::vector<Eigen::Index> position_rows;  // residual rows of the position targets
  // Per configuration value: whether it is a revolute joint with a lever on a position target
  // (a target it moves that is not fixed at its own origin); only those get singularity damping.
  std::vector<bool> has_lever;

  // Sets Ceres' bounds and the start x (q clamped into the bounds); a pinned joint is held.
  void set_bounds(const std::vector<StepBounds>& bounds, const Eigen::VectorXd& q);
  // Puts the held joints at their bounds; returns how many are held.
  int place_held_joints(const std::vector<StepBounds>& bounds);
  // One Ceres solve with the held joints fixed; returns its iterations. All but the last
  // round stop at the first rejected step.
  int solve_round(bool last_round);
  // Holds the free joints that press against a bound and frees the held ones that pull back
  // inside, by the sign of `gradient` at x (KKT); returns whether the held set changed.
  bool update_held(const std::vector<StepBounds>& bounds);
};

void IkSolver::Problem::set_bounds(const std::vector<StepBounds>& bounds,
                                   const Eigen::VectorXd& q) {
  const int dof = data.model->dof_count();
  for (int j = 0; j < dof; ++j) {
    const StepBounds& b = bounds[static_cast<std::size_t>(j)];
    // Ceres wants lower < upper; a box pinned to one value is solved as a hair-wide one and
    // clamped below (and held: there is nothing to solve for).
    const double upper = std::max(b.upper, b.lower + 1e-12);
    problem.SetParameterLowerBound(x.data(), j, b.lower);
    problem.SetParameterUpperBound(x.data(), j, upper);
    x[j] = b.clamp(q[j]);
    if (b.upper <= b.lower) held[static_cast<std::size_t>(j)] = HeldAt::kLower;
  }
}

int IkSolver::Problem::place_held_joints(const std::vector<StepBounds>& bounds) {
  const int dof = data.model->dof_count();
  int held_count = 0;
  for (int j = 0; j < dof; ++j) {
    const HeldAt h = held[static_cast<std::size_t>(j)];
    if (h == HeldAt::kFree) continue;
    const StepBounds& b = bounds[static_cast<std::size_t>(j)];
    x[j] = h == HeldAt::kLower ? b.lower : b.upper;
    ++held_count;
  }
  return held_count;
}

int IkSolver::Problem::solve_round(bool last_round) {
  options.callbacks.clear();
  if (!last_round) options.callbacks.push_back(&stop_at_rejected_step);
  ceres::Solver::Summary summary;
  data.hold = true;
  ceres::Solve(options, &problem, &summary);
  data.hold = false;
  return static_cast<int>(summary.iterations.size());
}

bool IkSolver::Problem::update_held(const std::vector<StepBounds>& bounds) {
  const int dof = data.model->dof_count();
  bool changed = false;
  for (int j = 0; j < dof; ++j) {
    const StepBounds& b = bounds[static_cast<std::size_t>(j)];
    if (b.upper <= b.lower) continue;  // pinned: stays held
    const double tolerance = 1e-12 * (1.0 + std::abs(x[j]));
    const bool presses_lower = x[j] <= b.lower + tolerance && gradient[j] > 0.0;
    const bool presses_upper = x[j] >= b.upper - tolerance && gradient[j] < 0.0;
    const HeldAt want =
        presses_lower ? HeldAt::kLower : (presses_upper ? HeldAt::kUpper : HeldAt::kFree);
    HeldAt& h = held[static_cast<std::size_t>(j)];
    if (want != h) {
      h = want;
      changed = true;
    }
  }
  return changed;
}

IkSolver::IkSolver(const RobotModel& model, std::vector<IkTarget> targets, IkOptions options)
    : model_(model), targets_(std::move(targets)), options_(options) {
  const int dof = model_.dof_count();
  if (dof < 1) throw InputError(model_.source(), "IK needs at least one movable joint");
  check_target_frames(model_, targets_);
  problem_ = std::make_unique<Problem>();
  FrameCostData& d = problem_->data;
  d.model = &model_;
  d.targets = &targets_;
  if (!options_.posture_weights.empty() &&
      static_cast<int>(options_.posture_weights.size()) != dof) {
    throw std::invalid_argument("IkSolver: posture_weights needs one weight per joint");
  }
  set_regularisers(model_, options_, d);
  d.held = &problem_->held;
  problem_->x = d.rest;
  auto* cost = new FrameCost(&d);
  problem_->cost = cost;
  problem_->problem.AddResidualBlock(cost, nullptr, problem_->x.data());
  problem_->held.assign(static_cast<std::size_t>(dof), HeldAt::kFree);
  problem_->has_lever = joints_with_lever(model_, targets_);
  problem_->position_rows = position_target_rows(targets_);
  set_solver_options(options_.max_iterations, problem_->options);
}

IkSolver::~IkSolver() = default;

// Minimises the frame's cost over the box by an active-set method around Ceres. Ceres
// handles bounds by clamping its steps into the box, which stalls when a joint presses against
// its bound (see StopAtRejectedStep). So such joints are held at their bound (FrameCost zeroes
// their Jacobian columns: Ceres' steps leave them exactly there) and the rest are solved with
// Ceres' own bounds; after each round the gradient decides (KKT conditions) which free joints
// press against a bound (held) and which held joints pull back inside (released), until
// nothing changes. The held set carries over to the next frame (a joint at its limit stays
// there a while), and the last round runs to Ceres' own convergence.
void IkSolver::solve(const double* desired, const Eigen::VectorXd& prediction,
                     const Eigen::VectorXd& previous, const std::vector<StepBounds>& bounds,
                     Eigen::VectorXd& q) {
  Problem& p = *problem_;
  const int dof = model_.dof_count();
  p.data.damped = previous.size() == dof;
  if (p.data.damped && options_.singular_damping > 0.0)
    update_singular_damping(desired, prediction, previous, q);
  p.data.desired = desired;
  p.data.prediction = prediction;
  if (p.data.damped) p.data.previous = previous;
  p.set_bounds(bounds, q);
  last_iterations_ = 0;
  for (int round = 0; round < kMaxActiveSetRounds; ++round) {
    const bool last_round = round + 1 == kMaxActiveSetRounds;
    const int held_count = p.place_held_joints(bounds);
    p.stop_at_rejected_step.stopped = false;
    if (held_count < dof) last_iterations_ += p.solve_round(last_round);
    if (last_round) break;
    // KKT: the gradient of 1/2 |r|^2 is J^T r (all columns); at a lower bound a positive
    // component presses outward (the cost falls below the bound), at an upper bound a
    // negative one does.
    evaluate(desired, prediction, previous, p.x, p.residuals, p.jacobian);
    p.gradient.noalias() = p.jacobian.transpose() * p.residuals;
    const bool changed = p.update_held(bounds);
    if (!changed && !p.stop_at_rejected_step.stopped) break;
  }
  for (int j = 0; j < dof; ++j) {
    const double v = std::isfinite(p.x[j]) ? p.x[j] : q[j];
    q[j] = bounds[static_cast<std::size_t>(j)].clamp(v);
  }
}

// Leverage of a joint: how far its motion moves the position targets, |its column of the
// position-target rows of the Jacobian| (residual units per radian; a weight-1 target counts 1
// per cm). Below kFullLeverage a joint that moves a position target is near a singularity of its
// chain (the shoulder's twist with the elbow almost straight) and gets extra damping, growing
// quadratically to singular_damping at zero leverage, so that it does not swing far to shave a
// millimetre off a target. Joints that move no position target (a head tilt that only aims a
// direction), or only targets at their own origin (an ankle's, at the ankle), and prismatic
// joints get none.
void IkSolver::update_singular_damping(const double* desired, const Eigen::VectorXd& prediction,
                                       const Eigen::VectorXd& previous, const Eigen::VectorXd& q) {
  Problem& p = *problem_;
  const int dof = model_.dof_count();
  evaluate(desired, prediction, previous, q, p.residuals, p.jacobian);
  for (int j = 0; j < dof; ++j) {
    double squared = 0.0;
    for (const Eigen::Index row : p.position_rows)
      squared += p.jacobian(row, j) * p.jacobian(row, j);
    const double leverage = std::sqrt(squared);
    const double shortfall = p.has_lever[static_cast<std::size_t>(j)]
                                 ? std::max(0.0, 1.0 - leverage / kFullLeverage)
                                 : 0.0;
    p.data.damping_weights[j] =
        options_.damping_weight + options_.singular_damping * shortfall * shortfall;
  }
}

void IkSolver::set_time_step(double seconds) {
  if (!(seconds > 0.0) || !std::isfinite(seconds))
    throw std::invalid_argument("IkSolver: the time step must be positive");
  problem_->data.inverse_time_step = 1.0 / seconds;
}

void IkSolver::forget_held_joints() {
  std::fill(problem_->held.begin(), problem_->held.end(), HeldAt::kFree);
}

void IkSolver::evaluate(const double* desired, const Eigen::VectorXd& prediction,
                        const Eigen::VectorXd& previous, const Eigen::VectorXd& q,
                        Eigen::VectorXd& residuals, IkJacobian& jacobian) {
  Problem& p = *problem_;
  p.data.desired = desired;
  p.data.prediction = prediction;
  p.data.damped = previous.size() == model_.dof_count();
  if (p.data.damped) p.data.previous = previous;
  residuals.resize(p.cost->num_residuals());
  jacobian.resize(p.cost->num_residuals(), model_.dof_count());
  const double* parameters[] = {q.data()};
  double* jacobians[] = {jacobian.data()};
  p.cost->Evaluate(parameters, residuals.data(), jacobians);
}

std::vector<double> IkSolver::measure(const Eigen::VectorXd& q) const {
  KinematicsWorkspace<double> ws(model_);
  forward_kinematics(model_, q.data(), ws);
  std::vector<double> out;
  out.reserve(3 * targets_.size());
  for (const IkTarget& t : targets_) {
    Eigen::Vector3d v = frame_position(model_, ws, t.frame);
    if (t.anchor >= 0) v -= frame_position(model_, ws, t.anchor);
    if (t.kind == IkTargetKind::kDirection) v.normalize();
    out.insert(out.end(), {v.x(), v.y(), v.z()});
  }
  return out;
}

std::vector<double> IkSolver::target_errors(const double* desired, const Eigen::VectorXd& q) const {
  const std::vector<double> got = measure(q);
  std::vector<double> errors;
  errors.reserve(targets_.size());
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const IkTarget& t = targets_[i];
    Eigen::Vector3d g(got[3 * i], got[3 * i + 1], got[3 * i + 2]);
    Eigen::Vector3d w(desired[3 * i], desired[3 * i + 1], desired[3 * i + 2]);
    if (t.kind == IkTargetKind::kPosition) {
      if (t.horizontal_only) g.z() = w.z();
      errors.push_back(1000.0 * (g - w).norm());
    } else {
      const double c = std::clamp(g.dot(w) / std::max(w.norm(), 1e-12), -1.0, 1.0);
      errors.push_back(std::acos(c) * 180.0 / std::numbers::pi);
    }
  }
  return errors;
}

}  // namespace jl2p
