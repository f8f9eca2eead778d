// Resampling a trajectory to a controller's rate without leaving its limits.
//
// The input's steps (knots, dt apart, standing still at both ends) become the control points
// of a uniform quadratic B-spline; the output samples that curve at the new rate. The curve
//   - stays in the convex hull of neighbouring knots: within the position limits;
//   - has a velocity that interpolates linearly between the knots' finite-difference
//     velocities: within the velocity limits;
//   - has a piecewise-constant acceleration equal to the knots' second differences: within
//     the acceleration limits;
// so every sample and every finite difference between samples is within limits too (they are
// averages of the curve's velocity and acceleration). The price: the curve passes within
// acceleration * dt^2 / 8 of each knot rather than through it, half a knot period later
// (the output lasts one knot period longer: it starts at the first knot and ends on the last,
// both standing still).
#pragma once

#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p {

// `knots` must have uniformly spaced times (InputError otherwise). The output keeps names,
// kinds and limits, and carries the curve's exact velocities and accelerations.
JointTrajectory resample_within_limits(const JointTrajectory& knots, double rate_hz);

}  // namespace jl2p
