// Stopping on Ctrl-C (SIGINT), SIGTERM or SIGHUP without leaving anything half-done.
//
// A program calls end_on_signals() once at start. From then on a signal ends the process at
// once: the temporary files of the AtomicFiles still open are removed (so no half-written output
// is left), the program's one line goes to standard error and the exit code is 130 (128 +
// SIGINT, as shells report a Ctrl-C). Signals ignored on entry (nohup, a background job) stay
// ignored; SIGXFSZ (the file-size limit) is ignored so that the write fails with an error the
// writer reports instead of killing the process.
//
// Work that must wind down by itself (servos braking to rest, a training checkpoint) runs inside
// a StopScope: while one is open, the first signal only sets stop_requested(), which that work
// polls; the long loops it calls (resampling, file writing) honour it through stop_point(), which
// throws Interrupted. A second signal ends the process at once, as above. A broken pipe
// (SIGPIPE: the reader of standard output went away) ends the process as the signal says, or
// inside a StopScope is a request too (a motion brakes to rest instead of dying mid-way).
#pragma once

#include <atomic>
#include <string>

namespace jl2p {

// Installs the handlers. `message` (one line, newline included) is what standard error gets when
// a signal ends the process outside a StopScope.
void end_on_signals(const std::string& message);

// The program has decided how it ends (its error line is printed or about to be): a signal from
// now on still removes the temporaries, but ends the process with `exit_code` and no line of its
// own. (Under mpirun, the launcher ends the other ranks of a job whose rank failed: a rank that
// already reported its own error must not add "interrupted".)
void settle_exit_code(int exit_code);

class StopScope {
 public:
  StopScope();  // clears an earlier request; installs the handlers if end_on_signals was not called
  // The last scope to close ends its request (the work it asked to stop is over) and signals end
  // the process at once again.
  ~StopScope();
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;
};

// Whether a signal asked the work of the open StopScope to stop (the flag executors poll).
bool stop_requested();
const std::atomic<bool>& stop_flag();

// A point where long work honours a stop request: throws Interrupted("interrupted while " +
// `during`) if one was made. Cheap (one atomic load): loops call it every few thousand steps.
void stop_point(const char* during);

}  // namespace jl2p
