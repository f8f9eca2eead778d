// The readers of untrusted bytes in jl2p_trajectory: joint trajectory CSV and JSON. What
// fuzz/fuzz_trajectory.cpp runs and trajectory's FuzzRegressions tests replay; `visit` as in
// util_readers.hpp.
#pragma once

#include <string>

#include "jl2p/trajectory/trajectory_io.hpp"

namespace jl2p::fuzz {

inline constexpr auto visit_trajectory_readers = [](const std::string& bytes,
                                                    const std::string& name, auto&& visit) {
  visit([&] { (void)parse_trajectory_csv(bytes, name).step_count(); });
  visit([&] { (void)parse_trajectory_json(bytes, name).step_count(); });
};

}  // namespace jl2p::fuzz
