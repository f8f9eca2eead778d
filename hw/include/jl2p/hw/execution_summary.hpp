// What an execution did, in the lines `jl2p run` prints and the ROS node reports: the outcome,
// the peaks per joint against its limits, the commands the limits held back, the faults, and a
// warning when the drives were not confirmed off.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "jl2p/hw/trajectory_executor.hpp"

namespace jl2p::hw {

struct ExecutionSummary {
  std::string backend;
  ExecutionOutcome outcome = ExecutionOutcome::kCompleted;
  std::string message;
  double duration_s = 0.0;  // trajectory time executed (log span)
  long cycles = 0;
  std::vector<JointPeaks> joints;      // what the commands did, per hardware joint
  long limited_commands = 0;           // held back by the velocity/acceleration limits
  long position_clamped_commands = 0;  // the trajectory asked a position outside the limits
  std::vector<std::string> faults;     // events of kind retry and more severe, in order
  bool within_limits = true;           // every joint's peaks within its limits
  std::string deactivation_failure;    // ExecutionReport's: the drives may still be enabled
};

// The line an operator must see when a torque-off was not confirmed ("WARNING: the drives may
// still be enabled ..."), naming the backend and what failed.
std::string drives_may_be_enabled(const std::string& backend, const std::string& failure);

ExecutionSummary summarise(const ExecutionReport& report, const std::string& backend);

// `undriven`: joints of the planned motion that the hardware does not drive.
void print_execution_summary(std::ostream& out, const ExecutionSummary& summary,
                             const std::vector<std::string>& undriven = {});

}  // namespace jl2p::hw
