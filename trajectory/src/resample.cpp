#include "jl2p/trajectory/resample.hpp"

#include <algorithm>
#include <cmath>

#include "jl2p/util/error.hpp"
#include "jl2p/util/stop_signal.hpp"

namespace jl2p {

namespace {

// Resampling needs evenly spaced knots: every step within 1e-9 of the first, `dt` (s).
void check_even_steps(const JointTrajectory& knots, double dt) {
  const int n = knots.step_count();
  for (int k = 1; k < n; ++k) {
    const double step =
        knots.times_s[static_cast<std::size_t>(k)] - knots.times_s[static_cast<std::size_t>(k - 1)];
    if (std::abs(step - dt) > 1e-9 * dt) {
      throw InputError("trajectory", "steps are not evenly spaced (step " + std::to_string(k) +
                                         "), cannot resample");
    }
  }
}

// The padding of the spline is exact only for a trajectory standing still at both ends: its
// first and last steps within what the acceleration limit allows in one step of `dt` (s).
void check_still_at_ends(const JointTrajectory& knots, double dt) {
  const int n = knots.step_count();
  const Eigen::Index joints = knots.joint_count();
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
}

// The uniform B-spline over the padded knots: control point i is knot clamp(i - pad, 0, n - 1).
struct PaddedSpline {
  const Eigen::MatrixXd& knots;  // positions, knots x joints
  int n;                         // knot count
  int pad;                       // 2 for cubic, 1 for quadratic
  bool cubic;
  double dt;  // s, a segment's duration
  auto point(int i) const { return knots.row(std::clamp(i - pad, 0, n - 1)); }
};

// Row `s` of out's positions, velocities and accelerations: segment `i` at u in [0, 1].
void evaluate_sample(const PaddedSpline& spline, int i, double u, int s, JointTrajectory& out) {
  const double dt = spline.dt;
  const double v = 1 - u;
  const auto a = spline.point(i), b = spline.point(i + 1), c = spline.point(i + 2);
  if (spline.cubic) {
    // Uniform cubic B-spline basis on (a, b, c, d); its derivative is the quadratic B-spline
    // of the control points' differences, its second derivative the linear one of their
    // second differences.
    const auto d = spline.point(i + 3);
    out.positions.row(s) = (v * v * v * a + (3 * u * u * u - 6 * u * u + 4) * b +
                            (-3 * u * u * u + 3 * u * u + 3 * u + 1) * c + u * u * u * d) /
                           6.0;
    out.velocities.row(s) =
        (0.5 * v * v * (b - a) + (0.5 + u * v) * (c - b) + 0.5 * u * u * (d - c)) / dt;
    out.accelerations.row(s) = (v * (a - 2 * b + c) + u * (b - 2 * c + d)) / (dt * dt);
  } else {
    out.positions.row(s) = 0.5 * v * v * a + (0.5 + u * v) * b + 0.5 * u * u * c;
    out.velocities.row(s) = (v * (b - a) + u * (c - b)) / dt;
    out.accelerations.row(s) = (a - 2 * b + c) / (dt * dt);
  }
}

}  // namespace

JointTrajectory resample_within_limits(const JointTrajectory& knots, double rate_hz,
                                       SplineDegree degree) {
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
  check_even_steps(knots, dt);
  check_still_at_ends(knots, dt);
  // Cubic: control points P_0 three times, P_1..P_{n-2}, P_{n-1} three times (n + 4 in all),
  // n + 1 uniform segments of dt each; segment i (times [i, i + 1] * dt) blends control points
  // i..i+3. Quadratic: P_0 twice, ..., P_{n-1} twice, n segments blending i..i+2. Either curve
  // starts at P_0 at rest (time 0) and ends at P_{n-1} at rest.
  const bool cubic = degree == SplineDegree::kCubic;
  const PaddedSpline spline{knots.positions, n, cubic ? 2 : 1, cubic, dt};
  const int segments = cubic ? n + 1 : n;
  const double duration = segments * dt;
  // Enough samples to reach the curve's end: a last one past it holds the end (at rest there,
  // so the curve held constant beyond it is still within every limit).
  const int samples = static_cast<int>(std::ceil(duration * rate_hz - 1e-9)) + 1;
  out.positions.resize(samples, joints);
  out.velocities.resize(samples, joints);
  out.accelerations.resize(samples, joints);
  for (int s = 0; s < samples; ++s) {
    if (s % 4096 == 0) stop_point("resampling the trajectory");
    const double t = std::min(s / rate_hz, duration);
    out.times_s.push_back(s / rate_hz);
    const int i = std::min(static_cast<int>(std::floor(t / dt)), segments - 1);
    const double u = t / dt - i;  // in [0, 1]
    evaluate_sample(spline, i, u, s, out);
    // A convex combination of positions within limits is within them; clamp the rounding.
    for (Eigen::Index j = 0; j < joints && !knots.limits.empty(); ++j) {
      out.positions(s, j) = knots.limits[static_cast<std::size_t>(j)].clamp(out.positions(s, j));
    }
  }
  return out;
}

double resample_delay_knots(SplineDegree degree) {
  return degree == SplineDegree::kCubic ? 1.0 : 0.5;
}

}  // namespace jl2p
