// Positions of a JointTrajectory between its points, continuous in velocity: how the executor
// (jl2p/hw/trajectory_executor.hpp) draws a trajectory at its control rate. The companion of
// resample.hpp: where the points are samples of its cubic B-spline at a period that divides the
// knots' (every `jl2p retarget` output), the cubic below through their positions and
// velocities is that curve itself.
//
// Each joint follows a cubic Hermite spline through the trajectory's points. Its slope at a
// point is the trajectory's velocity there when the trajectory has velocities; otherwise the
// PCHIP slope (Fritsch and Carlson's monotone piecewise cubic): zero where the joint turns
// around or stands, else the weighted harmonic mean of the two neighbouring secants, so the
// curve never leaves the range of the two points it joins (no overshoot past a limit the
// points keep). Without velocities the slope is zero at the first and the last point: the
// joint starts and ends at rest. Before time 0 the first point holds, after the end the last.
// Units: seconds; radians (metres), per second.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "jl2p/trajectory/joint_trajectory.hpp"

namespace jl2p {

class TrajectorySampler {
 public:
  // `trajectory` must be valid (JointTrajectory::validate) and outlive the sampler.
  explicit TrajectorySampler(const JointTrajectory& trajectory);

  // Moves to time `t_s`: amortised O(1) when the times only grow, as in a control loop.
  void seek(double t_s);
  // Position of trajectory column `column` at the time of the last seek().
  double position(int column) const;

 private:
  const JointTrajectory& trajectory_;
  Eigen::MatrixXd slopes_;   // steps x joints, per second
  std::size_t segment_ = 0;  // points segment_ and segment_ + 1 enclose the time
  double s_ = 0.0;           // where in the segment: 0 at its first point, 1 at its second
  bool after_end_ = false;
};

}  // namespace jl2p
