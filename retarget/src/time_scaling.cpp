#include "jl2p/retarget/time_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace jl2p {
namespace {

constexpr int kBisectionSteps = 60;

// The constraints of one grid point: the bounds they put on u = s-ddot for a given x = s-dot^2
// (acceleration rows with q'_j != 0), and the cap they put on x itself.
struct GridPoint {
  Eigen::VectorXd first;   // q'(s), per joint
  Eigen::VectorXd second;  // q''(s), per joint
  double x_cap = 0.0;      // velocity limits, the human's pace, rows with q'_j = 0
};

struct UBounds {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

UBounds acceleration_bounds(const GridPoint& g, const std::vector<double>& accel, double x) {
  UBounds b;
  for (Eigen::Index j = 0; j < g.first.size(); ++j) {
    const double d = g.first[j];
    if (d == 0.0) continue;
    const double a = accel[static_cast<std::size_t>(j)];
    const double lo = (-a - g.second[j] * x) / d;
    const double hi = (a - g.second[j] * x) / d;
    b.lower = std::max(b.lower, std::min(lo, hi));
    b.upper = std::min(b.upper, std::max(lo, hi));
  }
  return b;
}

// Is there a u at grid point g with the next x = x + 2u in [0, next_max]?
bool feasible(const GridPoint& g, const std::vector<double>& accel, double x, double next_max) {
  UBounds b = acceleration_bounds(g, accel, x);
  b.lower = std::max(b.lower, -x / 2.0);
  b.upper = std::min(b.upper, (next_max - x) / 2.0);
  return b.lower <= b.upper;
}

}  // namespace

double TimeScaling::frame_at(double t) const {
  if (frame_times.empty() || t <= 0.0) return 0.0;
  const auto last = frame_times.size() - 1;
  if (t >= frame_times.back()) return static_cast<double>(last);
  const auto next = static_cast<std::size_t>(
      std::upper_bound(frame_times.begin(), frame_times.end(), t) - frame_times.begin());
  const std::size_t i = next - 1;
  const double into = t - frame_times[i];
  const double span = frame_times[next] - frame_times[i];
  const double v0 = speeds[i];
  const double v1 = speeds[next];
  // Constant s-ddot: s = v0 t + (v1 - v0) t^2 / (2 span) reaches 1 at `span` exactly when
  // span = 2 / (v0 + v1); a segment stretched to max_slowdown is crossed at constant speed.
  double fraction = std::abs(span * (v0 + v1) - 2.0) < 1e-9
                        ? v0 * into + (v1 - v0) * into * into / (2.0 * span)
                        : into / span;
  fraction = std::clamp(fraction, 0.0, 1.0);
  return static_cast<double>(i) + fraction;
}

TimeScaling time_scale_path(const Eigen::MatrixXd& path, const std::vector<JointLimits>& limits,
                            double dt, const TimeScalingOptions& options) {
  const Eigen::Index n = path.rows();
  const Eigen::Index dof = path.cols();
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("time_scale_path: bad dt");
  if (static_cast<Eigen::Index>(limits.size()) != dof)
    throw std::invalid_argument("time_scale_path: one limit per joint expected");
  if (!(options.limit_share > 0.0 && options.limit_share <= 1.0) || !(options.max_slowdown >= 1.0))
    throw std::invalid_argument("time_scale_path: bad options");
  TimeScaling scaling;
  if (n == 0) return scaling;
  const double pace = 1.0 / dt;  // frames per second at the human's timing
  std::vector<double> velocity(static_cast<std::size_t>(dof));
  std::vector<double> accel(static_cast<std::size_t>(dof));
  for (Eigen::Index j = 0; j < dof; ++j) {
    velocity[static_cast<std::size_t>(j)] =
        limits[static_cast<std::size_t>(j)].velocity * options.limit_share;
    accel[static_cast<std::size_t>(j)] =
        limits[static_cast<std::size_t>(j)].acceleration * options.limit_share;
  }

  std::vector<GridPoint> grid(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    GridPoint& g = grid[static_cast<std::size_t>(i)];
    const Eigen::Index prev = std::max<Eigen::Index>(i - 1, 0);
    const Eigen::Index next = std::min<Eigen::Index>(i + 1, n - 1);
    g.first = next > prev ? Eigen::VectorXd((path.row(next) - path.row(prev)).transpose() /
                                            static_cast<double>(next - prev))
                          : Eigen::VectorXd::Zero(dof);
    // q'' at the ends: that of the nearest interior point.
    const Eigen::Index mid = std::clamp<Eigen::Index>(i, 1, std::max<Eigen::Index>(n - 2, 1));
    g.second = n >= 3
                   ? Eigen::VectorXd(
                         (path.row(mid + 1) - 2.0 * path.row(mid) + path.row(mid - 1)).transpose())
                   : Eigen::VectorXd::Zero(dof);
    g.x_cap = pace * pace;
    for (Eigen::Index j = 0; j < dof; ++j) {
      const double d = std::abs(g.first[j]);
      const double v = velocity[static_cast<std::size_t>(j)];
      if (d > 0.0) g.x_cap = std::min(g.x_cap, (v / d) * (v / d));
      if (d == 0.0 && g.second[j] != 0.0)
        g.x_cap = std::min(g.x_cap, accel[static_cast<std::size_t>(j)] / std::abs(g.second[j]));
    }
  }

  // Backward pass: the largest x at each point from which the rest of the path stays feasible.
  std::vector<double> x_max(static_cast<std::size_t>(n));
  x_max.back() = grid.back().x_cap;
  for (Eigen::Index i = n - 2; i >= 0; --i) {
    const GridPoint& g = grid[static_cast<std::size_t>(i)];
    const double next_max = x_max[static_cast<std::size_t>(i + 1)];
    double lo = 0.0;
    double hi = g.x_cap;
    if (feasible(g, accel, hi, next_max)) {
      lo = hi;
    } else {
      for (int step = 0; step < kBisectionSteps; ++step) {
        const double mid = 0.5 * (lo + hi);
        (feasible(g, accel, mid, next_max) ? lo : hi) = mid;
      }
    }
    x_max[static_cast<std::size_t>(i)] = lo;
  }

  // Forward pass: the fastest start, then the largest feasible acceleration at every point.
  std::vector<double> x(static_cast<std::size_t>(n));
  x[0] = x_max[0];
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const GridPoint& g = grid[static_cast<std::size_t>(i)];
    const double xi = x[static_cast<std::size_t>(i)];
    const double next_max = x_max[static_cast<std::size_t>(i + 1)];
    const UBounds b = acceleration_bounds(g, accel, xi);
    const double u = std::min(b.upper, (next_max - xi) / 2.0);
    x[static_cast<std::size_t>(i + 1)] = std::clamp(xi + 2.0 * u, 0.0, next_max);
  }

