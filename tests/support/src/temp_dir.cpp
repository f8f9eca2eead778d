#include "jl2p/testing/temp_dir.hpp"

#include <stdlib.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace jl2p::testing {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "jl2p-test-XXXXXX").string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = name.data();
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace jl2p::testing
