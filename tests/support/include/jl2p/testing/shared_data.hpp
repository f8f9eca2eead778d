// The read-only shared data beside the project (`../shared/data`, real KIT-ML samples).
// Tests that need it skip with the reason when it is absent, so the project tests on its own.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

namespace jl2p::testing {

// $JL2P_SHARED_DATA (set by ctest), if that directory exists.
std::optional<std::filesystem::path> shared_data_dir();

}  // namespace jl2p::testing

// Declares `path_variable` as the shared data directory, or skips the test.
#define JL2P_REQUIRE_SHARED_DATA(path_variable)                                       \
  const auto path_variable##_optional = ::jl2p::testing::shared_data_dir();           \
  if (!path_variable##_optional) {                                                    \
    GTEST_SKIP() << "shared data not found (set JL2P_SHARED_DATA to ../shared/data)"; \
  }                                                                                   \
  const std::filesystem::path path_variable = *path_variable##_optional
