#include "jl2p/trajectory/sampler.hpp"

namespace jl2p {
namespace {

// PCHIP slope at an interior point from the secants before (over h0 seconds) and after (h1).
double monotone_slope(double secant0, double h0, double secant1, double h1) {
  if (secant0 * secant1 <= 0.0) return 0.0;  // a turn or a standstill: no overshoot
  const double w0 = 2.0 * h1 + h0;
  const double w1 = h1 + 2.0 * h0;
  return (w0 + w1) / (w0 / secant0 + w1 / secant1);
}

}  // namespace

TrajectorySampler::TrajectorySampler(const JointTrajectory& trajectory) : trajectory_(trajectory) {
  const Eigen::Index steps = trajectory.step_count();
  const Eigen::Index joints = trajectory.joint_count();
  if (trajectory.velocities.size() != 0) {
    slopes_ = trajectory.velocities;
    return;
  }
  slopes_ = Eigen::MatrixXd::Zero(steps, joints);
  const auto& t = trajectory.times_s;
  for (Eigen::Index k = 1; k + 1 < steps; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double h0 = t[i] - t[i - 1];
    const double h1 = t[i + 1] - t[i];
    for (Eigen::Index j = 0; j < joints; ++j) {
      const double secant0 = (trajectory.positions(k, j) - trajectory.positions(k - 1, j)) / h0;
      const double secant1 = (trajectory.positions(k + 1, j) - trajectory.positions(k, j)) / h1;
      slopes_(k, j) = monotone_slope(secant0, h0, secant1, h1);
    }
  }
}

void TrajectorySampler::seek(double t_s) {
  const auto& times = trajectory_.times_s;
  if (t_s < times[segment_]) segment_ = 0;
  while (segment_ + 1 < times.size() && times[segment_ + 1] <= t_s) ++segment_;
  after_end_ = segment_ + 1 >= times.size();
  if (after_end_ || t_s <= times[segment_]) {
    s_ = 0.0;
  } else {
    s_ = (t_s - times[segment_]) / (times[segment_ + 1] - times[segment_]);
  }
}

double TrajectorySampler::position(int column) const {
  const auto k = static_cast<Eigen::Index>(segment_);
  const double p0 = trajectory_.positions(k, column);
  if (after_end_ || s_ == 0.0) return p0;
  const double p1 = trajectory_.positions(k + 1, column);
  const double h = trajectory_.times_s[segment_ + 1] - trajectory_.times_s[segment_];
  const double s = s_;
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
  const double h10 = s3 - 2.0 * s2 + s;
  const double h01 = -2.0 * s3 + 3.0 * s2;
  const double h11 = s3 - s2;
  return h00 * p0 + h10 * h * slopes_(k, column) + h01 * p1 + h11 * h * slopes_(k + 1, column);
}

}  // namespace jl2p
