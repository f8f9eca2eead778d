// The headerless CSV layout humanoid-learning pipelines import (LAFAN1-style retargeted
// motion, as used by e.g. Unitree/LeggedLab loaders): one row per time step,
//   root x, root y, root z (metres, world: z up, x forward),
//   root quaternion x, y, z, w (world from root link),
//   then every joint of the robot itself in radians (metres for prismatic), in the robot's
//   joint order (the trajectory's columns after the floating base).
// The rate is the trajectory's (uniform steps); nothing states it in the file.
#pragma once

#include <filesystem>
#include <ostream>

#include "jl2p/trajectory/joint_trajectory.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p {

// InputError unless the trajectory's first six joints are the floating base (base_x, base_y,
// base_z, base_yaw, base_pitch, base_roll: see RobotModel::with_base).
void write_lafan_csv(std::ostream& out, const JointTrajectory& trajectory);
void write_lafan_file(const std::filesystem::path& path, const JointTrajectory& trajectory,
                      Overwrite overwrite);

}  // namespace jl2p
