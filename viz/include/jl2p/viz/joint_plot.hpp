// `jl2p plot joints`: every joint of a trajectory against time, one row per joint, with its
// position, velocity and acceleration in three panels and the joint's limits drawn in each.
//
// Units on the plot: revolute joints in degrees (deg, deg/s, deg/s^2), prismatic joints in
// metres (m, m/s, m/s^2); time in seconds from the start. A trajectory without velocities or
// accelerations (a positions-only file) gets them by finite differences of its positions.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "jl2p/trajectory/joint_trajectory.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p::viz {

// One panel: a joint's position, velocity or acceleration in plot units, and its limits there
// (lower and upper; +-infinity where the joint has none).
struct JointPanel {
  std::string title;  // "torso_yaw position"
  std::string unit;   // "deg", "deg/s", "deg/s^2", "m", ...
  std::vector<double> values;
  double lower, upper;
};

struct JointRow {
  std::string joint;
  std::array<JointPanel, 3> panels;  // position, velocity, acceleration
};

inline constexpr std::size_t kMaxPlottedJoints = 100;  // 100 rows fit cairo's canvas

// The rows to draw, in plot units. `limits` (one per joint, in the trajectory's order) replace
// the trajectory's own; empty: the trajectory's limits, or none. InputError naming
// `trajectory` for an invalid trajectory, more than kMaxPlottedJoints joints or a limits list
// of another length.
std::vector<JointRow> joint_plot_rows(const JointTrajectory& trajectory,
                                      const std::vector<JointLimits>& limits = {});

// Writes the picture (.png, .svg or .pdf by extension: jl2p/viz/plot.hpp), titled `title`.
void write_joint_plot(const std::filesystem::path& out, const JointTrajectory& trajectory,
                      const std::vector<JointLimits>& limits, const std::string& title,
                      Overwrite overwrite);

}  // namespace jl2p::viz
