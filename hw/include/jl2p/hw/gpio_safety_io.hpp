// The enable output and e-stop input on GPIO lines, through libgpiod 1.6 (character device
// /dev/gpiochipN). Built where libgpiod was found (JL2P_HAVE_GPIOD); elsewhere opening fails
// with a message saying so.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "jl2p/hw/safety_io.hpp"

namespace jl2p::hw {

struct GpioLineConfig {
  unsigned offset = 0;      // line number on the chip
  bool active_low = false;  // true: the line's logical "on" is a low level
};

struct GpioConfig {
  std::string chip = "gpiochip0";  // name ("gpiochip0"), number ("0") or path ("/dev/gpiochip0")
  std::optional<GpioLineConfig> enable;  // output: asserted while the drives may move
  std::optional<GpioLineConfig> estop;   // input: asserted = e-stop pressed
  std::string consumer = "jl2p";         // label shown by gpioinfo
};

// Whether this build has the libgpiod implementation.
bool gpio_supported();

// Opens the chip and requests the lines (the enable output starts released). Throws
// RuntimeError naming the chip and line if anything fails, or if GPIO is not built.
std::unique_ptr<SafetyIo> open_gpio_safety_io(const GpioConfig& config);

}  // namespace jl2p::hw
