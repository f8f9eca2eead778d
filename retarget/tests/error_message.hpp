// Test helper: the message of the InputError an action throws.
#pragma once

#include <string>

#include "jl2p/util/error.hpp"

namespace jl2p::testing {

// The InputError message of `action`, or "" when it succeeds.
template <typename Action>
std::string input_error_of(Action action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace jl2p::testing
