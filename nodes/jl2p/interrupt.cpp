#include "interrupt.hpp"

#include <unistd.h>
#include <csignal>

#include "jl2p/util/error.hpp"

namespace jl2p::cli {
namespace {

std::atomic<bool> g_stop{false};
struct sigaction g_previous_int {};
struct sigaction g_previous_term {};
struct sigaction g_previous_hup {};

extern "C" void on_stop_signal(int) {
  if (g_stop.exchange(true)) _exit(kInterruptedExitCode);  // the second signal: the user insists
}

}  // namespace

StopOnSignal::StopOnSignal() {
  g_stop = false;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
  sigaction(SIGHUP, &action, &g_previous_hup);  // a dropped SSH session stops as Ctrl-C does
}

StopOnSignal::~StopOnSignal() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
  sigaction(SIGHUP, &g_previous_hup, nullptr);
}

[[noreturn]] void throw_interrupted() {
  throw_interrupted("the motion braked to a stop within the limits");
}

[[noreturn]] void throw_interrupted(const std::string& what) {
  throw Error(static_cast<ExitCode>(kInterruptedExitCode), "interrupted: " + what);
}

bool StopOnSignal::stop_requested() {
  return g_stop.load();
}
const std::atomic<bool>& StopOnSignal::flag() {
  return g_stop;
}

}  // namespace jl2p::cli
