// The `jl2p` program as a user runs it: exit codes and the one-line error messages.
#include <gtest/gtest.h>

#include "jl2p/testing/process.hpp"

namespace jl2p {
namespace {

testing::ProcessResult jl2p(std::vector<std::string> args) {
  args.insert(args.begin(), JL2P_CLI_PATH);
  return testing::run_process(args);
}

// Exactly one line on standard error.
::testing::AssertionResult is_one_error_line(const std::string& err) {
  if (err.rfind("jl2p: error: ", 0) != 0) return ::testing::AssertionFailure() << "got: " << err;
  if (err.find('\n') != err.size() - 1)
    return ::testing::AssertionFailure() << "not one line: " << err;
  return ::testing::AssertionSuccess();
}

TEST(Cli, HelpListsTheCommandsAndExitsZero) {
  const auto result = jl2p({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("version"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("--log-level"), std::string::npos) << result.out;
  EXPECT_TRUE(result.err.empty()) << result.err;
}

TEST(Cli, EveryCommandHasHelp) {
  for (const std::string command : {"version", "data", "retarget", "hw"}) {
    const auto result = jl2p({command, "--help"});
    EXPECT_EQ(result.exit_code, 0) << command;
    EXPECT_NE(result.out.find("Usage"), std::string::npos) << command << ": " << result.out;
  }
}

TEST(Cli, VersionCommandAndFlag) {
  const auto command = jl2p({"version"});
  EXPECT_EQ(command.exit_code, 0);
  EXPECT_EQ(command.out.rfind("jl2p ", 0), 0u) << command.out;
  EXPECT_NE(command.out.find("gpio backend:"), std::string::npos) << command.out;
  const auto flag = jl2p({"--version"});
  EXPECT_EQ(flag.exit_code, 0);
  EXPECT_EQ(flag.out.rfind("jl2p ", 0), 0u) << flag.out;
}

TEST(Cli, NoCommandIsBadUsage) {
  const auto result = jl2p({});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
}

TEST(Cli, UnknownCommandIsNamedAndExitsTwo) {
  const auto result = jl2p({"fly"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
  EXPECT_NE(result.err.find("unknown command 'fly'"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("jl2p --help"), std::string::npos) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out;
}

TEST(Cli, UnknownGlobalFlagIsNamedAndExitsTwo) {
  const auto result = jl2p({"--frobnicate"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
  EXPECT_NE(result.err.find("unknown option '--frobnicate'"), std::string::npos) << result.err;
}

TEST(Cli, UnknownFlagOfACommandPointsAtThatCommandsHelp) {
  const auto result = jl2p({"version", "--frobnicate"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
  EXPECT_NE(result.err.find("--frobnicate"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("jl2p version --help"), std::string::npos) << result.err;
}

TEST(Cli, BadLogLevelIsBadUsage) {
  const auto result = jl2p({"--log-level", "loud", "version"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
  EXPECT_NE(result.err.find("loud"), std::string::npos) << result.err;
}

TEST(Cli, GlobalOptionsMayFollowTheCommand) {
  const auto result = jl2p({"version", "--log-level", "debug"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
}

}  // namespace
}  // namespace jl2p
