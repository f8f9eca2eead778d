// The readers of untrusted bytes in jl2p_base: MMM motion and model XML, NumPy .npy, BVH, jl2p's
// motion CSV and JSON, and YAML. What fuzz/fuzz_base.cpp runs and base's FuzzRegressions tests
// replay (one list, so that the fuzzer and the tests cannot drift apart).
//
// `visit(parse)` is called once per reader with a callable that parses `bytes` (named `name` in
// its errors). Each reader must return or throw jl2p::InputError; anything else (a crash, a
// sanitizer report, another exception) is a bug.
#pragma once

#include <string>

#include "jl2p/motion/bvh.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/util/npy.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::fuzz {

inline constexpr auto visit_base_readers = [](const std::string& bytes, const std::string& name,
                                              auto&& visit) {
  visit([&] { (void)parse_mmm_motion(bytes, name).frame_count(); });
  visit([&] { (void)parse_mmm_model(bytes, name).nodes.size(); });
  visit([&] { (void)parse_npy(bytes, name).values.size(); });
  visit([&] { (void)parse_motion_bvh(bytes, name).frame_count(); });
  visit([&] { (void)parse_motion_csv(bytes, name).frame_count(); });
  visit([&] { (void)parse_motion_json(bytes, name).frame_count(); });
  visit([&] { (void)YamlNode::load_string(bytes, name).keys(); });
};

}  // namespace jl2p::fuzz
