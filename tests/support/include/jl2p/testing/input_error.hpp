// The message of an expected InputError, for tests of bad input.
#pragma once

#include <string>

#include "jl2p/util/error.hpp"

namespace jl2p::testing {

// What the InputError thrown by `action()` says, or "" if it throws none.
template <typename Action>
std::string input_error_of(Action&& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace jl2p::testing
