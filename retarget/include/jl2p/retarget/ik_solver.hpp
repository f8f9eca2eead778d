// Inverse kinematics of one frame: a small Ceres problem (one cost function over the whole
// configuration with its analytic Jacobian, checked against Ceres autodiff in the tests;
// dense normal equations), warm-started from the previous frame, with box bounds on every
// joint (see limit_bounds.hpp) solved by an active-set method around Ceres (joints pressing
// against a bound are held there, the KKT conditions decide), and three regularisers per joint:
//   smoothness: the deviation from the constant-velocity prediction q_{k-1} + dt * v_{k-1}
//               (penalises acceleration: no jitter between frames);
//   damping:    the velocity (q - q_{k-1}) / dt (as damped differential IK does: a joint moves
//               only as far as a target needs; 1 rad/s at weight 1 weighs like 1 cm), raised
//               near a singularity of the joint's chain (see update_singular_damping);
//   posture:    the deviation from the rest pose, weighted per joint (keeps redundant joints
//               such as a torso yaw where they are unless a target turns them).
//
// Targets live in the robot's world frame (metres; z up, x forward):
//   position  p(frame) - p(anchor) = desired  (anchor -1: the world origin); optionally x, y only
//   direction (p(frame) - p(anchor)) / |...| = desired (a unit vector)
// Residual scales: 1 cm of position error and 0.1 (about 5.7 deg) of direction error weigh as
// much as one unit of weight; the regularisers weigh per radian (or metre).
//
// An IkSolver holds one Ceres problem and its scratch space: use one per thread; the
// RobotModel it reads is shared.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "jl2p/retarget/robot_model.hpp"
#include "jl2p/trajectory/limit_bounds.hpp"

namespace jl2p {

enum class IkTargetKind { kPosition, kDirection };

struct IkTarget {
  IkTargetKind kind = IkTargetKind::kPosition;
  int frame = -1;                // RobotModel frame index
  int anchor = -1;               // frame index; -1: world origin (positions only)
  bool horizontal_only = false;  // positions: constrain world x and y only
  double weight = 1.0;
  std::string label;  // for reports, e.g. "r_hand <- RW"
};

struct IkOptions {
  double smoothness_weight = 0.1;
  double damping_weight = 0.1;          // per rad/s (see set_time_step)
  double singular_damping = 2.0;        // extra damping at zero leverage (see kFullLeverage)
  double rest_weight = 0.01;            // the posture weight of every joint not in posture_weights
  std::vector<double> posture_weights;  // empty, or one per configuration value
  int max_iterations = 10;
};

// Leverage (residual units per radian or metre) from which a joint gets no singularity damping:
// a weight-1 hand target moved 5 cm per radian.
inline constexpr double kFullLeverage = 5.0;

inline constexpr double kIkPositionScaleM = 0.01;
inline constexpr double kIkDirectionScale = 0.1;

// Jacobian of the residuals: rows = residuals, columns = configuration values.
using IkJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class IkSolver {
 public:
  // InputError if the model has no movable joint; std::invalid_argument for a target that
  // names a bad frame.
  IkSolver(const RobotModel& model, std::vector<IkTarget> targets, IkOptions options = {});
  ~IkSolver();
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;

  const RobotModel& model() const { return model_; }
  const std::vector<IkTarget>& targets() const { return targets_; }
  // Values per frame: 3 per target (x, y, z; the z of a horizontal-only target is ignored).
  int desired_size() const { return 3 * static_cast<int>(targets_.size()); }

  // Solves one frame. `q` is the warm start on entry (clamped into `bounds`) and the solution
  // on exit, always inside `bounds`. `prediction` is the constant-velocity prediction the
  // smoothness regulariser pulls towards.
  // `previous` is the last frame's solution the damping pulls towards (empty: no damping, for
  // a frame with no frame before it).
  void solve(const double* desired, const Eigen::VectorXd& prediction,
             const Eigen::VectorXd& previous, const std::vector<StepBounds>& bounds,
             Eigen::VectorXd& q);

  // Seconds between frames, which the damping divides the change from `previous` by (default 1).
  void set_time_step(double seconds);

  // Joints that pressed against a bound stay held there at the start of the next solve()
  // (a joint at its limit stays there a while); this forgets them, so that a new trajectory
  // does not depend on what the solver solved before.
  void forget_held_joints();

  // Ceres iterations of the last solve() (a measure of how hard the frame was).
  int last_iterations() const { return last_iterations_; }

  // Error of each target at q: millimetres for positions, degrees for directions.
  std::vector<double> target_errors(const double* desired, const Eigen::VectorXd& q) const;
  // The residuals the solver minimises at q and their Jacobian (for tests and diagnostics):
  // per target its 3 (2 for horizontal-only) scaled errors in target order, then per joint
  // the smoothness, the damping and the posture residual.
  void evaluate(const double* desired, const Eigen::VectorXd& prediction,
                const Eigen::VectorXd& previous, const Eigen::VectorXd& q,
                Eigen::VectorXd& residuals, IkJacobian& jacobian);

  // What the targets measure at q (the `desired` that q would satisfy exactly).
  std::vector<double> measure(const Eigen::VectorXd& q) const;

 private:
  struct Problem;
  void update_singular_damping(const double* desired, const Eigen::VectorXd& prediction,
                               const Eigen::VectorXd& previous, const Eigen::VectorXd& q);
  const RobotModel& model_;
  std::vector<IkTarget> targets_;
  IkOptions options_;
  std::unique_ptr<Problem> problem_;
  int last_iterations_ = 0;
};

}  // namespace jl2p
