#include "interrupt.hpp"

#include "jl2p/util/error.hpp"

namespace jl2p::cli {

[[noreturn]] void throw_interrupted() {
  throw_interrupted("the motion braked to a stop within the limits");
}

[[noreturn]] void throw_interrupted(const std::string& what) {
  throw Interrupted("interrupted: " + what);
}

}  // namespace jl2p::cli
