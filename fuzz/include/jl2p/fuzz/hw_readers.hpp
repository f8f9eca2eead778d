// The readers of untrusted bytes in jl2p_hw: hardware config YAML (with no robot to intersect
// its joints with, so its limits must be complete). What fuzz/fuzz_hw.cpp runs and hw's
// FuzzRegressions tests replay; `visit` as in util_readers.hpp.
#pragma once

#include <string>

#include "jl2p/hw/hardware_config.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::fuzz {

inline constexpr auto visit_hw_readers = [](const std::string& bytes, const std::string& name,
                                            auto&& visit) {
  visit([&] {
    (void)hw::parse_hardware_config(YamlNode::load_string(bytes, name)).joint_names.size();
  });
};

}  // namespace jl2p::fuzz
