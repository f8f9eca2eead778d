// The simulated backend: mirrors position commands into joint states through velocity-limited
// first-order dynamics, with optional noise, latency and injected faults, all seeded.
//
// Per joint, while active, the true position p follows the command c as
//   dp/dt = clamp((c - p) / time_constant_s, -max_velocity, +max_velocity)
// solved exactly between events (so the result does not depend on how often read() is called).
// A command takes effect latency_s after it was written. read() reports p plus Gaussian noise of
// noise_stddev, and velocities dp/dt. Deactivated (torque off), the joints stay where they are.
// Units: radians (or metres), seconds. Time comes from the Clock given at construction, so a
// dry run on a ManualClock is deterministic.
#pragma once

#include <deque>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "jl2p/hw/clock.hpp"
#include "jl2p/hw/hardware_interface.hpp"
#include "jl2p/hw/sim_config.hpp"

namespace jl2p::hw {

class SimHardware final : public HardwareInterface {
 public:
  // Throws InputError if `config.joints` does not match the names or a parameter is invalid.
  SimHardware(std::vector<std::string> joint_names, SimConfig config, const Clock& clock);

  std::string describe() const override { return "sim"; }

  // Inspection for tests: the true (noise-free) positions and the command in force.
  const std::vector<double>& true_positions() const { return position_; }
  const std::vector<double>& active_command() const { return target_; }
  long read_count() const { return reads_; }

 protected:
  HardwareResult on_configure() override;
  HardwareResult on_activate() override;
  HardwareResult on_read(JointState& state) override;
  HardwareResult on_write(const std::vector<double>& positions) override;
  HardwareResult on_deactivate() override;

 private:
  struct PendingCommand {
    double apply_at_s;
    std::vector<double> positions;
  };
  // Brings the dynamics from last_update_s_ up to `time_s`, applying due pending commands.
  void advance_to(double time_s);
  void integrate(double dt_s);
  // The failure of an injected fault in force at the current call, if any.
  std::optional<HardwareResult> injected_failure(bool is_read);

  SimConfig config_;
  const Clock& clock_;
  std::mt19937_64 rng_;
  std::vector<double> position_;
  std::vector<double> target_;
  std::vector<double> velocity_;
  std::deque<PendingCommand> pending_;
  double last_update_s_ = 0.0;
  bool torque_on_ = false;
  long reads_ = 0;
  int transient_failures_ = 0;
  double drift_offset_ = 0.0;
};

}  // namespace jl2p::hw
