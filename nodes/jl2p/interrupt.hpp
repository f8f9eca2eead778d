// Ctrl-C (SIGINT), SIGTERM and SIGHUP as a flag long-running commands poll: while a StopOnSignal
// exists, the first signal sets stop_requested() and the work winds down cleanly (a checkpoint
// written, servos decelerated); a second one ends the process at once (exit 130).
#pragma once

#include <atomic>
#include <string>

namespace jl2p::cli {

inline constexpr int kInterruptedExitCode = 130;  // 128 + SIGINT, as shells report it

// The error a command ends with when a signal stopped its motion: exit 130, "interrupted: the
// motion braked to a stop within the limits".
[[noreturn]] void throw_interrupted();
// The same for other work: exit 130, "interrupted: " + `what`.
[[noreturn]] void throw_interrupted(const std::string& what);

class StopOnSignal {
 public:
  StopOnSignal();   // installs the handlers
  ~StopOnSignal();  // restores the previous ones
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  static bool stop_requested();
  static const std::atomic<bool>& flag();
};

}  // namespace jl2p::cli
