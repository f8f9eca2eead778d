#include "jl2p/retarget/amplitude_fit.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

namespace jl2p {
namespace {

// The largest factor (<= 1) by which column j of `path` must shrink at each frame to bring its
// finite-difference velocity and acceleration within `velocity` and `acceleration`.
Eigen::VectorXd needed_factor(const Eigen::MatrixXd& path, Eigen::Index j, double velocity,
                              double acceleration, double dt) {
  const Eigen::Index n = path.rows();
  Eigen::VectorXd factor = Eigen::VectorXd::Ones(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double before = path(std::max<Eigen::Index>(k - 1, 0), j);
    const double now = path(k, j);
    const double after = path(std::min(k + 1, n - 1), j);
    const double v = std::abs(after - before) / ((k == 0 || k == n - 1 ? 1.0 : 2.0) * dt);
    const double a = k == 0 || k == n - 1 ? 0.0 : std::abs(after - 2.0 * now + before) / (dt * dt);
    if (v > velocity) factor[k] = std::min(factor[k], velocity / v);
    if (a > acceleration) factor[k] = std::min(factor[k], acceleration / a);
  }
  return factor;
}

// The running minimum over [k - w, k + w] (a monotone deque: O(n)).
Eigen::VectorXd min_filter(const Eigen::VectorXd& x, Eigen::Index w) {
  const Eigen::Index n = x.size();
  Eigen::VectorXd out(n);
  std::deque<Eigen::Index> window;  // indices with increasing values
  Eigen::Index next = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    for (; next < n && next <= k + w; ++next) {
      while (!window.empty() && x[window.back()] >= x[next]) window.pop_back();
      window.push_back(next);
    }
    while (window.front() < k - w) window.pop_front();
    out[k] = x[window.front()];
  }
  return out;
}

// The mean over [k - w, k + w] clipped to the path. Of a min_filter with the same w, every term
// of the mean covers k, so the result never exceeds the unfiltered value at k.
Eigen::VectorXd box_mean(const Eigen::VectorXd& x, Eigen::Index w) {
  const Eigen::Index n = x.size();
  Eigen::VectorXd sums(n + 1);
  sums[0] = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) sums[k + 1] = sums[k] + x[k];
  Eigen::VectorXd out(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index lo = std::max<Eigen::Index>(k - w, 0);
    const Eigen::Index hi = std::min(k + w, n - 1);
    out[k] = (sums[hi + 1] - sums[lo]) / static_cast<double>(hi - lo + 1);
  }
  return out;
}

// Column j of p from q: about `centre` (a body joint) or by its increments (a travel joint).
void apply_amplitude(const Eigen::MatrixXd& q, const Eigen::MatrixXd& centre, bool incremental,
                     Eigen::Index j, const Eigen::VectorXd& amplitude, Eigen::MatrixXd& p) {
  const Eigen::Index n = q.rows();
  if (incremental) {
    p(0, j) = q(0, j);
    for (Eigen::Index k = 1; k < n; ++k)
      p(k, j) = p(k - 1, j) + amplitude[k] * (q(k, j) - q(k - 1, j));
  } else {
    for (Eigen::Index k = 0; k < n; ++k) {  // exactly q where the amplitude is kept
      p(k, j) =
          amplitude[k] < 1.0 ? centre(k, j) + amplitude[k] * (q(k, j) - centre(k, j)) : q(k, j);
    }
  }
}

