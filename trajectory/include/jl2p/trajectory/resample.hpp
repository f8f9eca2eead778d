// Resampling a trajectory to a controller's rate without leaving its limits.
//
// The input's steps (knots, dt apart, standing still at both ends) become the control points
// of a uniform cubic B-spline; the output samples that curve at the new rate. The curve
//   - stays in the convex hull of four neighbouring knots: within the position limits;
//   - has a velocity that is a quadratic B-spline of the knots' finite-difference velocities:
//     within the velocity limits;
//   - has an acceleration that interpolates linearly between the knots' second differences:
//     within the acceleration limits, and continuous (the curve is C2);
// so every sample and every finite difference between samples is within limits too (they are
// averages of the curve's velocity and acceleration), and so is a cubic or quintic that a
// controller draws through the samples' (position, velocity[, acceleration]) wherever two
// samples lie on one segment of the curve (the samples' period divides dt), since it then
// redraws that cubic segment exactly. The price: the curve passes within
// acceleration * dt^2 / 6 of each knot rather than through it, one knot period later (the
// output lasts two knot periods longer, rounded up to whole samples: it starts at the first
// knot and ends on the last, both standing still).
#pragma once

#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p {

//
// kQuadratic, the resampler before the cubic one (kept for comparisons, bench/
// interpolation_limits.cpp), is the same construction one degree lower: within the limits too,
// closer to the knots (acceleration * dt^2 / 8, half a knot period late, one knot period longer)
// but only C1: its acceleration is constant between knots and jumps at each, so a controller's
// quintic through its samples overshoots the acceleration limit.
enum class SplineDegree { kQuadratic = 2, kCubic = 3 };

// `knots` must have uniformly spaced times (InputError otherwise). The output keeps names,
// kinds and limits, and carries the curve's exact velocities and accelerations.
JointTrajectory resample_within_limits(const JointTrajectory& knots, double rate_hz,
                                       SplineDegree degree = SplineDegree::kCubic);

// How many knot periods the resampled curve runs behind its knots: it passes near knot k at time
// (k + delay) * dt (1 for kCubic, 1/2 for kQuadratic).
double resample_delay_knots(SplineDegree degree = SplineDegree::kCubic);

}  // namespace jl2p
