// The readers of untrusted bytes in jl2p_util: NumPy .npy and YAML. What fuzz/fuzz_util.cpp runs
// and util's FuzzRegressions test replays (one list, so that the fuzzer and the tests cannot
// drift apart).
//
// `visit(parse)` is called once per reader with a callable that parses `bytes` (named `name` in
// its errors). Each reader must return or throw jl2p::InputError; anything else (a crash, a
// sanitizer report, another exception) is a bug. The other *_readers.hpp lists work alike.
#pragma once

#include <string>

#include "jl2p/util/npy.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p::fuzz {

inline constexpr auto visit_util_readers = [](const std::string& bytes, const std::string& name,
                                              auto&& visit) {
  visit([&] { (void)parse_npy(bytes, name).values.size(); });
  visit([&] { (void)YamlNode::load_string(bytes, name).keys(); });
};

}  // namespace jl2p::fuzz
