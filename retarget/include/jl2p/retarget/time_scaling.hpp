// Path-preserving time scaling: when a human motion asks more velocity or acceleration than a
// robot has, the robot follows the same path slower where it must, instead of lagging behind
// (and letting the IK make up for the lag with other joints).
//
// In the spirit of TOPP-RA (Pham & Pham, 2018): the path q(s) is given at grid points s = 0, 1,
// ..., N-1 (the motion's frames, in configuration space: the IK solution under position limits
// only); its derivatives q'(s), q''(s) are finite differences over the grid. The unknowns are
// x_i = s-dot^2 (frames^2 / s^2) at each grid point and u_i = s-ddot on the segment to the next,
// with x_{i+1} = x_i + 2 u_i. Per joint j the constraints are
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
#include "jl2p/retarget/joint_limits.hpp"

namespace jl2p {

struct TimeScalingOptions {
  double limit_share = 0.9;    // of each velocity and acceleration limit, (0, 1]
  double max_slowdown = 20.0;  // no segment lasts longer than this many times dt
};

struct TimeScaling {
  std::vector<double> frame_times;  // s; when each frame of the path is reached, [0] = 0
  std::vector<double> speeds;       // s-dot at each frame, frames per second (<= 1 / dt)
  double duration_s() const { return frame_times.empty() ? 0.0 : frame_times.back(); }
  // The frame index s (fractional) reached at time t: constant s-ddot within each segment.
  double frame_at(double t) const;
};

// The time scaling of `path` (rows = frames dt apart, columns = joints as `limits`): every
// segment lasts at least dt.
TimeScaling time_scale_path(const Eigen::MatrixXd& path, const std::vector<JointLimits>& limits,
                            double dt, const TimeScalingOptions& options = {});

// `targets` (rows = frames of the path) sampled every dt from 0 to the scaling's duration, by
// Catmull-Rom interpolation in the frame index (directions renormalised). kinds: one per
// target (3 columns each).
IkTargetFrames resample_targets(const IkTargetFrames& targets,
                                const std::vector<IkTargetKind>& kinds, const TimeScaling& scaling,
                                double dt);

}  // namespace jl2p
