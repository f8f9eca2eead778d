// The readers of untrusted bytes in jl2p_retarget: robot model YAML. What
// fuzz/fuzz_retarget.cpp runs and retarget's FuzzRegressions tests replay; `visit` as in
// util_readers.hpp.
#pragma once

#include <string>

#include "jl2p/retarget/robot_model.hpp"

namespace jl2p::fuzz {

inline constexpr auto visit_retarget_readers = [](const std::string& bytes, const std::string& name,
                                                  auto&& visit) {
  visit([&] { (void)parse_robot_yaml(bytes, name).dof_count(); });
};

}  // namespace jl2p::fuzz
