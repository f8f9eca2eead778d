#include "jl2p/trajectory/resample.hpp"

#include <algorithm>
#include <cmath>

#include "jl2p/util/error.hpp"

namespace jl2p {

JointTrajectory resample_within_limits(const JointTrajectory& knots, double rate_hz) {
  knots.validate("trajectory");
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw InputError("rate_hz", "must be a positive number of samples per second");
  }
  const int n = knots.step_count();
  JointTrajectory out;
  out.joint_names = knots.joint_names;
  out.joint_kinds = knots.joint_kinds;
  out.limits = knots.limits;
  const Eigen::Index joints = knots.joint_count();
  if (n == 1) {
    out.times_s = {0.0};
    out.positions = knots.positions;
    out.velocities = Eigen::MatrixXd::Zero(1, joints);
    out.accelerations = Eigen::MatrixXd::Zero(1, joints);
    return out;
  }
  const double dt = knots.times_s[1] - knots.times_s[0];
  for (int k = 1; k < n; ++k) {
    const double step =
        knots.times_s[static_cast<std::size_t>(k)] - knots.times_s[static_cast<std::size_t>(k - 1)];
    if (std::abs(step - dt) > 1e-9 * dt) {
      throw InputError("trajectory", "steps are not evenly spaced (step " + std::to_string(k) +
                                         "), cannot resample");
    }
  }
  // The padding below is exact only for a trajectory standing still at both ends.
  for (Eigen::Index j = 0; j < joints && !knots.limits.empty(); ++j) {
    const double a = knots.limits[static_cast<std::size_t>(j)].acceleration * dt * dt;
    const double first = std::abs(knots.positions(1, j) - knots.positions(0, j));
    const double last = std::abs(knots.positions(n - 1, j) - knots.positions(n - 2, j));
    if (first > a * (1 + 1e-9) || last > a * (1 + 1e-9)) {
      throw InputError("trajectory", "joint '" + knots.joint_names[static_cast<std::size_t>(j)] +
                                         "' does not start and end standing still, cannot resample "
                                         "within its acceleration limit");
    }
  }
  // Control points P_{-1} = P_0, P_0..P_{n-1}, P_n = P_{n-1}; the segment between the midpoints
  // of (P_{i-1}, P_i) and (P_i, P_{i+1}) covers times [i, i + 1] * dt, i = 0..n-1, the
  // curve starting at P_0 (time 0) and ending at P_{n-1} (time n * dt).
  const auto point = [&](int i) { return knots.positions.row(std::clamp(i, 0, n - 1)); };
  const double duration = n * dt;
  const int samples = static_cast<int>(std::floor(duration * rate_hz + 1e-9)) + 1;
  out.positions.resize(samples, joints);
  out.velocities.resize(samples, joints);
  out.accelerations.resize(samples, joints);
  for (int s = 0; s < samples; ++s) {
    const double t = std::min(s / rate_hz, duration);
    out.times_s.push_back(s / rate_hz);
    int i = std::min(static_cast<int>(std::floor(t / dt)), n - 1);
    const double u = t / dt - i;  // in [0, 1]
    const auto a = point(i - 1), b = point(i), c = point(i + 1);
    // Uniform quadratic B-spline basis on (a, b, c).
    out.positions.row(s) = 0.5 * (1 - u) * (1 - u) * a + (0.5 + u * (1 - u)) * b + 0.5 * u * u * c;
    out.velocities.row(s) = ((1 - u) * (b - a) + u * (c - b)) / dt;
    out.accelerations.row(s) = (a - 2 * b + c) / (dt * dt);
    // A convex combination of positions within limits is within them; clamp the rounding.
    for (Eigen::Index j = 0; j < joints && !knots.limits.empty(); ++j) {
      out.positions(s, j) = knots.limits[static_cast<std::size_t>(j)].clamp(out.positions(s, j));
    }
  }
  return out;
}

}  // namespace jl2p
