// A backend behind a lock, for a session whose executor (one thread) and joint-state readers
// (another: the ROS node's /joint_states publisher) share the hardware. While an execution
// runs only the executor calls the backend (the lifecycle state it changes is not guarded by
// the backend) and latest() answers from the executor's last read.
#pragma once

#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "jl2p/hw/hardware_interface.hpp"

namespace jl2p::hw {

class SharedHardware final : public HardwareInterface {
 public:
  explicit SharedHardware(HardwareInterface& inner);
  std::string describe() const override { return inner_.describe(); }
  std::vector<std::string> take_notices() override;
  int attempts_per_call() const override { return inner_.attempts_per_call(); }

  void set_executing(bool executing);
  // The latest successful read while executing, else a fresh read.
  HardwareResult latest(JointState& state);

 protected:
  HardwareResult on_configure() override;
  HardwareResult on_activate() override;
  HardwareResult on_read(JointState& state) override;
  HardwareResult on_write(const std::vector<double>& positions) override;
  HardwareResult on_deactivate() override;

 private:
  template <typename Call>
  auto locked(Call&& call) -> std::invoke_result_t<Call&> {
    const std::lock_guard lock(mutex_);
    return call();
  }

  HardwareInterface& inner_;
  std::recursive_mutex mutex_;  // recursive: latest() reads through on_read under the lock
  bool executing_ = false;
  JointState last_;
  bool have_last_ = false;
};

}  // namespace jl2p::hw
