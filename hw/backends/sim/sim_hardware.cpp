#include "sim/sim_hardware.hpp"

#include <algorithm>
#include <cmath>

#include "jl2p/util/error.hpp"

namespace jl2p::hw {
namespace {

// Exact solution of dp/dt = clamp((c - p) / tau, -vmax, vmax) over dt seconds.
double follow(double p, double c, double tau, double vmax, double dt) {
  double error = c - p;
  const double direction = error < 0.0 ? -1.0 : 1.0;
  const double saturated_band = vmax * tau;  // beyond this error the velocity saturates
  if (std::abs(error) > saturated_band) {
    const double saturated_time = (std::abs(error) - saturated_band) / vmax;
    if (dt <= saturated_time) return p + direction * vmax * dt;
    p += direction * vmax * saturated_time;
    dt -= saturated_time;
    error = c - p;
  }
  if (tau <= 0.0) return c;
  return c - error * std::exp(-dt / tau);
}

double velocity_towards(double p, double c, double tau, double vmax) {
  if (tau <= 0.0) return p == c ? 0.0 : std::copysign(vmax, c - p);
  return std::clamp((c - p) / tau, -vmax, vmax);
}

}  // namespace

SimHardware::SimHardware(std::vector<std::string> names, SimConfig config, const Clock& clock)
    : HardwareInterface(std::move(names)),
      config_(std::move(config)),
      clock_(clock),
      rng_(config_.seed) {
  const std::size_t n = joint_count();
  if (config_.joints.size() != n) {
    throw InputError("sim", "got parameters for " + std::to_string(config_.joints.size()) +
                                " joints, expected " + std::to_string(n));
  }
  for (std::size_t j = 0; j < n; ++j) {
    const SimJointParams& p = config_.joints[j];
    const std::string where = "sim: joint '" + joint_names()[j] + "'";
    if (!(p.time_constant_s >= 0.0) || !std::isfinite(p.time_constant_s)) {
      throw InputError(where, "time_constant_s must be a finite number >= 0");
    }
    if (!(p.max_velocity > 0.0) || !std::isfinite(p.max_velocity)) {
      throw InputError(where, "max_velocity must be a finite number > 0");
    }
    if (!std::isfinite(p.initial_position)) {
      throw InputError(where, "initial_position must be a finite number");
    }
  }
  if (!(config_.noise_stddev >= 0.0) || !(config_.latency_s >= 0.0)) {
    throw InputError("sim", "noise_stddev and latency_s must be >= 0");
  }
  const auto check_joint = [&](std::size_t joint, const char* fault) {
    if (joint >= n)
      throw InputError("sim.faults." + std::string(fault), "joint index out of range");
  };
  if (config_.faults.stuck_joint) check_joint(config_.faults.stuck_joint->joint, "stuck_joint");
  if (config_.faults.drifting_joint) {
    check_joint(config_.faults.drifting_joint->joint, "drifting_joint");
  }
  position_.resize(n);
  for (std::size_t j = 0; j < n; ++j) position_[j] = config_.joints[j].initial_position;
  target_ = position_;
  velocity_.assign(n, 0.0);
}

std::optional<HardwareResult> SimHardware::injected_failure(bool is_read) {
  const SimFaults& f = config_.faults;
  if (f.stop_answering_after_cycles && reads_ > *f.stop_answering_after_cycles) {
    return HardwareResult::failure("sim: the bus stopped answering (fault injected after " +
                                   std::to_string(*f.stop_answering_after_cycles) + " cycles)");
  }
  if (f.transient_failure && reads_ > f.transient_failure->after_cycles &&
      transient_failures_ < f.transient_failure->count) {
    ++transient_failures_;
    return HardwareResult::failure(std::string("sim: ") + (is_read ? "read" : "write") +
                                   " timed out (transient fault " +
                                   std::to_string(transient_failures_) + " of " +
                                   std::to_string(f.transient_failure->count) + ")");
  }
  return std::nullopt;
}

HardwareResult SimHardware::on_configure() {
  last_update_s_ = clock_.now_s();
  return HardwareResult::success();
}

HardwareResult SimHardware::on_activate() {
  advance_to(clock_.now_s());
  target_ = position_;  // torque on holds the present position
  pending_.clear();
  torque_on_ = true;
  return HardwareResult::success();
}

HardwareResult SimHardware::on_read(JointState& state) {
  ++reads_;
  if (auto failure = injected_failure(true)) return *failure;
  advance_to(clock_.now_s());
  std::normal_distribution<double> noise(0.0, config_.noise_stddev);
  const SimFaults& f = config_.faults;
  for (std::size_t j = 0; j < joint_count(); ++j) {
    double measured = position_[j];
    if (f.drifting_joint && f.drifting_joint->joint == j) measured += drift_offset_;
    if (config_.noise_stddev > 0.0) measured += noise(rng_);
    state.positions[j] = measured;
  }
  state.velocities = velocity_;
  return HardwareResult::success();
}

HardwareResult SimHardware::on_write(const std::vector<double>& positions) {
  if (auto failure = injected_failure(false)) return *failure;
  const double now = clock_.now_s();
  advance_to(now);
  if (config_.latency_s > 0.0) {
    pending_.push_back({now + config_.latency_s, positions});
  } else {
    target_ = positions;
  }
  return HardwareResult::success();
}

HardwareResult SimHardware::on_deactivate() {
  if (auto failure = injected_failure(false)) {
    // A silent bus cannot be told to switch off; the sim freezes anyway, but says so.
    torque_on_ = false;
    return *failure;
  }
  advance_to(clock_.now_s());
  torque_on_ = false;
  pending_.clear();
  std::fill(velocity_.begin(), velocity_.end(), 0.0);
  return HardwareResult::success();
}

void SimHardware::advance_to(double time_s) {
  while (!pending_.empty() && pending_.front().apply_at_s <= time_s) {
    integrate(pending_.front().apply_at_s - last_update_s_);
    last_update_s_ = pending_.front().apply_at_s;
    target_ = std::move(pending_.front().positions);
    pending_.pop_front();
  }
  integrate(time_s - last_update_s_);
  last_update_s_ = std::max(last_update_s_, time_s);
}

void SimHardware::integrate(double dt_s) {
  if (dt_s <= 0.0) return;
  const SimFaults& f = config_.faults;
  if (f.drifting_joint && reads_ > f.drifting_joint->after_cycles) {
    drift_offset_ += f.drifting_joint->rate * dt_s;
  }
  for (std::size_t j = 0; j < joint_count(); ++j) {
    const bool stuck =
        f.stuck_joint && f.stuck_joint->joint == j && reads_ > f.stuck_joint->after_cycles;
    if (!torque_on_ || stuck) {
      velocity_[j] = 0.0;
      continue;
    }
    const SimJointParams& p = config_.joints[j];
    position_[j] = follow(position_[j], target_[j], p.time_constant_s, p.max_velocity, dt_s);
    velocity_[j] = velocity_towards(position_[j], target_[j], p.time_constant_s, p.max_velocity);
  }
}

}  // namespace jl2p::hw
