// A test decorator: forwards every call to a real backend and records every command written,
// so that tests can check what actually reached the hardware.
#pragma once

#include <functional>
#include <vector>

#include "jl2p/hw/hardware_interface.hpp"

namespace jl2p::hw::testing {

class RecordingHardware final : public HardwareInterface {
 public:
  explicit RecordingHardware(HardwareInterface& inner)
      : HardwareInterface(inner.joint_names()), inner_(inner) {}
  std::string describe() const override { return inner_.describe(); }
  std::vector<std::string> take_notices() override { return inner_.take_notices(); }
  int attempts_per_call() const override { return inner_.attempts_per_call(); }

  std::vector<std::vector<double>> writes;  // every command, in order
  // Called after each write with the number of writes so far (to inject a fault mid-run).
  std::function<void(std::size_t)> after_write;
  int activations = 0;
  int deactivations = 0;

 protected:
  HardwareResult on_configure() override { return inner_.configure(); }
  HardwareResult on_activate() override {
    ++activations;
    return inner_.activate();
  }
  HardwareResult on_read(JointState& state) override { return inner_.read(state); }
  HardwareResult on_write(const std::vector<double>& positions) override {
    writes.push_back(positions);
    HardwareResult result = inner_.write(positions);
    if (after_write) after_write(writes.size());
    return result;
  }
  HardwareResult on_deactivate() override {
    ++deactivations;
    return inner_.deactivate();
  }

 private:
  HardwareInterface& inner_;
};

}  // namespace jl2p::hw::testing
