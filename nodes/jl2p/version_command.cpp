// `jl2p version`: what this build is and which optional parts it has.
#include <iostream>

#include "command_registry.hpp"

namespace jl2p::cli {

void register_version_command(CommandRegistry& registry) {
  registry.add("version", "Print the version and the optional parts this build has", [] {
    std::cout << "jl2p " << JL2P_VERSION << " (" << JL2P_BUILD_TYPE << " build)\n";
#ifdef JL2P_HAVE_GPIOD
    std::cout << "gpio backend: built (libgpiod)\n";
#else
    std::cout << "gpio backend: not built (libgpiod was not found at build time)\n";
#endif
  });
}

}  // namespace jl2p::cli
