#include "shared_hardware.hpp"

namespace jl2p::hw {

SharedHardware::SharedHardware(HardwareInterface& inner)
    : HardwareInterface(inner.joint_names()), inner_(inner) {}

std::vector<std::string> SharedHardware::take_notices() {
  return locked([&] { return inner_.take_notices(); });
}

void SharedHardware::set_executing(bool executing) {
  const std::lock_guard lock(mutex_);
  executing_ = executing;
}

HardwareResult SharedHardware::latest(JointState& state) {
  const std::lock_guard lock(mutex_);
  if (!executing_) return read(state);  // re-enters the (recursive) lock in on_read
  if (!have_last_) return HardwareResult::failure(describe() + ": no reading yet");
  state = last_;
  return HardwareResult::success();
}

HardwareResult SharedHardware::on_configure() {
  return locked([&] { return inner_.configure(); });
}

HardwareResult SharedHardware::on_activate() {
  return locked([&] { return inner_.activate(); });
}

HardwareResult SharedHardware::on_read(JointState& state) {
  return locked([&] {
    HardwareResult r = inner_.read(state);
    if (r) {
      last_ = state;
      have_last_ = true;
    }
    return r;
  });
}

HardwareResult SharedHardware::on_write(const std::vector<double>& positions) {
  return locked([&] { return inner_.write(positions); });
}

HardwareResult SharedHardware::on_deactivate() {
  return locked([&] { return inner_.deactivate(); });
}

}  // namespace jl2p::hw
