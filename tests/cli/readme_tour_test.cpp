// The README's 5-minute tour runs as written: every command of the block after the
// "<!-- tour: ..." marker, in order, in one fresh folder, with `$jl2p` this build's program.
// Each must exit 0, and the files the tour names must be there afterwards.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

// The tour's commands: its ```sh block, continuation lines joined, comments, blank lines and
// the `jl2p=...` assignment left out.
std::vector<std::string> tour_commands(const std::string& readme) {
  const std::size_t marker = readme.find("<!-- tour:");
  if (marker == std::string::npos) return {};
  const std::size_t start = readme.find("```sh\n", marker);
  const std::size_t end = readme.find("\n```", start + 6);
  std::istringstream block(readme.substr(start + 6, end - start - 6));
  std::vector<std::string> commands;
  std::string pending;
  for (std::string line; std::getline(block, line);) {
    if (pending.empty() && (line.empty() || line[0] == '#' || line.starts_with("jl2p="))) continue;
    const bool continued = !line.empty() && line.back() == '\\';
    pending += continued ? line.substr(0, line.size() - 1) : line;
    if (!continued) {
      commands.push_back(pending);
      pending.clear();
    }
  }
  return commands;
}

TEST(ReadmeTour, EveryCommandRunsAsWritten) {
  const std::string readme = read_file(std::filesystem::path(JL2P_SOURCE_DIR) / "README.md");
  const std::vector<std::string> commands = tour_commands(readme);
  ASSERT_GE(commands.size(), 6u) << "the README has no tour block";
  testing::TempDir dir;
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    ASSERT_THAT(command, ::testing::StartsWith("$jl2p "));
    const std::string line =
        "cd '" + dir.path().string() + "' && jl2p='" + JL2P_CLI_PATH + "' && " + command;
    const testing::ProcessResult result = testing::run_process({"/bin/sh", "-c", line});
    EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  }
  for (const char* file : {"walk.csv", "walk.html", "walk_joints.png", "wave.bvh",
                           "wave_so100.json", "upper_body_11dof.urdf"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / file)) << file;
  }
  // The trajectory a controller gets: positions, velocities and accelerations.
  EXPECT_THAT(read_file(dir / "walk.csv"), ::testing::HasSubstr("_acceleration"));
}

}  // namespace
}  // namespace jl2p
