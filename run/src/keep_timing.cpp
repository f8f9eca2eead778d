#include "jl2p/run/keep_timing.hpp"

namespace jl2p::run {

bool keeps_timing(const Clause& planned, const Clause& stated) {
  if (planned.action == Action::kJog || planned.action == Action::kRun) return true;
  if (planned.action == Action::kWalk && stated.speed != Speed::kNone) return true;
  // A stated duration is what was asked, unless a count is too: made smaller, steps and waves
  // can become too small to count, and slowed down they are all still there.
  return stated.duration_s > 0 && stated.count == 0;
}

std::vector<TimeSpan> keep_timing_spans(const model::MotionPlan& plan, double motion_seconds) {
  std::vector<TimeSpan> spans;
  const double factor = plan.duration_s > 0 ? motion_seconds / plan.duration_s : 1.0;
  for (const model::PlannedClause& c : plan.clauses) {
    if (keeps_timing(c.clause, c.stated)) spans.push_back({c.start_s * factor, c.end_s * factor});
  }
  return spans;
}

}  // namespace jl2p::run
