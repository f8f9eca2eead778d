// Fresh directories for tests, removed with everything in them when the test ends.
#pragma once

#include <filesystem>
#include <optional>

namespace jl2p::testing {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// The directory of a death test in gtest's "threadsafe" style, whose child process runs the test
// again from its start: the parent makes the directory and passes its path to the child in the
// environment (JL2P_DEATH_TEST_DIR), so the child works in the very directory the parent checks
// after EXPECT_EXIT. Only the parent removes it. One per test.
class DeathTestDir {
 public:
  DeathTestDir();
  ~DeathTestDir();
  DeathTestDir(const DeathTestDir&) = delete;
  DeathTestDir& operator=(const DeathTestDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

 private:
  std::optional<TempDir> made_;  // the parent's: it made the directory and removes it
  std::filesystem::path path_;
};

}  // namespace jl2p::testing
