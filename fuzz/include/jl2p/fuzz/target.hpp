// What every libFuzzer target of fuzz/ does with one input: hand it to each reader of its
// library, accepting a return or an InputError; anything else reaches libFuzzer as a crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "jl2p/util/error.hpp"

namespace jl2p::fuzz {

inline std::string input_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// The visitor of the *_readers.hpp lists for a fuzz target.
inline void returned_or_refused(auto&& parse) {
  try {
    parse();
  } catch (const InputError&) {
    // The right answer to bad input.
  }
}

}  // namespace jl2p::fuzz
