// The limits of one robot joint, shared by the robot model (retarget) and the executor (hw).
// Units: radians (revolute) or metres (prismatic); per second; per second squared.
#pragma once

#include <limits>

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

}  // namespace jl2p
