// A progress bar for long work (training, dataset generation, batch retargeting).
//
// On a terminal it redraws one line in place, at most ten times a second:
//   synth [##########..........]  500/1000  50%  812/s  eta 0:01  seed 7
// Elsewhere (a log file, CI, a pipe) it prints a plain line at every tenth of the work and a
// last line when done, so logs stay readable. Nothing is shown when the log level is above info.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace jl2p {

enum class ProgressStyle { kAuto, kTerminal, kPlainLines };

class ProgressBar {
 public:
  // `total` is the number of steps, 0 when unknown. kAuto picks kTerminal when standard error
  // is a terminal. `out` defaults to standard error.
  ProgressBar(std::string label, std::size_t total, ProgressStyle style = ProgressStyle::kAuto,
              std::ostream* out = nullptr);
  // Finishes if not finished; when an exception is unwinding (the work failed) it prints no
  // last line and erases a terminal bar instead.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void advance(std::size_t steps = 1);
  // A better estimate of the total (work whose size shows as it goes).
  void set_total(std::size_t total);
  // Free text shown after the counts, e.g. "loss 0.182  T 8".
  void set_status(std::string status);
  // Prints the final line; later calls do nothing.
  void finish();

  std::size_t done() const { return done_; }

 private:
  using Clock = std::chrono::steady_clock;
  void draw_locked(bool final_line);
  std::string counts_text(double elapsed_s) const;

  std::string label_;
  std::size_t total_;
  bool terminal_;
  bool enabled_;
  std::ostream* out_;
  int uncaught_at_start_;  // std::uncaught_exceptions() when constructed
  std::mutex mutex_;
  std::size_t done_ = 0;
  std::string status_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_draw_{};
  std::size_t last_tenth_printed_ = 0;
  bool finished_ = false;
  bool drawn_ = false;  // a line is on the terminal
};

}  // namespace jl2p
