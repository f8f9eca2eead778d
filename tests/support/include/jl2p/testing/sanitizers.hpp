// Sample counts of the statistical tests in each build. In the sanitizer build (JL2P_SANITIZE)
// the code runs 10-20 times slower, and what that build looks for (memory errors, undefined
// behaviour, leaks) shows as well on a quarter of the samples: the code paths are the same. The
// release build runs every sample, and holds the figures the tests assert.
#pragma once

#include <algorithm>

namespace jl2p::testing {

// True in the sanitizer build (set on jl2p_test_support by tests/CMakeLists.txt).
inline constexpr bool kUnderSanitizers = JL2P_TESTS_UNDER_SANITIZERS != 0;

// `full` in the release build; a quarter of it, at least one, under the sanitizers.
constexpr int samples_for_this_build(int full) {
  return kUnderSanitizers ? std::max(1, full / 4) : full;
}

}  // namespace jl2p::testing
