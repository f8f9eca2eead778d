#include "jl2p/retarget/retarget.hpp"

#include <algorithm>
#include <cmath>

#include "jl2p/retarget/resample.hpp"

namespace jl2p {

RetargetResult retarget_motion(const Mapping& mapping, const Motion& motion,
                               const std::string& source, const RetargetOptions& options) {
  RetargetResult result;
  result.mapped = map_motion(mapping, motion, source);
  IkSolver solver(*mapping.model, mapping.ik_targets, mapping.ik);
  IkTrajectoryOptions trajectory_options = mapping.trajectory;
  trajectory_options.start_pose = options.start_pose;
  trajectory_options.on_frame = options.on_frame;
  const double dt = 1.0 / motion.fps();
  result.ik = solve_ik_trajectory(solver, result.mapped.desired, dt, trajectory_options);
  if (options.rate_hz > 0.0 && std::abs(options.rate_hz - motion.fps()) > 1e-9 * motion.fps()) {
    result.trajectory = resample_within_limits(result.ik.trajectory, options.rate_hz);
  } else {
    result.trajectory = result.ik.trajectory;
  }
  return result;
}

std::vector<double> sorted_position_errors_mm(const Mapping& mapping,
                                              const IkTrajectoryResult& ik) {
  std::vector<double> errors;
  for (const IkFrameReport& frame : ik.frames) {
    for (std::size_t t = 0; t < frame.target_errors.size(); ++t) {
      if (mapping.ik_targets[t].kind == IkTargetKind::kPosition)
        errors.push_back(frame.target_errors[t]);
    }
  }
  std::sort(errors.begin(), errors.end());
  return errors;
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double at = std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (at - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace jl2p
