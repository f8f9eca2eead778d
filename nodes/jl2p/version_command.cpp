// `jl2p version`: what this build is, which optional parts it has, and where its shipped files
// (default model, robots, skeletons) come from.
#include <iostream>

#include "command_registry.hpp"
#include "jl2p/nn/kernels.hpp"
#include "jl2p/util/data_dir.hpp"
#include "mpi_training_group.hpp"

namespace jl2p::cli {

void register_version_command(CommandRegistry& registry) {
  registry.add("version", "Print the version and the optional parts this build has", [] {
    std::cout << "jl2p " << JL2P_VERSION << " (" << JL2P_BUILD_TYPE << " build)\n";
    // The neural-network kernels this CPU runs (JL2P_KERNELS=generic|avx2|avx512 forces a set).
    std::cout << "kernels: " << nn::kernels::describe_active() << "\n";
#ifdef JL2P_HAVE_GPIOD
    std::cout << "gpio backend: built (libgpiod)\n";
#else
    std::cout << "gpio backend: not built (libgpiod was not found at build time)\n";
#endif
#ifdef JL2P_HAVE_ROSBAG
    std::cout << "rosbag output (run --bag): built (librosbag)\n";
#else
    std::cout << "rosbag output (run --bag): not built (librosbag was not found at build time)\n";
#endif
    std::cout << "data-parallel training (mpirun -np N jl2p train): " << mpi_support() << "\n";
    // The defaults (model, robots, skeletons) come from here (jl2p/util/data_dir.hpp).
    std::cout << "shipped files: " << describe_data_dir() << "\n";
  });
}

}  // namespace jl2p::cli
