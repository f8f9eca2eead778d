// The time base of the control loop and of the simulated hardware.
//
// SteadyClock is wall time (CLOCK_MONOTONIC) for real runs. ManualClock only moves when the
// loop sleeps, so a dry run on sim is deterministic and runs as fast as the CPU allows.
// Units: seconds since the clock's own epoch.
#pragma once

namespace jl2p::hw {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() const = 0;
  // Returns at (or after) `deadline_s`; returns at once if it has passed.
  virtual void sleep_until_s(double deadline_s) = 0;
};

class SteadyClock final : public Clock {
 public:
  double now_s() const override;
  void sleep_until_s(double deadline_s) override;  // clock_nanosleep(TIMER_ABSTIME)
};

class ManualClock final : public Clock {
 public:
  explicit ManualClock(double start_s = 0.0) : now_(start_s) {}
  double now_s() const override { return now_; }
  void sleep_until_s(double deadline_s) override {
    if (deadline_s > now_) now_ = deadline_s;
  }
  void advance_s(double seconds) { now_ += seconds; }

 private:
  double now_;
};

}  // namespace jl2p::hw
