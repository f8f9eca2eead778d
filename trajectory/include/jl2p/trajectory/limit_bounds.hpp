// Per-step position bounds that keep a joint within its position, velocity and acceleration
// limits by construction, at a fixed time step dt.
//
// A trajectory sampled every dt seconds is within limits when, for every step k,
//   lower <= q_k <= upper,
//   |q_k - q_{k-1}| / dt <= velocity,
//   |(q_k - q_{k-1}) / dt - (q_{k-1} - q_{k-2}) / dt| / dt <= acceleration.
// Choosing q_k inside step_bounds() keeps all three AND keeps the joint able to stop before
// its position limit (braking at the acceleration limit), so the next step's bounds are never
// empty: full braking is always inside them. This is what removes velocity spikes when a
// per-frame IK jumps to another branch: the solution simply cannot leave the box.
#pragma once

#include "jl2p/trajectory/joint_limits.hpp"

namespace jl2p {

// The velocity and acceleration limits are used shrunk by this relative margin, so that
// rounding in finite differences never shows a sample above the true limit.
inline constexpr double kLimitMargin = 1e-7;
// The room kept to brake before a position limit assumes this much less deceleration than the
// acceleration limit allows, so that rounding, which adds up over a long braking at high control
// rates, never leaves a state that cannot stop in time (the bounds have slack to brake harder).
inline constexpr double kBrakingMargin = 1e-6;

struct StepBounds {
  double lower = 0.0;
  double upper = 0.0;
  double clamp(double q) const { return q < lower ? lower : (q > upper ? upper : q); }
};

// Distance a joint moving at `speed` (>= 0) still travels when it brakes at `acceleration`
// every step of dt until it stands: dt * sum_{i >= 1} max(0, speed - i * acceleration * dt).
double braking_distance(double speed, double acceleration, double dt);

// Positions allowed at the next step, from the current position and velocity (the last
// step's finite difference). Requires a state that could brake before the limits (every
// state reached through these bounds is one, as is standing still within the limits).
StepBounds step_bounds(const JointLimits& limits, double position, double velocity, double dt);

// The next position when braking as hard as the acceleration limit allows (to a stop).
double braking_step(const JointLimits& limits, double position, double velocity, double dt);

// Largest speed (>= 0) at which a joint can move `distance` (>= 0) or less in all: one step at
// that speed, then braking at `acceleration` every step of dt until it stands. distance / dt
// where the acceleration is infinite.
double approach_speed(double distance, double acceleration, double dt);

// The next position of a joint at `position` moving at `velocity` that follows a target now at
// `target`, moving at `target_velocity`: the target itself when step_bounds() allows it, else
// the nearest position in step_bounds() towards it, closing the gap no faster than it can
// still brake to the target's speed on arrival (no overshoot of a target standing still).
// The returned position is within step_bounds() by construction.
double track_step(const JointLimits& limits, double position, double velocity, double target,
                  double target_velocity, double dt);

}  // namespace jl2p
