// The readers of untrusted bytes in jl2p_motion: MMM motion and model XML, BVH, and jl2p's motion
// CSV and JSON. What fuzz/fuzz_motion.cpp runs and motion's FuzzRegressions test replays;
// `visit` as in util_readers.hpp.
#pragma once

#include <string>

#include "jl2p/motion/bvh.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/motion/motion_io.hpp"

namespace jl2p::fuzz {

inline constexpr auto visit_motion_readers = [](const std::string& bytes, const std::string& name,
                                                auto&& visit) {
  visit([&] { (void)parse_mmm_motion(bytes, name).frame_count(); });
  visit([&] { (void)parse_mmm_model(bytes, name).nodes.size(); });
  visit([&] { (void)parse_motion_bvh(bytes, name).frame_count(); });
  visit([&] { (void)parse_motion_csv(bytes, name).frame_count(); });
  visit([&] { (void)parse_motion_json(bytes, name).frame_count(); });
};

}  // namespace jl2p::fuzz