  scaling.frame_times.assign(static_cast<std::size_t>(n), 0.0);
  scaling.speeds.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    scaling.speeds[static_cast<std::size_t>(i)] = std::sqrt(x[static_cast<std::size_t>(i)]);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const double sum = scaling.speeds[static_cast<std::size_t>(i)] +
                       scaling.speeds[static_cast<std::size_t>(i + 1)];
    // At least dt (x <= pace^2); at most max_slowdown dt (a point the limits stop the path at).
    const double span = sum > 0.0 ? std::clamp(2.0 / sum, dt, options.max_slowdown * dt)
                                  : options.max_slowdown * dt;
    scaling.frame_times[static_cast<std::size_t>(i + 1)] =
        scaling.frame_times[static_cast<std::size_t>(i)] + span;
  }
  return scaling;
}

IkTargetFrames resample_targets(const IkTargetFrames& targets,
                                const std::vector<IkTargetKind>& kinds, const TimeScaling& scaling,
                                double dt) {
  const Eigen::Index n = targets.rows();
  if (static_cast<Eigen::Index>(scaling.frame_times.size()) != n ||
      targets.cols() != 3 * static_cast<Eigen::Index>(kinds.size())) {
    throw std::invalid_argument("resample_targets: shapes do not match");
  }
  const double duration = scaling.duration_s();
  const auto samples = static_cast<Eigen::Index>(std::llround(std::ceil(duration / dt - 1e-9))) + 1;
  IkTargetFrames out(samples, targets.cols());
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double s = scaling.frame_at(std::min(static_cast<double>(k) * dt, duration));
    const auto i = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::floor(s)), n - 1);
    const double f = s - static_cast<double>(i);
    const Eigen::Index i0 = std::max<Eigen::Index>(i - 1, 0);
    const Eigen::Index i2 = std::min<Eigen::Index>(i + 1, n - 1);
    const Eigen::Index i3 = std::min<Eigen::Index>(i + 2, n - 1);
    // Catmull-Rom through rows i0, i, i2, i3 at fraction f of the segment i -> i2.
    const double f2 = f * f;
    const double f3 = f2 * f;
    out.row(k) =
        0.5 *
        ((2.0 * targets.row(i)) + (-targets.row(i0) + targets.row(i2)) * f +
         (2.0 * targets.row(i0) - 5.0 * targets.row(i) + 4.0 * targets.row(i2) - targets.row(i3)) *
             f2 +
         (-targets.row(i0) + 3.0 * targets.row(i) - 3.0 * targets.row(i2) + targets.row(i3)) * f3);
    for (std::size_t t = 0; t < kinds.size(); ++t) {
      if (kinds[t] != IkTargetKind::kDirection) continue;
      auto v = out.block<1, 3>(k, static_cast<Eigen::Index>(3 * t));
      const double norm = v.norm();
      if (norm > 1e-12)
        v /= norm;
      else
        v = targets.block<1, 3>(i, static_cast<Eigen::Index>(3 * t));
    }
  }
  return out;
}

}  // namespace jl2p
