// A whole trajectory from per-frame IK targets, within the robot's limits by construction.
//
// Steps are dt apart. The trajectory
//   1. starts at the start pose (the rest pose unless given) standing still,
//   2. ramps to the IK solution of the first frame along a synchronised trapezoidal-velocity
//      profile that respects every joint's velocity and acceleration limit,
//   3. follows the frames: frame k is solved warm-started from frame k-1 inside
//      step_bounds() of every joint, so no step can exceed a limit, whatever the targets do
//      (teleports, unreachable points, branch flips: the robot lags, it never jumps),
//   4. brakes to a stop at the acceleration limits after the last frame.
// Velocities and accelerations are the backward finite differences of the positions.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "jl2p/retarget/ik_solver.hpp"
#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p {

// Frames x (3 per target) desired values, see IkSolver.
using IkTargetFrames = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct IkTrajectoryOptions {
  Eigen::VectorXd start_pose;  // empty: the model's rest pose; must be within position limits
  double unreachable_position_mm = 30.0;  // a frame with a larger error is reported unreachable
  double unreachable_direction_deg = 15.0;
  // Called after each solved frame with (frames done, frames in all), e.g. for a progress bar;
  // it may throw to stop the solve (a Ctrl-C), which then returns nothing.
  std::function<void(std::size_t, std::size_t)> on_frame;
};

struct IkFrameReport {
  int step = 0;                       // row of the trajectory this frame became
  std::vector<double> target_errors;  // per target: mm (positions) or deg (directions)
  double max_position_error_mm = 0.0;
  double max_direction_error_deg = 0.0;
  bool unreachable = false;
};

struct IkTrajectoryResult {
  JointTrajectory trajectory;  // all joints of the model (incl. a moving base), kinds, limits
  int ramp_steps = 0;          // steps 0..ramp_steps-1 are the ramp from the start pose
  int braking_steps = 0;       // the last braking_steps rows bring the robot to rest
  std::vector<IkFrameReport> frames;  // one per input frame
  std::vector<int> unreachable_frames;
  double mean_iterations = 0.0;  // Ceres iterations per frame
};

IkTrajectoryResult solve_ik_trajectory(IkSolver& solver, const IkTargetFrames& targets, double dt,
                                       const IkTrajectoryOptions& options = {});

// The IK solution of every frame under position limits only (the geometric path a time
// scaling then times, see time_scaling.hpp): frame 0 refined from the start pose (the rest
// pose if empty), each next frame warm-started from the last. Rows = frames, dt apart.
// `on_frame` as IkTrajectoryOptions::on_frame.
Eigen::MatrixXd solve_ik_path(IkSolver& solver, const IkTargetFrames& targets, double dt,
                              const Eigen::VectorXd& start_pose = {},
                              const std::function<void(std::size_t, std::size_t)>& on_frame = {});

// Backward finite differences of positions (rows = steps, dt apart): velocity and
// acceleration of step 0 are zero (the robot starts standing still).
void finite_difference_derivatives(JointTrajectory& trajectory, double dt);

}  // namespace jl2p
