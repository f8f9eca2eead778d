#include "jl2p/testing/shared_data.hpp"

#include <cstdlib>

namespace jl2p::testing {

std::optional<std::filesystem::path> shared_data_dir() {
  const char* env = std::getenv("JL2P_SHARED_DATA");
  if (env == nullptr || *env == '\0') return std::nullopt;
  std::error_code ec;
  if (!std::filesystem::is_directory(env, ec)) return std::nullopt;
  return std::filesystem::path(env);
}

}  // namespace jl2p::testing
