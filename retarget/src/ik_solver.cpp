#include "jl2p/retarget/ik_solver.hpp"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <utility>

#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

// What the cost functor reads; owned by the solver, updated before each frame's solve.
struct FrameCostData {
  const RobotModel* model = nullptr;
  const std::vector<IkTarget>* targets = nullptr;
  const double* desired = nullptr;  // 3 per target
  Eigen::VectorXd prediction;
  Eigen::VectorXd rest;
  double smoothness_weight = 0.0;
  double rest_weight = 0.0;
  int residual_count = 0;
};

int residual_count(const std::vector<IkTarget>& targets, int parameters) {
  int n = 2 * parameters;
  for (const IkTarget& t : targets) n += t.horizontal_only ? 2 : 3;
  return n;
}

// Residuals of one frame over the whole configuration of D joints: one FK per evaluation.
template <int D>
class FrameCost {
 public:
  explicit FrameCost(const FrameCostData* data)
      : data_(data), doubles_(*data->model), jets_(*data->model) {}

  template <typename T>
  bool operator()(const T* q, T* residuals) const {
    KinematicsWorkspace<T>& ws = workspace<T>();
    const RobotModel& model = *data_->model;
    forward_kinematics(model, q, ws);
    int r = 0;
    const double* desired = data_->desired;
    for (const IkTarget& target : *data_->targets) {
      Eigen::Matrix<T, 3, 1> v = frame_position(model, ws, target.frame);
      if (target.anchor >= 0) v -= frame_position(model, ws, target.anchor);
      if (target.kind == IkTargetKind::kDirection) {
        using std::sqrt;
        v /= sqrt(v.squaredNorm() + T(1e-18));
      }
      const double scale =
          target.weight /
          (target.kind == IkTargetKind::kPosition ? kIkPositionScaleM : kIkDirectionScale);
      const int axes = target.horizontal_only ? 2 : 3;
      for (int a = 0; a < axes; ++a) residuals[r++] = scale * (v[a] - desired[a]);
      desired += 3;
    }
    for (int j = 0; j < D; ++j) {
      residuals[r++] = data_->smoothness_weight * (q[j] - data_->prediction[j]);
      residuals[r++] = data_->rest_weight * (q[j] - data_->rest[j]);
    }
    return true;
  }

 private:
  template <typename T>
  KinematicsWorkspace<T>& workspace() const {
    if constexpr (std::is_same_v<T, double>) {
      return doubles_;
    } else {
      return jets_;
    }
  }

  const FrameCostData* data_;
  mutable KinematicsWorkspace<double> doubles_;
  mutable KinematicsWorkspace<ceres::Jet<double, D>> jets_;
};

using CostFactory = ceres::CostFunction* (*)(const FrameCostData*);

template <int D>
ceres::CostFunction* make_cost(const FrameCostData* data) {
  return new ceres::AutoDiffCostFunction<FrameCost<D>, ceres::DYNAMIC, D>(new FrameCost<D>(data),
                                                                          data->residual_count);
}

// The functor is compiled for parameter blocks of 4, 8, ..., kMaxIkDof values (each size is a
// separate instantiation of FK over Jets); a configuration is padded up to the next size, the
// padding held at zero by the rest regulariser and unused by the kinematics.
constexpr int kBlockStep = 4;
static_assert(kMaxIkDof % kBlockStep == 0);

constexpr int padded_size(int dof) {
  return (dof + kBlockStep - 1) / kBlockStep * kBlockStep;
}

template <int... I>
constexpr std::array<CostFactory, sizeof...(I)> cost_factories(std::integer_sequence<int, I...>) {
  return {&make_cost<(I + 1) * kBlockStep>...};
}

constexpr auto kCostFactories =
    cost_factories(std::make_integer_sequence<int, kMaxIkDof / kBlockStep>());

}  // namespace

struct IkSolver::Problem {
  FrameCostData data;
  Eigen::VectorXd x;  // the parameter block Ceres works on
  ceres::Problem problem;
  ceres::Solver::Options options;
};

IkSolver::IkSolver(const RobotModel& model, std::vector<IkTarget> targets, IkOptions options)
    : model_(model), targets_(std::move(targets)), options_(options) {
  const int dof = model_.dof_count();
  if (dof < 1 || dof > kMaxIkDof) {
    throw InputError(model_.source(), "IK supports 1 to " + std::to_string(kMaxIkDof) +
                                          " joints (with the moving base), robot has " +
                                          std::to_string(dof));
  }
  const int frame_count = static_cast<int>(model_.frames().size());
  for (const IkTarget& t : targets_) {
    if (t.frame < 0 || t.frame >= frame_count || t.anchor < -1 || t.anchor >= frame_count ||
        (t.kind == IkTargetKind::kDirection && (t.anchor < 0 || t.anchor == t.frame))) {
      throw std::invalid_argument("IkSolver: target '" + t.label + "' has bad frame indices");
    }
  }
  problem_ = std::make_unique<Problem>();
  FrameCostData& d = problem_->data;
  d.model = &model_;
  d.targets = &targets_;
  const int size = padded_size(dof);
  d.prediction = Eigen::VectorXd::Zero(size);
  d.rest = Eigen::VectorXd::Zero(size);
  d.rest.head(dof) = model_.rest_pose();
  d.smoothness_weight = options_.smoothness_weight;
  d.rest_weight = options_.rest_weight;
  d.residual_count = residual_count(targets_, size);
  problem_->x = d.rest;
  problem_->problem.AddResidualBlock(
      kCostFactories[static_cast<std::size_t>(size / kBlockStep - 1)](&d), nullptr,
      problem_->x.data());
  for (int j = dof; j < size; ++j) {
    problem_->problem.SetParameterLowerBound(problem_->x.data(), j, -1.0);
    problem_->problem.SetParameterUpperBound(problem_->x.data(), j, 1.0);
  }
  ceres::Solver::Options& o = problem_->options;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = options_.max_iterations;
  o.function_tolerance = 1e-4;
  o.gradient_tolerance = 1e-10;
  o.parameter_tolerance = 1e-8;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
}

IkSolver::~IkSolver() = default;

void IkSolver::solve(const double* desired, const Eigen::VectorXd& prediction,
                     const std::vector<StepBounds>& bounds, Eigen::VectorXd& q) {
  Problem& p = *problem_;
  p.data.desired = desired;
  p.data.prediction.head(prediction.size()) = prediction;
  const int dof = model_.dof_count();
  for (int j = 0; j < dof; ++j) {
    const StepBounds& b = bounds[static_cast<std::size_t>(j)];
    // Ceres wants lower < upper; a box pinned to one value is solved as a hair-wide one and
    // clamped below.
    const double upper = std::max(b.upper, b.lower + 1e-12);
    p.problem.SetParameterLowerBound(p.x.data(), j, b.lower);
    p.problem.SetParameterUpperBound(p.x.data(), j, upper);
    p.x[j] = b.clamp(q[j]);
  }
  ceres::Solver::Summary summary;
  ceres::Solve(p.options, &p.problem, &summary);
  last_iterations_ = static_cast<int>(summary.iterations.size());
  for (int j = 0; j < dof; ++j) {
    const double v = std::isfinite(p.x[j]) ? p.x[j] : q[j];
    q[j] = bounds[static_cast<std::size_t>(j)].clamp(v);
  }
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
