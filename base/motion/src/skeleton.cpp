#include "jl2p/motion/skeleton.hpp"

#include <string>

#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p::kit {

std::optional<int> find_joint(std::string_view name) {
  for (int j = 0; j < kJointCount; ++j) {
    if (kJointNames[static_cast<std::size_t>(j)] == name) return j;
  }
  return std::nullopt;
}

int joint_index(std::string_view name, std::string_view where) {
  if (const auto j = find_joint(name)) return *j;
  throw InputError(std::string(where), "unknown KIT joint '" + std::string(name) +
                                           "' (expected one of: " + join(kJointNames) + ")");
}

}  // namespace jl2p::kit
