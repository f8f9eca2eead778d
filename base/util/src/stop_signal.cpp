#include "jl2p/util/stop_signal.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <cstring>

#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

std::atomic<bool> g_stop{false};
std::atomic<int> g_open_scopes{0};
std::atomic<bool> g_installed{false};
// The line written when a signal ends the process; set before the handlers are installed.
std::array<char, 256> g_message{};
std::atomic<std::size_t> g_message_length{0};
std::atomic<int> g_exit_code{static_cast<int>(ExitCode::kInterrupted)};

extern "C" void on_stop_signal(int) {
  // Inside a StopScope the first signal is a request; otherwise (or the second time) the end.
  if (g_open_scopes.load() > 0 && !g_stop.exchange(true)) return;
  remove_open_temporary_files();  // async-signal-safe: unlink only
  const std::size_t length = g_message_length.load();
  if (length > 0) [[maybe_unused]]
    const ssize_t written = ::write(STDERR_FILENO, g_message.data(), length);
  _exit(g_exit_code.load());
}

// A pipe reader that went away (`jl2p ... | head`) ends the process as the signal says, but
// without a temporary file left behind; inside a StopScope it is a stop request (a motion
// brakes to rest instead of dying with the drives on; the write itself fails with EPIPE).
extern "C" void on_broken_pipe(int signal_number) {
  if (g_open_scopes.load() > 0) {
    g_stop = true;
    return;
  }
  remove_open_temporary_files();
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

void install(int signal_number, void (*handler)(int)) {
  struct sigaction previous {};
  ::sigaction(signal_number, nullptr, &previous);
  if (previous.sa_handler == SIG_IGN) return;  // ignored on entry: stays so
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  ::sigaction(signal_number, &action, nullptr);
}

void install_handlers() {
  if (g_installed.exchange(true)) return;
  for (const int signal_number : kStopSignals) install(signal_number, on_stop_signal);
  install(SIGPIPE, on_broken_pipe);
  ::signal(SIGXFSZ, SIG_IGN);  // a write past `ulimit -f` fails with EFBIG, reported by its writer
}

}  // namespace

void end_on_signals(const std::string& message) {
  const std::size_t length = std::min(message.size(), g_message.size());
  std::memcpy(g_message.data(), message.data(), length);
  g_message_length = length;
  install_handlers();
}

void settle_exit_code(int exit_code) {
  g_message_length = 0;
  g_exit_code = exit_code;
}

StopScope::StopScope() {
  install_handlers();
  if (g_open_scopes.fetch_add(1) == 0) g_stop = false;
}

StopScope::~StopScope() {
  if (g_open_scopes.fetch_sub(1) == 1) g_stop = false;
}

bool stop_requested() {
  return g_stop.load(std::memory_order_relaxed);
}

const std::atomic<bool>& stop_flag() {
  return g_stop;
}

void stop_point(const char* during) {
  if (stop_requested()) throw Interrupted(std::string("interrupted while ") + during);
}

}  // namespace jl2p
