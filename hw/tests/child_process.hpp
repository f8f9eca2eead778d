// A helper program the tests start (socat, the pymodbus server): its output lines are read
// with a deadline, and it is terminated (by its own pid) when the object goes.
#pragma once

#include <sys/types.h>
#include <optional>
#include <string>
#include <vector>

namespace jl2p::hw::testing {

class ChildProcess {
 public:
  // Starts argv (looked up in PATH) with `stream` (1 stdout, 2 stderr) piped to us.
  // Returns nothing if the program cannot be started.
  static std::optional<ChildProcess> start(const std::vector<std::string>& argv, int stream);
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ~ChildProcess();

  // The next line of output, or nothing if none came within `timeout_s` or it ended.
  std::optional<std::string> read_line(double timeout_s);

 private:
  ChildProcess(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string pending_;
};

}  // namespace jl2p::hw::testing
