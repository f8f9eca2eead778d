// The readers of untrusted bytes in jl2p_retarget: robot model YAML and mapping YAML (whose
// robot files are looked for beside the shipped robots, config/robots/). What
// fuzz/fuzz_retarget.cpp runs and retarget's FuzzRegressions tests replay; `visit` as in
// util_readers.hpp.
#pragma once

#include <filesystem>
#include <string>

#include "jl2p/retarget/mapping.hpp"
#include "jl2p/retarget/robot_model.hpp"

namespace jl2p::fuzz {

inline constexpr auto visit_retarget_readers = [](const std::string& bytes, const std::string& name,
                                                  auto&& visit) {
  visit([&] { (void)parse_robot_yaml(bytes, name).dof_count(); });
  visit([&] {
    const std::filesystem::path robots = std::filesystem::path(JL2P_FUZZ_DIR) / "../config/robots";
    (void)parse_mapping_yaml(bytes, name, robots).targets.size();
  });
};

}  // namespace jl2p::fuzz
