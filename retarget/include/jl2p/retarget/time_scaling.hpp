// Path-preserving time scaling: when a human motion asks more velocity or acceleration than a
// robot has, the robot follows the same path slower where it must, instead of lagging behind
// (and letting the IK make up for the lag with other joints).
//
// In the spirit of TOPP-RA (Pham & Pham, 2018): the path q(s) is the Catmull-Rom spline through
// the motion's frames s = 0, 1, ..., N-1 (in configuration space: the IK solution under position
// limits only; the same interpolation resample_targets() then applies to the targets), gridded
// at kTimeScalingSubsteps points per frame with its exact derivatives q'(s), q''(s). The
// unknowns are x = s-dot^2 (frames^2 / s^2) at each grid point and u = s-ddot on the step to the
// next, x' = x + 2 u ds. Per joint j the constraints are
//   velocity      |q'_j| sqrt(x) <= v_j
//   acceleration  |q'_j u + q''_j x| <= a_j
//   the human's pace x <= 1 / dt^2 (never faster than the motion)
// with v_j, a_j the joint's limits times `limit_share`. A backward pass computes the largest
// x from which the rest of the path stays feasible at every grid point (each a small convex
// problem in (x, u), solved by bisection on x: x = 0 is always feasible), a forward pass takes
// the largest feasible acceleration from the fastest start. A path within the limits at the
// human's pace keeps its timing exactly.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "jl2p/retarget/ik_trajectory.hpp"
#include "jl2p/trajectory/joint_limits.hpp"

namespace jl2p {

struct TimeScalingOptions {
  double limit_share = 0.9;    // of each velocity and acceleration limit, (0, 1]
  double max_slowdown = 20.0;  // no segment lasts longer than this many times dt
  // Empty, or one per frame of the path: true where the path keeps the human's pace whatever
  // the limits (frames an amplitude fit has already brought within them: the final IK solve
  // holds every limit, so what is left shows as a little lag, never as a slowdown).
  std::vector<bool> keep_pace;
};

inline constexpr int kTimeScalingSubsteps = 4;  // grid points per frame of the path

struct TimeScaling {
  std::vector<double> grid_times;   // s; when each grid point is reached, [0] = 0
  std::vector<double> grid_speeds;  // s-dot at each grid point, frames per second (<= 1 / dt)
  std::vector<double> frame_times;  // s; when each frame of the path is reached
  double duration_s() const { return grid_times.empty() ? 0.0 : grid_times.back(); }
  // The frame index s (fractional) reached at time t: constant s-ddot between grid points.
  double frame_at(double t) const;
};

// The time scaling of `path` (rows = frames dt apart, columns = joints as `limits`): every
// segment lasts at least dt.
TimeScaling time_scale_path(const Eigen::MatrixXd& path, const std::vector<JointLimits>& limits,
                            double dt, const TimeScalingOptions& options = {});

// `targets` (rows = frames of the path) sampled every dt from 0 to the scaling's duration
// (rounded up to whole steps, the timing stretched by less than a step to fit), by
// Catmull-Rom interpolation in the frame index (directions renormalised). kinds: one per
// target (3 columns each).
IkTargetFrames resample_targets(const IkTargetFrames& targets,
                                const std::vector<IkTargetKind>& kinds, const TimeScaling& scaling,
                                double dt);

}  // namespace jl2p
