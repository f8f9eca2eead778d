// libFuzzer target: every reader of untrusted bytes in jl2p_motion
// (fuzz/include/jl2p/fuzz/motion_readers.hpp). Built with -DJL2P_FUZZ=ON (fuzz/CMakeLists.txt).
#include "jl2p/fuzz/motion_readers.hpp"
#include "jl2p/fuzz/target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  jl2p::fuzz::visit_motion_readers(jl2p::fuzz::input_text(data, size), "fuzz_motion",
                                   [](auto&& parse) { jl2p::fuzz::returned_or_refused(parse); });
  return 0;
}
