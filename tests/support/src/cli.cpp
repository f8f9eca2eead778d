#define JL2P_CLI_PATH ""  // the checks below do not run the program
#include "jl2p/testing/cli.hpp"

namespace jl2p::testing {

::testing::AssertionResult is_one_error_line(const std::string& err) {
  if (err.rfind("jl2p: error: ", 0) != 0) {
    return ::testing::AssertionFailure() << "not a jl2p error line: " << err;
  }
  if (err.find('\n') != err.size() - 1) {
    return ::testing::AssertionFailure() << "not exactly one line: " << err;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace jl2p::testing
