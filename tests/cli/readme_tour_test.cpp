// The README's 5-minute tour runs as written: its block after the "<!-- tour: ..." marker, as
// one `sh -e` script, with the `jl2p=...` line pointing at this build's program and TMPDIR at
// the test's folder (the tour makes its own folder with mktemp -d). It must exit 0, and the
// files the tour names must be in the folder it made.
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

// The tour's ```sh block after the marker, or "" when the README has none.
std::string tour_block(const std::string& readme) {
  const std::size_t marker = readme.find("<!-- tour:");
  if (marker == std::string::npos) return {};
  const std::size_t start = readme.find("```sh\n", marker);
  if (start == std::string::npos) return {};
  const std::size_t end = readme.find("\n```", start + 6);
  return readme.substr(start + 6, end - start - 6);
}

TEST(ReadmeTour, RunsAsWrittenAsOneScript) {
  const std::string readme = read_file(std::filesystem::path(JL2P_SOURCE_DIR) / "README.md");
  std::istringstream block(tour_block(readme));
  std::string script = "set -e\n";
  int commands = 0;
  bool program_set = false;
  for (std::string line; std::getline(block, line);) {
    if (line.starts_with("jl2p=")) {  // the program: this build's
      line = std::string("jl2p='") + JL2P_CLI_PATH + "'";
      program_set = true;
    }
    if (line.starts_with("$jl2p ")) ++commands;
    script += line + "\n";
  }
  ASSERT_TRUE(program_set) << "the tour does not set jl2p=";
  ASSERT_GE(commands, 6) << "the README has no tour block";
  testing::TempDir dir;
  const testing::ProcessResult result = testing::run_process(
      {"/usr/bin/env", "TMPDIR=" + dir.path().string(), "/bin/sh", "-c", script});
  ASSERT_EQ(result.exit_code, 0) << script << result.out << result.err;
  // The folder the tour made, with what it wrote.
  std::vector<std::filesystem::path> made;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    if (entry.is_directory()) made.push_back(entry.path());
  ASSERT_EQ(made.size(), 1u);
  for (const char* file : {"walk.csv", "walk.html", "walk_joints.png", "wave.bvh",
                           "wave_so100.json", "upper_body_11dof.urdf"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(made[0] / file)) << file;
  }
  // The trajectory a controller gets: positions, velocities and accelerations.
  EXPECT_THAT(read_file(made[0] / "walk.csv"), ::testing::HasSubstr("_acceleration"));
}

}  // namespace
}  // namespace jl2p
