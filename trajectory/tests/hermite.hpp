// How a controller draws a trajectory between two of its points: the quintic through both
// points' position, velocity and acceleration (what joint_trajectory_controller does when the
// points carry accelerations) or the cubic through position and velocity. For tests and benches.
#pragma once

#include <Eigen/Core>

namespace jl2p::testing {

// (position, velocity, acceleration) at u in [0, 1] of the quintic over an interval of length h
// with the given (p, v, a) at its ends.
inline Eigen::Vector3d quintic_hermite(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                       double h, double u) {
  const double p0 = from[0], v0 = from[1], a0 = from[2];
  const double p1 = to[0], v1 = to[1], a1 = to[2];
  const double dp = p1 - p0, h2 = h * h;
  // p(x) = p0 + v0 x + a0 x^2 / 2 + c3 x^3 + c4 x^4 + c5 x^5, x = u h.
  const double c3 = (20 * dp - (8 * v1 + 12 * v0) * h - (3 * a0 - a1) * h2) / (2 * h2 * h);
  const double c4 = (-30 * dp + (14 * v1 + 16 * v0) * h + (3 * a0 - 2 * a1) * h2) / (2 * h2 * h2);
  const double c5 = (12 * dp - 6 * (v1 + v0) * h - (a0 - a1) * h2) / (2 * h2 * h2 * h);
  const double x = u * h;
  return {p0 + x * (v0 + x * (a0 / 2 + x * (c3 + x * (c4 + x * c5)))),
          v0 + x * (a0 + x * (3 * c3 + x * (4 * c4 + x * 5 * c5))),
          a0 + x * (6 * c3 + x * (12 * c4 + x * 20 * c5))};
}

// The same for the cubic through (p, v) at the ends (the accelerations of `from` and `to` are
// not used).
inline Eigen::Vector3d cubic_hermite(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                     double h, double u) {
  const double p0 = from[0], v0 = from[1], p1 = to[0], v1 = to[1];
  const double dp = p1 - p0, h2 = h * h;
  const double c2 = (3 * dp - (2 * v0 + v1) * h) / h2;
  const double c3 = (-2 * dp + (v0 + v1) * h) / (h2 * h);
  const double x = u * h;
  return {p0 + x * (v0 + x * (c2 + x * c3)), v0 + x * (2 * c2 + x * 3 * c3), 2 * c2 + x * 6 * c3};
}

}  // namespace jl2p::testing
