#include "jl2p/testing/temp_dir.hpp"

#include <stdlib.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace jl2p::testing {
namespace {

constexpr const char* kDeathTestDirVariable = "JL2P_DEATH_TEST_DIR";

std::filesystem::path make_temp_directory() {
  std::string pattern = (std::filesystem::temp_directory_path() / "jl2p-test-XXXXXX").string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return name.data();
}

}  // namespace

TempDir::TempDir() : path_(make_temp_directory()) {}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

DeathTestDir::DeathTestDir() {
  if (const char* parents = ::getenv(kDeathTestDirVariable); parents != nullptr) {
    path_ = parents;  // the death test's child
    return;
  }
  path_ = made_.emplace().path();
  if (::setenv(kDeathTestDirVariable, path_.c_str(), 1) != 0)
    throw std::runtime_error("setenv failed");
}

DeathTestDir::~DeathTestDir() {
  if (made_) ::unsetenv(kDeathTestDirVariable);
}

}  // namespace jl2p::testing
