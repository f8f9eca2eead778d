// Where the files jl2p ships (the trained model, the hardware configs) are found when the user
// names none: in the current folder if they are there (a checkout), else in the source tree
// this jl2p was built from, so that `jl2p generate "a person waves"` works from any folder.
#pragma once

#include <filesystem>
#include <system_error>

#include "jl2p/run/defaults.hpp"

namespace jl2p::cli {

// `relative` (e.g. "models/jl2p_procedural.jl2pmodel") if it exists from the current folder,
// else JL2P_SOURCE_DIR/relative if that exists, else `relative` (so an error names it).
inline std::filesystem::path shipped_file(const std::filesystem::path& relative) {
  std::error_code error;
  if (std::filesystem::exists(relative, error)) return relative;
  const std::filesystem::path in_source = std::filesystem::path(JL2P_SOURCE_DIR) / relative;
  return std::filesystem::exists(in_source, error) ? in_source : relative;
}

}  // namespace jl2p::cli
