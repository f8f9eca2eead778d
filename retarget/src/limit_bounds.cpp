#include "jl2p/retarget/limit_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace jl2p {
namespace {

double effective_velocity(const JointLimits& l) {
  return l.velocity * (1.0 - kLimitMargin);
}
double effective_acceleration(const JointLimits& l) {
  return l.acceleration * (1.0 - kLimitMargin);
}

// Largest q in [lo, hi] with q + braking_distance(max(0, (q - position) / dt)) <= limit, for the
// upper limit (mirror the problem for the lower one). The left side grows with q.
double braking_bound(double limit, double position, double lo, double hi, double acceleration,
                     double dt) {
  const auto reach = [&](double q) {
    return q + braking_distance(std::max(0.0, (q - position) / dt), acceleration, dt);
  };
  if (reach(hi) <= limit) return hi;
  if (reach(lo) > limit) return lo;  // only by rounding: never leave the velocity box
  for (int i = 0; i < 60 && hi - lo > 1e-15 * (1.0 + std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (reach(mid) <= limit ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

double braking_distance(double speed, double acceleration, double dt) {
  if (!(speed > 0.0) || std::isinf(acceleration)) return 0.0;
  const double step = acceleration * dt;  // speed lost per step
  const double n = std::floor(speed / step);
  return dt * (n * speed - step * n * (n + 1.0) / 2.0);
}

StepBounds step_bounds(const JointLimits& limits, double position, double velocity, double dt) {
  const double vmax = effective_velocity(limits);
  const double amax = effective_acceleration(limits);
  // Velocity box around the current position, acceleration box around the prediction.
  double lo = position - vmax * dt;
  double hi = position + vmax * dt;
  if (std::isfinite(amax)) {
    const double predicted = position + velocity * dt;
    lo = std::max(lo, predicted - amax * dt * dt);
    hi = std::min(hi, predicted + amax * dt * dt);
  }
  lo = std::max(lo, limits.lower);
  hi = std::min(hi, limits.upper);
  if (lo > hi) {
    // Reached only by rounding at the edge of feasibility: full braking is always allowed.
    const double brake = braking_step(limits, position, velocity, dt);
    return {brake, brake};
  }
  // Keep the ability to stop before the position limits.
  if (std::isfinite(limits.upper) && std::isfinite(amax)) {
    hi = braking_bound(limits.upper, position, lo, hi, amax, dt);
  }
  if (std::isfinite(limits.lower) && std::isfinite(amax)) {
    lo = -braking_bound(-limits.lower, -position, -hi, -lo, amax, dt);
  }
  return {lo, std::max(lo, hi)};
}

double braking_step(const JointLimits& limits, double position, double velocity, double dt) {
  const double amax = effective_acceleration(limits);
  const double speed = std::max(0.0, std::abs(velocity) - amax * dt);
  const double next = position + std::copysign(speed, velocity) * dt;
  return limits.clamp(next);
}

}  // namespace jl2p
