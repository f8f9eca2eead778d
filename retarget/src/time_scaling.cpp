#include "jl2p/retarget/time_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace jl2p {
namespace {

constexpr int kBisectionSteps = 60;
constexpr double kStep = 1.0 / kTimeScalingSubsteps;  // ds between grid points, frames

// The constraints of one grid point: the path's derivatives there and the cap they and the
// human's pace put on x = s-dot^2 directly.
struct GridPoint {
  Eigen::VectorXd first;   // q'(s), per joint
  Eigen::VectorXd second;  // q''(s), per joint
  double x_cap = 0.0;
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

// Is there a u at grid point g with the next x = x + 2 u ds in [0, next_max]?
bool feasible(const GridPoint& g, const std::vector<double>& accel, double x, double next_max) {
  UBounds b = acceleration_bounds(g, accel, x);
  b.lower = std::max(b.lower, -x / (2.0 * kStep));
  b.upper = std::min(b.upper, (next_max - x) / (2.0 * kStep));
  return b.lower <= b.upper;
}

// Rows i-1, i, i+1, i+2 of `rows`: the Catmull-Rom segment i -> i+1. Beyond the ends the rows
// are extrapolated linearly, so that the path neither stops nor bends at its first and last
// frame for want of a neighbour (a one-frame path stands still).
struct Segment {
  Eigen::RowVectorXd p0, p1, p2, p3;
};
template <typename Rows>
Segment segment_of(const Rows& rows, Eigen::Index i) {
  const Eigen::Index last = rows.rows() - 1;
  const auto row = [&](Eigen::Index k) -> Eigen::RowVectorXd {
    if (last == 0) return rows.row(0);
    if (k < 0) return 2.0 * rows.row(0) - rows.row(1);
    if (k > last) return 2.0 * rows.row(last) - rows.row(last - 1);
    return rows.row(k);
  };
  return {row(i - 1), row(std::min(i, last)), row(std::min(i + 1, last)), row(i + 2)};
}

// The spline and its first two derivatives at fraction f of a segment (per frame, per frame^2).
Eigen::RowVectorXd spline_at(const Segment& s, double f) {
  return 0.5 * (2.0 * s.p1 + (-s.p0 + s.p2) * f +
                (2.0 * s.p0 - 5.0 * s.p1 + 4.0 * s.p2 - s.p3) * (f * f) +
                (-s.p0 + 3.0 * s.p1 - 3.0 * s.p2 + s.p3) * (f * f * f));
}
Eigen::RowVectorXd spline_slope(const Segment& s, double f) {
  return 0.5 * ((-s.p0 + s.p2) + 2.0 * (2.0 * s.p0 - 5.0 * s.p1 + 4.0 * s.p2 - s.p3) * f +
                3.0 * (-s.p0 + 3.0 * s.p1 - 3.0 * s.p2 + s.p3) * (f * f));
}
Eigen::RowVectorXd spline_curvature(const Segment& s, double f) {
  return 0.5 * (2.0 * (2.0 * s.p0 - 5.0 * s.p1 + 4.0 * s.p2 - s.p3) +
                6.0 * (-s.p0 + 3.0 * s.p1 - 3.0 * s.p2 + s.p3) * f);
}

}  // namespace

double TimeScaling::frame_at(double t) const {
  if (grid_times.empty() || t <= 0.0) return 0.0;
  const auto last = grid_times.size() - 1;
  if (t >= grid_times.back()) return static_cast<double>(last) * kStep;
  const auto next = static_cast<std::size_t>(
      std::upper_bound(grid_times.begin(), grid_times.end(), t) - grid_times.begin());
  const std::size_t g = next - 1;
  const double into = t - grid_times[g];
  const double span = grid_times[next] - grid_times[g];
  const double v0 = grid_speeds[g];
  const double v1 = grid_speeds[next];
  // Constant s-ddot: ds = v0 t + (v1 - v0) t^2 / (2 span) reaches the step at `span` exactly
  // when span = 2 step / (v0 + v1); a step stretched to max_slowdown is crossed at constant speed.
  double ds = std::abs(span * (v0 + v1) - 2.0 * kStep) < 1e-9 * kStep
                  ? v0 * into + (v1 - v0) * into * into / (2.0 * span)
                  : kStep * into / span;
  ds = std::clamp(ds, 0.0, kStep);
  return static_cast<double>(g) * kStep + ds;
}

namespace {

// Per joint: the velocity and acceleration limits times the share the scaling may use.
struct ScaledLimits {
  std::vector<double> velocity;
  std::vector<double> accel;
};

ScaledLimits scaled_limits(const std::vector<JointLimits>& limits, double share) {
  const auto dof = static_cast<Eigen::Index>(limits.size());
  ScaledLimits out;
  out.velocity.resize(static_cast<std::size_t>(dof));
  out.accel.resize(static_cast<std::size_t>(dof));
  for (Eigen::Index j = 0; j < dof; ++j) {
    out.velocity[static_cast<std::size_t>(j)] =
        limits[static_cast<std::size_t>(j)].velocity * share;
    out.accel[static_cast<std::size_t>(j)] =
        limits[static_cast<std::size_t>(j)].acceleration * share;
  }
  return out;
}

// The grid over the path's spline (kTimeScalingSubsteps points per frame, the path at least one
// frame): its derivatives at each point and the cap the limits and the pace (frames per second)
// put on x there. keep_pace: empty, or per frame as TimeScalingOptions::keep_pace.
std::vector<GridPoint> path_grid(const Eigen::MatrixXd& path, const ScaledLimits& limits,
                                 double pace, const std::vector<bool>& keep_pace) {
  const Eigen::Index n = path.rows();
  const Eigen::Index dof = path.cols();
  const auto points = static_cast<std::size_t>((n - 1) * kTimeScalingSubsteps + 1);
  std::vector<GridPoint> grid(points);
  for (std::size_t g = 0; g < points; ++g) {
    const auto frame = static_cast<Eigen::Index>(g / kTimeScalingSubsteps);
    const double f = static_cast<double>(g % kTimeScalingSubsteps) * kStep;
    // The last point ends the last segment (f = 1) rather than starting a new one.
    const bool end = frame == n - 1 && n > 1;
    const Segment s = segment_of(path, end ? frame - 1 : frame);
    GridPoint& p = grid[g];
    p.first = spline_slope(s, end ? 1.0 : f).transpose();
    p.second = spline_curvature(s, end ? 1.0 : f).transpose();
    p.x_cap = pace * pace;
    // A point of a kept frame (and the segment from it) has no constraint but the pace.
    if (!keep_pace.empty() && keep_pace[static_cast<std::size_t>(frame)]) {
      p.first.setZero();
      p.second.setZero();
      continue;
    }
    for (Eigen::Index j = 0; j < dof; ++j) {
      const double d = std::abs(p.first[j]);
      const double v = limits.velocity[static_cast<std::size_t>(j)];
      if (d > 0.0) p.x_cap = std::min(p.x_cap, (v / d) * (v / d));
      if (d == 0.0 && p.second[j] != 0.0)
        p.x_cap =
            std::min(p.x_cap, limits.accel[static_cast<std::size_t>(j)] / std::abs(p.second[j]));
    }
  }
  return grid;
}

// Backward pass: the largest x at each point from which the rest of the path stays feasible.
std::vector<double> largest_feasible_x(const std::vector<GridPoint>& grid,
                                       const std::vector<double>& accel) {
  const std::size_t points = grid.size();
  std::vector<double> x_max(points);
  x_max.back() = grid.back().x_cap;
  for (std::size_t g = points - 1; g-- > 0;) {
    const GridPoint& p = grid[g];
    const double next_max = x_max[g + 1];
    double lo = 0.0;
    double hi = p.x_cap;
    if (feasible(p, accel, hi, next_max)) {
      lo = hi;
    } else {
      for (int step = 0; step < kBisectionSteps; ++step) {
        const double mid = 0.5 * (lo + hi);
        (feasible(p, accel, mid, next_max) ? lo : hi) = mid;
      }
    }
    x_max[g] = lo;
  }
  return x_max;
}

// Forward pass: the fastest start, then the largest feasible acceleration at every point.
std::vector<double> fastest_x(const std::vector<GridPoint>& grid, const std::vector<double>& accel,
                              const std::vector<double>& x_max) {
  const std::size_t points = grid.size();
  std::vector<double> x(points);
  x[0] = x_max[0];
  for (std::size_t g = 0; g + 1 < points; ++g) {
    const UBounds b = acceleration_bounds(grid[g], accel, x[g]);
    const double u = std::min(b.upper, (x_max[g + 1] - x[g]) / (2.0 * kStep));
    x[g + 1] = std::clamp(x[g] + 2.0 * kStep * u, 0.0, x_max[g + 1]);
  }
  return x;
}

// The scaling's speeds and times from x = s-dot^2 at each grid point (frames dt apart).
void set_grid_times(const std::vector<double>& x, double dt, double max_slowdown,
                    TimeScaling& scaling) {
  const std::size_t points = x.size();
  scaling.grid_times.assign(points, 0.0);
  scaling.grid_speeds.resize(points);
  for (std::size_t g = 0; g < points; ++g) scaling.grid_speeds[g] = std::sqrt(x[g]);
  for (std::size_t g = 0; g + 1 < points; ++g) {
    const double sum = scaling.grid_speeds[g] + scaling.grid_speeds[g + 1];
    // At least the human's time (x <= pace^2); at most max_slowdown times it (a point the
    // limits stop the path at).
    const double fastest = kStep * dt;
    const double slowest = max_slowdown * kStep * dt;
    const double span = sum > 0.0 ? std::clamp(2.0 * kStep / sum, fastest, slowest) : slowest;
    scaling.grid_times[g + 1] = scaling.grid_times[g] + span;
  }
  for (std::size_t g = 0; g < points; g += kTimeScalingSubsteps)
    scaling.frame_times.push_back(scaling.grid_times[g]);
}

}  // namespace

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
  const ScaledLimits scaled = scaled_limits(limits, options.limit_share);

