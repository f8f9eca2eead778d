#include "jl2p/hw/clock.hpp"

#include <cerrno>
#include <cmath>
#include <ctime>

namespace jl2p::hw {

double SteadyClock::now_s() const {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void SteadyClock::sleep_until_s(double deadline_s) {
  double whole = 0.0;
  const double fraction = std::modf(deadline_s, &whole);
  timespec deadline{};
  deadline.tv_sec = static_cast<time_t>(whole);
  deadline.tv_nsec = static_cast<long>(fraction * 1e9);
  if (deadline.tv_nsec >= 1000000000L) {
    deadline.tv_sec += 1;
    deadline.tv_nsec -= 1000000000L;
  }
  // clock_nanosleep returns EINTR when a signal arrives; sleep on until the deadline.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

}  // namespace jl2p::hw