// The need of the joint of `group` that needs most at each frame (`needs`: per joint, 1 outside
// keep_timing), then lowered where the fitted path still exceeds a limit (the amplitude's own
// change adds velocity: a'(k) (Q - c)); the group's joints of fit.path, fit.amplitude and
// fit.min_amplitude set.
void fit_group(const Eigen::MatrixXd& path, const Eigen::MatrixXd& needs,
               const std::vector<JointLimits>& limits, const Eigen::MatrixXd& centre,
               const std::vector<bool>& travel, const std::vector<bool>& keep_timing, double dt,
               Eigen::Index window, const AmplitudeFitOptions& options,
               const std::vector<Eigen::Index>& group, AmplitudeFit& fit) {
  const Eigen::Index n = path.rows();
  const auto need_of = [&](const Eigen::MatrixXd& p) {
    Eigen::VectorXd need = Eigen::VectorXd::Ones(n);
    for (const Eigen::Index j : group) {
      const JointLimits& limit = limits[static_cast<std::size_t>(j)];
      need = need.cwiseMin(needed_factor(p, j, options.limit_share * limit.velocity,
                                         options.limit_share * limit.acceleration, dt));
    }
    return need;
  };
  Eigen::VectorXd need = Eigen::VectorXd::Ones(n);
  for (const Eigen::Index j : group) need = need.cwiseMin(needs.col(j));
  if (group.empty() || need.minCoeff() >= 1.0) return;
  Eigen::VectorXd amplitude;
  for (int round = 0; round < options.rounds; ++round) {
    amplitude = box_mean(min_filter(need, window), window);
    for (const Eigen::Index j : group)
      apply_amplitude(path, centre, travel[static_cast<std::size_t>(j)], j, amplitude, fit.path);
    const Eigen::VectorXd excess = need_of(fit.path);
    if (excess.minCoeff() >= 1.0) break;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (keep_timing[static_cast<std::size_t>(k)]) need[k] *= excess[k];
    }
  }
  for (const Eigen::Index j : group) {
    fit.amplitude.col(j) = amplitude;
    fit.min_amplitude[static_cast<std::size_t>(j)] = amplitude.minCoeff();
  }
}

}  // namespace

bool AmplitudeFit::changed() const {
  return std::any_of(min_amplitude.begin(), min_amplitude.end(), [](double a) { return a < 1.0; });
}

AmplitudeFit fit_amplitude(const Eigen::MatrixXd& path, const std::vector<JointLimits>& limits,
                           const std::vector<bool>& travel, const std::vector<bool>& keep_timing,
                           double dt, const AmplitudeFitOptions& options) {
  const Eigen::Index n = path.rows();
  const Eigen::Index dof = path.cols();
  if (static_cast<Eigen::Index>(limits.size()) != dof ||
      static_cast<Eigen::Index>(travel.size()) != dof ||
      static_cast<Eigen::Index>(keep_timing.size()) != n) {
    throw std::invalid_argument("fit_amplitude: shapes do not match");
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("fit_amplitude: bad dt");
  if (!(options.limit_share > 0.0 && options.limit_share <= 1.0) || !(options.window_s > 0.0) ||
      options.rounds < 1) {
    throw std::invalid_argument("fit_amplitude: bad options");
  }
  AmplitudeFit fit;
  fit.path = path;
  fit.amplitude = Eigen::MatrixXd::Ones(n, dof);
  fit.min_amplitude.assign(static_cast<std::size_t>(dof), 1.0);
  if (n < 2) return fit;
  const auto window =
      std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::lround(options.window_s / dt)));
  // The centre the body joints swing about: their mean over the smoothing window.
  Eigen::MatrixXd centre(n, dof);
  for (Eigen::Index j = 0; j < dof; ++j) centre.col(j) = box_mean(path.col(j), window);
  // The body joints (the limbs, and a floating base's height, pitch and roll) share one
  // amplitude per frame, so the body's swing shrinks as a whole and keeps its shape. Each travel
  // joint keeps its own, so the robot keeps the person's pace over the floor unless the base itself
  // is too slow.
  std::vector<std::vector<Eigen::Index>> groups(1);
  for (Eigen::Index j = 0; j < dof; ++j) {
    if (travel[static_cast<std::size_t>(j)]) {
      groups.push_back({j});
    } else {
      groups.front().push_back(j);
    }
  }
  // Each joint's need on the human's path, 1 outside the kept frames.
  Eigen::MatrixXd needs(n, dof);
  for (Eigen::Index j = 0; j < dof; ++j) {
    const JointLimits& limit = limits[static_cast<std::size_t>(j)];
    needs.col(j) = needed_factor(path, j, options.limit_share * limit.velocity,
                                 options.limit_share * limit.acceleration, dt);
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!keep_timing[static_cast<std::size_t>(k)]) needs.row(k).setOnes();
  }
  // The joint that needed most, for reports (its group shares its amplitude).
  Eigen::Index frame = 0, joint = 0;
  if (needs.minCoeff(&frame, &joint) < 1.0) fit.limiting_joint = static_cast<int>(joint);
  for (const std::vector<Eigen::Index>& group : groups)
    fit_group(path, needs, limits, centre, travel, keep_timing, dt, window, options, group, fit);
  return fit;
}

}  // namespace jl2p
