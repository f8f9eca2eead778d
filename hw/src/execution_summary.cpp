#include "jl2p/hw/execution_summary.hpp"

#include "jl2p/util/text.hpp"

namespace jl2p::hw {

ExecutionSummary summarise(const ExecutionReport& report, const std::string& backend) {
  ExecutionSummary s;
  s.backend = backend;
  s.outcome = report.outcome;
  s.message = report.message;
  s.cycles = report.cycles;
  s.duration_s = report.last_time_s;
  s.joints = report.joints;
  s.limited_commands = report.limited_commands;
  s.position_clamped_commands = report.position_clamped_commands;
  s.within_limits = report.within_limits();
  s.deactivation_failure = report.deactivation_failure;
  for (const ExecutionEvent& e : report.events) {
    if (static_cast<int>(e.kind) >= static_cast<int>(EventKind::kRetry) &&
        e.kind != EventKind::kCompleted && e.kind != EventKind::kStopped) {
      s.faults.push_back("t=" + format_fixed(e.time_s, 3) + " s " + to_string(e.kind) + ": " +
                         e.message);
    }
  }
  return s;
}

void print_execution_summary(std::ostream& out, const ExecutionSummary& s,
                             const std::vector<std::string>& undriven) {
  out << "executed on " << s.backend << ": " << to_string(s.outcome) << ": " << s.message << "\n"
      << "duration: " << format_fixed(s.duration_s, 2) << " s (" << s.cycles
      << " cycles), joints: " << s.joints.size()
      << (undriven.empty() ? "" : " (not driven: " + join(undriven) + ")") << "\n";
  print_joint_peaks(out, s.joints);
  out << "within velocity and acceleration limits: " << (s.within_limits ? "yes" : "NO")
      << "; commands limited: " << s.limited_commands
      << ", position-clamped: " << s.position_clamped_commands
      << "; faults: " << (s.faults.empty() ? "none" : std::to_string(s.faults.size())) << "\n";
  for (const auto& f : s.faults) out << "  " << f << "\n";
  if (!s.deactivation_failure.empty())
    out << drives_may_be_enabled(s.backend, s.deactivation_failure) << "\n";
}

std::string drives_may_be_enabled(const std::string& backend, const std::string& failure) {
  return "WARNING: the drives of " + backend +
         " may still be enabled: the torque-off was not confirmed (" + failure +
         "); check the robot before approaching it";
}

}  // namespace jl2p::hw
