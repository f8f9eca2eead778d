#include "jl2p/trajectory/limit_bounds.hpp"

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
double braking_acceleration(const JointLimits& l) {
  return l.acceleration * (1.0 - kBrakingMargin);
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
  const double abrake = braking_acceleration(limits);
  if (std::isfinite(limits.upper) && std::isfinite(abrake)) {
    hi = braking_bound(limits.upper, position, lo, hi, abrake, dt);
  }
  if (std::isfinite(limits.lower) && std::isfinite(abrake)) {
    lo = -braking_bound(-limits.lower, -position, -hi, -lo, abrake, dt);
  }
  return {lo, std::max(lo, hi)};
}

double braking_step(const JointLimits& limits, double position, double velocity, double dt) {
  const double amax = effective_acceleration(limits);
  const double speed = std::max(0.0, std::abs(velocity) - amax * dt);
  const double next = position + std::copysign(speed, velocity) * dt;
  return limits.clamp(next);
}

double approach_speed(double distance, double acceleration, double dt) {
  if (!(distance > 0.0)) return 0.0;
  if (std::isinf(acceleration)) return distance / dt;
  // At a speed v in ((n - 1) a dt, n a dt] the joint moves n steps: dt (n v - a dt n (n - 1) / 2)
  // in all, which is a dt^2 n (n + 1) / 2 at v = n a dt. Take the first n whose full-speed
  // distance reaches `distance`, then solve its linear piece for v.
  const double step = acceleration * dt;
  const double n =
      std::max(1.0, std::ceil(0.5 * (std::sqrt(1.0 + 8.0 * distance / (step * dt)) - 1.0)));
  return (distance / dt + step * n * (n - 1.0) / 2.0) / n;
}

double track_step(const JointLimits& limits, double position, double velocity, double target,
                  double target_velocity, double dt) {
  const StepBounds bounds = step_bounds(limits, position, velocity, dt);
  // The gap left after this step if the joint moved at the target's speed; close it at most
  // as fast as the joint could still brake relative to the target.
  const double gap = target - position - target_velocity * dt;
  const double acceleration = braking_acceleration(limits);
  if (!(std::abs(gap) > acceleration * dt * dt)) return bounds.clamp(target);  // one step closes it
  const double closing = approach_speed(std::abs(gap), acceleration, dt);
  return bounds.clamp(position + (target_velocity + std::copysign(closing, gap)) * dt);
}

}  // namespace jl2p
