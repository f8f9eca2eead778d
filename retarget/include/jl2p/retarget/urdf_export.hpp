// A robot model as URDF, for robot_state_publisher and RViz (`jl2p robot urdf ROBOT`).
//
// Every link and joint of the model (not the virtual base joints of a moving base: the robot
// as its file describes it), joint origins as xyz and fixed-axis roll-pitch-yaw, axes, and
// limits (a revolute joint without position limits is "continuous", one limited on one side
// gets +-1e9 on the other; an unlimited velocity is written as 0, URDF's "no limit given";
// effort is 0, unknown: the robot model keeps none). URDF has no acceleration limits and no
// rest pose: those stay in the robot's file. A link with visuals keeps them
// (boxes, cylinders, spheres); a link without gets a thin cylinder to each child joint, so
// RViz draws the robot as sticks. Tool frames become fixed joints to links of their name.
#pragma once

#include <ostream>

#include "jl2p/retarget/robot_model.hpp"

namespace jl2p {

void write_robot_urdf(std::ostream& out, const RobotModel& model);

}  // namespace jl2p
