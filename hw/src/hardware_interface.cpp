#include "jl2p/hw/hardware_interface.hpp"

namespace jl2p::hw {

const char* to_string(LifecycleState state) {
  switch (state) {
    case LifecycleState::kUnconfigured: return "unconfigured";
    case LifecycleState::kInactive: return "inactive";
    case LifecycleState::kActive: return "active";
    case LifecycleState::kFailed: return "failed";
  }
  return "unknown";
}

}  // namespace jl2p::hw
