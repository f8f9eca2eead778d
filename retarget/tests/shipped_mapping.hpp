// The shipped robots' mappings (config/robots/NAME_mapping.yaml) for the retarget tests; the
// test target defines JL2P_CONFIG_DIR.
#pragma once

#include <filesystem>
#include <string>

#include "jl2p/retarget/mapping.hpp"

namespace jl2p::testing {

inline const std::filesystem::path kShippedRobots =
    std::filesystem::path(JL2P_CONFIG_DIR) / "robots";

inline Mapping shipped_mapping(const std::string& robot) {
  return load_mapping(kShippedRobots / (robot + "_mapping.yaml"));
}

}  // namespace jl2p::testing
