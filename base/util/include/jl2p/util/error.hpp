// Errors jl2p reports to its users, and the process exit codes they map to.
//
// Every failure a user can cause or meet ends in exactly one of these, whose what() is the
// whole one-line message: where (file:line:column, field) first, then what is wrong.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace jl2p {

// Exit codes of every jl2p program (documented in the README).
enum class ExitCode : int {
  kOk = 0,
  kRuntimeFailure = 1,  // the input was fine but the work failed (I/O, hardware fault, ...)
  kBadInput = 2,        // bad usage, or a bad input file, field or value
  kInterrupted = 130,   // stopped by Ctrl-C, SIGTERM or SIGHUP (128 + SIGINT, as shells say)
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode exit_code() const { return code_; }

 private:
  ExitCode code_;
};

// Bad usage or bad input. `where` names the culprit ("robot.yaml:12:5: joints[2].axis",
// "--seconds"); the message says what is wrong with it.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(ExitCode::kBadInput, message) {}
  InputError(const std::string& where, const std::string& message)
      : Error(ExitCode::kBadInput, where + ": " + message) {}
};

// The work itself failed: a write error, a servo that stopped answering, ...
class RuntimeError : public Error {
 public:
  explicit RuntimeError(const std::string& message) : Error(ExitCode::kRuntimeFailure, message) {}
  RuntimeError(const std::string& where, const std::string& message)
      : Error(ExitCode::kRuntimeFailure, where + ": " + message) {}
};

// The work stopped because a signal asked it to (jl2p/util/stop_signal.hpp): "interrupted...".
class Interrupted : public Error {
 public:
  explicit Interrupted(const std::string& message) : Error(ExitCode::kInterrupted, message) {}
};

// An error every process of a data-parallel training run (jl2p/training/data_parallel.hpp) met at
// the same point: the process that reports it (rank 0) prints the one line, the others end with
// the same exit code and print nothing.
class GroupError : public Error {
 public:
  GroupError(ExitCode code, const std::string& message, bool reported_here)
      : Error(code, message), reported_here_(reported_here) {}
  bool reported_here() const { return reported_here_; }

 private:
  bool reported_here_;
};

// "path: strerror(errno)" for a failed system call on a file, as a RuntimeError.
[[noreturn]] void throw_system_error(const std::filesystem::path& path, const std::string& action,
                                     int errno_value);

}  // namespace jl2p
