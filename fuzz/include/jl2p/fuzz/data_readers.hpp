// The readers of untrusted bytes in jl2p_data: KIT-ML annotation JSON and HumanML3D text files.
// What fuzz/fuzz_data.cpp runs and data's FuzzRegressions tests replay; `visit` as in
// util_readers.hpp.
#pragma once

#include <string>

#include "jl2p/data/annotations.hpp"
#include "jl2p/data/humanml3d.hpp"

namespace jl2p::fuzz {

inline constexpr auto visit_data_readers = [](const std::string& bytes, const std::string& name,
                                              auto&& visit) {
  visit([&] { (void)parse_annotations(bytes, name).size(); });
  visit([&] { (void)parse_humanml3d_texts(bytes, "id", 1.0, name).size(); });
};

}  // namespace jl2p::fuzz
