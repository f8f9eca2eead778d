// The safety lines beside the servo bus: an enable output (drives may move only while it is
// asserted) and an e-stop input (pressed = stop now). Implemented on GPIO with libgpiod
// (gpio_safety_io.hpp) and by an in-process fake for tests.
//
// Fail-safe rule the executor follows: an e-stop line that cannot be read counts as pressed.
#pragma once

#include <string>
#include <vector>

#include "jl2p/hw/hardware_interface.hpp"

namespace jl2p::hw {

class SafetyIo {
 public:
  virtual ~SafetyIo() = default;
  virtual std::string describe() const = 0;
  // Asserts (true) or releases (false) the enable output; a no-op where there is no such line.
  virtual HardwareResult set_enable(bool enabled) = 0;
  // Whether the e-stop is pressed (logical level, active-low already applied); false where
  // there is no e-stop line.
  virtual HardwareResult read_estop(bool& pressed) = 0;
};

// In-process stand-in: the test presses the e-stop (now, or after N reads) and checks what the
// executor did with the enable line.
class FakeSafetyIo final : public SafetyIo {
 public:
  std::string describe() const override { return "fake safety io"; }
  HardwareResult set_enable(bool enabled) override;
  HardwareResult read_estop(bool& pressed) override;

  void press_estop() { pressed_ = true; }
  void release_estop() { pressed_ = false; }
  // The e-stop reads as pressed from read number `reads + 1` on.
  void press_estop_after_reads(long reads) { press_after_reads_ = reads; }
  // read_estop fails (as a disconnected line would) from read number `reads + 1` on.
  void fail_reads_after(long reads) { fail_after_reads_ = reads; }

  bool enabled() const { return enabled_; }
  long estop_reads() const { return reads_; }
  // Every value set_enable was called with, in order.
  const std::vector<bool>& enable_history() const { return enable_history_; }

 private:
  bool enabled_ = false;
  bool pressed_ = false;
  long reads_ = 0;
  long press_after_reads_ = -1;
  long fail_after_reads_ = -1;
  std::vector<bool> enable_history_;
};

}  // namespace jl2p::hw
