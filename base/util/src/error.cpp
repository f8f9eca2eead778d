#include "jl2p/util/error.hpp"

#include <cstring>

namespace jl2p {

void throw_system_error(const std::filesystem::path& path, const std::string& action,
                        int errno_value) {
  throw RuntimeError(path.string(), action + ": " + std::strerror(errno_value));
}

}  // namespace jl2p
