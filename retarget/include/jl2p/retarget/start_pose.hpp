// The pose a robot starts a trajectory from (its current joint positions), read from a file,
// so that `jl2p retarget --start-pose FILE` ramps from where the robot stands into the motion.
//
// CSV: a header of joint names and exactly one row of values (comment lines "# ..." allowed;
// a `time_s` column, as in a trajectory CSV, is ignored):
//   torso_yaw,head_pan,head_tilt,l_shoulder_pitch,...
//   0.1,0,0.2,-0.3,...
// YAML: a map from joint name to value:
//   torso_yaw: 0.1
//   head_pan: 0.0
//   ...
// Revolute joints in radians, prismatic joints in metres. Every joint of the robot needs a
// value; the virtual joints of a moving base (base_x, base_y, base_z in m, base_yaw,
// base_pitch, base_roll in rad) may be given and otherwise start at their rest (the origin).
#pragma once

#include <Eigen/Core>
#include <filesystem>

#include "jl2p/retarget/mapping.hpp"

namespace jl2p {

// The configuration of `mapping.ik_model` (robot joints and base, in its order) given by the file
// (.csv, or .yaml/.yml). An unknown joint, a missing joint, a repeated joint, a second row, a
// value outside the joint's position limits or another file type: one InputError naming the
// file (with line:column for YAML) and the joint.
Eigen::VectorXd load_start_pose(const std::filesystem::path& path, const Mapping& mapping);

}  // namespace jl2p
