// The headerless CSV layout humanoid-learning pipelines import (LAFAN1-style retargeted
// motion, as used by e.g. Unitree/LeggedLab loaders): one row per time step,
//   root x, root y, root z (metres, world: z up, x forward),
//   root quaternion x, y, z, w (world from root link),
//   then every joint of the robot itself in radians (metres for prismatic), in the robot's
//   joint order (the trajectory's columns after the floating base).
// The layout has no header, so nothing in the file states its rate: it is written at LAFAN1's
// own 30 fps unless the caller asks for another, and the caller states the rate it wrote.
#pragma once

#include <filesystem>
#include <ostream>

#include "jl2p/trajectory/joint_trajectory.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p {

inline constexpr double kLafanFps = 30.0;  // LAFAN1's frame rate

// One row per step of `trajectory`, at its own rate. InputError unless the trajectory's first
// six joints are the floating base (base_x, base_y, base_z, base_yaw, base_pitch, base_roll:
// see RobotModel::with_base).
void write_lafan_csv(std::ostream& out, const JointTrajectory& trajectory);
// Writes `knots` (uniform steps, e.g. the IK trajectory) at `fps` frames per second: resampled
// within the limits (jl2p/trajectory/resample.hpp) unless the knots are at that rate already.
void write_lafan_file(const std::filesystem::path& path, const JointTrajectory& knots, double fps,
                      Overwrite overwrite);
// The same into `file`, left for the caller to commit (with other outputs, all or none).
void write_lafan_file(AtomicFile& file, const JointTrajectory& knots, double fps);

}  // namespace jl2p