  if (!options.keep_pace.empty() && static_cast<Eigen::Index>(options.keep_pace.size()) != n)
    throw std::invalid_argument("time_scale_path: one keep_pace entry per frame expected");
  const std::vector<GridPoint> grid = path_grid(path, scaled, pace, options.keep_pace);
  const std::vector<double> x_max = largest_feasible_x(grid, scaled.accel);
  const std::vector<double> x = fastest_x(grid, scaled.accel, x_max);
  set_grid_times(x, dt, options.max_slowdown, scaling);
  return scaling;
}

IkTargetFrames resample_targets(const IkTargetFrames& targets,
                                const std::vector<IkTargetKind>& kinds, const TimeScaling& scaling,
                                double dt) {
  const Eigen::Index n = targets.rows();
  if (n == 0 || static_cast<Eigen::Index>(scaling.frame_times.size()) != n ||
      targets.cols() != 3 * static_cast<Eigen::Index>(kinds.size())) {
    throw std::invalid_argument("resample_targets: shapes do not match");
  }
  const double duration = scaling.duration_s();
  // Whole steps of dt: the scaled motion is stretched by less than a step to end on one (so the
  // last step is as long as the others), never sped up.
  const auto steps = static_cast<Eigen::Index>(std::ceil(duration / dt - 1e-9));
  const double stretch = steps > 0 ? duration / (static_cast<double>(steps) * dt) : 1.0;
  IkTargetFrames out(steps + 1, targets.cols());
  for (Eigen::Index k = 0; k <= steps; ++k) {
    const double s = scaling.frame_at(std::min(static_cast<double>(k) * dt * stretch, duration));
    const auto i = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::floor(s)), n - 1);
    out.row(k) = spline_at(segment_of(targets, i), s - static_cast<double>(i));
    for (std::size_t t = 0; t < kinds.size(); ++t) {
      if (kinds[t] != IkTargetKind::kDirection) continue;
      auto v = out.block<1, 3>(k, static_cast<Eigen::Index>(3 * t));
      const double norm = v.norm();
      if (norm > 1e-12) {
        v /= norm;
      } else {
        v = targets.block<1, 3>(i, static_cast<Eigen::Index>(3 * t));
      }
    }
  }
  return out;
}

}  // namespace jl2p
