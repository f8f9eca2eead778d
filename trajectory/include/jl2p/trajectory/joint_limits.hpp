// The limits of one robot joint, shared by the robot model (retarget) and the executor (hw).
// Units: radians (revolute) or metres (prismatic); per second; per second squared.
#pragma once

#include <limits>
#include <string>

namespace jl2p {

struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();      // > 0
  double acceleration = std::numeric_limits<double>::infinity();  // > 0

  bool contains(double position) const { return position >= lower && position <= upper; }
  double clamp(double position) const {
    return position < lower ? lower : (position > upper ? upper : position);
  }
};

// One named joint's limits: a robot model's movable joint (retarget's robot_joint_limits) that a
// hardware config is matched against (hw::load_hardware_config).
struct RobotJointLimits {
  std::string name;
  JointLimits limits;
};

}  // namespace jl2p
