#include "jl2p/hw/hardware_interface.hpp"

#include <cmath>
#include <utility>

namespace jl2p::hw {

const char* to_string(LifecycleState state) {
  switch (state) {
    case LifecycleState::kUnconfigured: return "unconfigured";
    case LifecycleState::kInactive: return "inactive";
    case LifecycleState::kActive: return "active";
  }
  return "unknown";
}

HardwareInterface::HardwareInterface(std::vector<std::string> joint_names)
    : joint_names_(std::move(joint_names)) {}

HardwareResult HardwareInterface::wrong_state(const char* call, const char* needed) const {
  return HardwareResult::failure(describe() + ": " + call + " needs the hardware " + needed +
                                 ", but it is " + to_string(state_));
}

HardwareResult HardwareInterface::configure() {
  if (state_ != LifecycleState::kUnconfigured) return wrong_state("configure", "unconfigured");
  HardwareResult result = on_configure();
  if (result) state_ = LifecycleState::kInactive;
  return result;
}

HardwareResult HardwareInterface::activate() {
  if (state_ != LifecycleState::kInactive) return wrong_state("activate", "inactive");
  HardwareResult result = on_activate();
  if (result) state_ = LifecycleState::kActive;
  return result;
}

HardwareResult HardwareInterface::read(JointState& state) {
  if (state_ == LifecycleState::kUnconfigured) return wrong_state("read", "configured");
  state.positions.assign(joint_names_.size(), 0.0);
  state.velocities.clear();
  HardwareResult result = on_read(state);
  if (!result) return result;
  if (state.positions.size() != joint_names_.size() ||
      (!state.velocities.empty() && state.velocities.size() != joint_names_.size())) {
    return HardwareResult::failure(describe() + ": read returned the wrong number of joints");
  }
  for (std::size_t j = 0; j < joint_names_.size(); ++j) {
    if (!std::isfinite(state.positions[j])) {
      return HardwareResult::failure(describe() + ": joint '" + joint_names_[j] +
                                     "' reported a position that is not a finite number");
    }
  }
  return result;
}

HardwareResult HardwareInterface::write(const std::vector<double>& positions) {
  if (state_ != LifecycleState::kActive) return wrong_state("write", "active");
  if (positions.size() != joint_names_.size()) {
    return HardwareResult::failure(describe() + ": write got " + std::to_string(positions.size()) +
                                   " positions for " + std::to_string(joint_names_.size()) +
                                   " joints");
  }
  for (std::size_t j = 0; j < positions.size(); ++j) {
    if (!std::isfinite(positions[j])) {
      return HardwareResult::failure(describe() + ": command for joint '" + joint_names_[j] +
                                     "' is not a finite number");
    }
  }
  return on_write(positions);
}

HardwareResult HardwareInterface::deactivate() {
  if (state_ != LifecycleState::kActive) return wrong_state("deactivate", "active");
  HardwareResult result = on_deactivate();
  state_ = LifecycleState::kInactive;
  return result;
}

std::vector<std::string> HardwareInterface::take_notices() {
  return std::exchange(notices_, {});
}

}  // namespace jl2p::hw
