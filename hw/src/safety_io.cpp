#include "jl2p/hw/safety_io.hpp"

namespace jl2p::hw {

HardwareResult FakeSafetyIo::set_enable(bool enabled) {
  enabled_ = enabled;
  enable_history_.push_back(enabled);
  return HardwareResult::success();
}

HardwareResult FakeSafetyIo::read_estop(bool& pressed) {
  ++reads_;
  if (fail_after_reads_ >= 0 && reads_ > fail_after_reads_) {
    return HardwareResult::failure("fake safety io: e-stop line did not answer");
  }
  if (press_after_reads_ >= 0 && reads_ > press_after_reads_) pressed_ = true;
  pressed = pressed_;
  return HardwareResult::success();
}

}  // namespace jl2p::hw
