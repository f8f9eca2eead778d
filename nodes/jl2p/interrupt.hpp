// The errors a command ends with when Ctrl-C, SIGTERM or SIGHUP stopped it (exit 130). The
// signals themselves are handled by jl2p/util/stop_signal.hpp: outside a StopScope the process
// ends at once with no half-written file; inside one (a motion braking, a training run writing
// its checkpoint) the work polls stop_requested() and ends with one of these.
#pragma once

#include <string>

namespace jl2p::cli {

// The error line a signal prints when it ends a command at once (main installs it).
inline constexpr const char* kInterruptedLine =
    "jl2p: error: interrupted; no output was left half-written\n";

// Exit 130, "interrupted: the motion braked to a stop within the limits".
[[noreturn]] void throw_interrupted();
// The same for other work: exit 130, "interrupted: " + `what`.
[[noreturn]] void throw_interrupted(const std::string& what);

}  // namespace jl2p::cli
