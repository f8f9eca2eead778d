// The message of the InputError a hardware config text raises, for tests of bad configs.
#pragma once

#include <span>
#include <string>

#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::hw::testing {

inline HardwareConfig parse_config(const std::string& text, const std::string& source,
                                   std::span<const RobotJointLimits> robot = {}) {
  return parse_hardware_config(YamlNode::load_string(text, source), robot);
}

// "no error" when the text loads.
inline std::string config_error(const std::string& text, const std::string& source,
                                std::span<const RobotJointLimits> robot = {}) {
  try {
    parse_config(text, source, robot);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace jl2p::hw::testing
