// Running the built `jl2p` program in tests, and checking its one-line errors.
// Include only from tests added with jl2p_add_cli_test(), which defines JL2P_CLI_PATH.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "jl2p/testing/process.hpp"

#ifndef JL2P_CLI_PATH
#error "JL2P_CLI_PATH is not defined: add this test with jl2p_add_cli_test()"
#endif

namespace jl2p::testing {

// `jl2p ARGS...` with nothing on standard input.
inline ProcessResult run_jl2p(std::vector<std::string> args) {
  args.insert(args.begin(), JL2P_CLI_PATH);
  return run_process(args);
}

// Standard error is exactly one line starting "jl2p: error: ".
::testing::AssertionResult is_one_error_line(const std::string& err);
inline ::testing::AssertionResult is_one_error_line(const ProcessResult& result) {
  return is_one_error_line(result.err);
}

}  // namespace jl2p::testing
