#include "jl2p/hw/gpio_safety_io.hpp"

#include <cerrno>
#include <cstring>

#include "jl2p/util/error.hpp"

#ifdef JL2P_HAVE_GPIOD
#include <gpiod.h>
#endif

namespace jl2p::hw {

#ifdef JL2P_HAVE_GPIOD
namespace {

std::string line_name(const GpioConfig& config, const char* role, const GpioLineConfig& line) {
  return "gpio " + config.chip + " line " + std::to_string(line.offset) + " (" + role + ")";
}

class GpiodSafetyIo final : public SafetyIo {
 public:
  explicit GpiodSafetyIo(const GpioConfig& config) : config_(config) {
    chip_ = gpiod_chip_open_lookup(config.chip.c_str());
    if (chip_ == nullptr) {
      throw RuntimeError("gpio " + config.chip,
                         std::string("cannot open the chip: ") + std::strerror(errno));
    }
    try {
      if (config.enable) {
        enable_ = request(*config.enable, "enable", true);
      }
      if (config.estop) estop_ = request(*config.estop, "e-stop", false);
    } catch (...) {
      release();
      throw;
    }
  }
  ~GpiodSafetyIo() override {
    if (enable_ != nullptr) gpiod_line_set_value(enable_, 0);  // drives disabled on the way out
    release();
  }
  GpiodSafetyIo(const GpiodSafetyIo&) = delete;
  GpiodSafetyIo& operator=(const GpiodSafetyIo&) = delete;

  std::string describe() const override { return "gpio " + config_.chip; }

  HardwareResult set_enable(bool enabled) override {
    if (enable_ == nullptr) return HardwareResult::success();
    if (gpiod_line_set_value(enable_, enabled ? 1 : 0) != 0) {
      return HardwareResult::failure(line_name(config_, "enable", *config_.enable) +
                                     ": cannot set the value: " + std::strerror(errno));
    }
    return HardwareResult::success();
  }

  HardwareResult read_estop(bool& pressed) override {
    pressed = false;
    if (estop_ == nullptr) return HardwareResult::success();
    const int value = gpiod_line_get_value(estop_);
    if (value < 0) {
      return HardwareResult::failure(line_name(config_, "e-stop", *config_.estop) +
                                     ": cannot read the value: " + std::strerror(errno));
    }
    pressed = value == 1;  // logical value: active_low is applied by libgpiod
    return HardwareResult::success();
  }

 private:
  gpiod_line* request(const GpioLineConfig& line_config, const char* role, bool output) {
    gpiod_line* line = gpiod_chip_get_line(chip_, line_config.offset);
    if (line == nullptr) {
      throw RuntimeError(line_name(config_, role, line_config),
                         std::string("no such line: ") + std::strerror(errno));
    }
    const int flags = line_config.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
    const int rc = output
                       ? gpiod_line_request_output_flags(line, config_.consumer.c_str(), flags, 0)
                       : gpiod_line_request_input_flags(line, config_.consumer.c_str(), flags);
    if (rc != 0) {
      throw RuntimeError(line_name(config_, role, line_config),
                         std::string("cannot request the line (in use?): ") + std::strerror(errno));
    }
    return line;
  }

  void release() {
    if (enable_ != nullptr) gpiod_line_release(enable_);
    if (estop_ != nullptr) gpiod_line_release(estop_);
    if (chip_ != nullptr) gpiod_chip_close(chip_);
    enable_ = estop_ = nullptr;
    chip_ = nullptr;
  }

  GpioConfig config_;
  gpiod_chip* chip_ = nullptr;
  gpiod_line* enable_ = nullptr;
  gpiod_line* estop_ = nullptr;
};

}  // namespace

bool gpio_supported() {
  return true;
}

std::unique_ptr<SafetyIo> open_gpio_safety_io(const GpioConfig& config) {
  return std::make_unique<GpiodSafetyIo>(config);
}

#else

bool gpio_supported() {
  return false;
}

std::unique_ptr<SafetyIo> open_gpio_safety_io(const GpioConfig& config) {
  throw RuntimeError("gpio " + config.chip,
                     "this jl2p was built without libgpiod; install libgpiod-dev and rebuild");
}

#endif

}  // namespace jl2p::hw
