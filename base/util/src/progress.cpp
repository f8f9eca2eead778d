#include "jl2p/util/progress.hpp"

#include <exception>

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "jl2p/util/log.hpp"

namespace jl2p {
namespace {

constexpr std::size_t kBarWidth = 20;
constexpr auto kMinRedrawInterval = std::chrono::milliseconds(100);

std::string format_duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  std::ostringstream text;
  text << s / 60 << ":" << (s % 60 < 10 ? "0" : "") << s % 60;
  return text.str();
}

}  // namespace

ProgressBar::ProgressBar(std::string label, std::size_t total, ProgressStyle style,
                         std::ostream* out)
    : label_(std::move(label)),
      total_(total),
      terminal_(style == ProgressStyle::kTerminal ||
                (style == ProgressStyle::kAuto && out == nullptr && ::isatty(STDERR_FILENO) != 0)),
      enabled_(log_enabled(LogLevel::kInfo)),
      out_(out != nullptr ? out : &std::cerr),
      uncaught_at_start_(std::uncaught_exceptions()) {}

ProgressBar::~ProgressBar() {
  if (std::uncaught_exceptions() > uncaught_at_start_) {
    // The work failed: its error is what the user should see, not a "done" line.
    const std::lock_guard lock(mutex_);
    if (enabled_ && terminal_ && drawn_) *out_ << "\r\033[K" << std::flush;  // erase the bar
    finished_ = true;
    return;
  }
  finish();
}

void ProgressBar::advance(std::size_t steps) {
  const std::lock_guard lock(mutex_);
  if (finished_) return;
  done_ += steps;
  if (!enabled_) return;
  if (terminal_) {
    const auto now = Clock::now();
    if (now - last_draw_ < kMinRedrawInterval) return;
    last_draw_ = now;
    draw_locked(false);
  } else if (total_ > 0) {
    const std::size_t tenth = std::min<std::size_t>(10, done_ * 10 / total_);
    if (tenth > last_tenth_printed_ && done_ < total_) {
      last_tenth_printed_ = tenth;
      draw_locked(false);
    }
  }
}

void ProgressBar::set_total(std::size_t total) {
  const std::lock_guard lock(mutex_);
  total_ = total;
}

void ProgressBar::set_status(std::string status) {
  const std::lock_guard lock(mutex_);
  status_ = std::move(status);
}

void ProgressBar::finish() {
  const std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (enabled_) draw_locked(true);
}

std::string ProgressBar::counts_text(double elapsed_s) const {
  std::ostringstream text;
  text << done_;
  if (total_ > 0) text << "/" << total_ << "  " << (100 * done_ / total_) << "%";
  const double rate = elapsed_s > 0 ? static_cast<double>(done_) / elapsed_s : 0.0;
  text.setf(std::ios::fixed);
  text.precision(rate < 10 ? 2 : 0);
  text << "  " << rate << "/s";
  return text.str();
}

void ProgressBar::draw_locked(bool final_line) {
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
  std::ostringstream line;
  line << label_;
  if (terminal_ && total_ > 0) {
    const std::size_t filled = std::min(kBarWidth, done_ * kBarWidth / total_);
    line << " [" << std::string(filled, '#') << std::string(kBarWidth - filled, '.') << "]";
  }
  line << "  " << counts_text(elapsed_s);
  if (final_line) {
    line << "  done in " << format_duration(elapsed_s);
  } else if (total_ > 0 && done_ > 0) {
    const double eta = elapsed_s * static_cast<double>(total_ - std::min(done_, total_)) /
                       static_cast<double>(done_);
    line << "  eta " << format_duration(eta);
  }
  if (!status_.empty()) line << "  " << status_;
  if (terminal_) {
    *out_ << "\r\033[K" << line.str() << (final_line ? "\n" : "") << std::flush;
    drawn_ = !final_line;
  } else {
    *out_ << line.str() << "\n" << std::flush;
  }
}

}  // namespace jl2p
