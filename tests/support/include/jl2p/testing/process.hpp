// Running a program the way a user would, for tests of the command-line tools.
#pragma once

#include <string>
#include <vector>

namespace jl2p::testing {

struct ProcessResult {
  int exit_code = -1;  // 128 + signal number when killed by a signal
  std::string out;     // standard output
  std::string err;     // standard error
};

// Runs argv[0] with the arguments, feeding `input` on standard input; waits for it to end.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& input = {});

// Like run_process (nothing on standard input), and sends `signal` to the program `delay_s`
// seconds after its standard output first contains `ready`: an interruption at a known point
// of its work, however slowly a loaded machine starts it.
ProcessResult run_process_and_signal(const std::vector<std::string>& argv, const std::string& ready,
                                     int signal, double delay_s);

}  // namespace jl2p::testing
