// jl2p plans -> ROS 1 messages, for jl2p_node (and its benchmark). C++17: see jl2p/run/service.hpp.
// Units: ROS conventions, radians / metres, seconds; markers in metres, z up, x forward (the
// human motion mapped like retarget does: robot (x, y, z) = human (z, x, y) / 1000).
#pragma once

#include <ros/time.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "jl2p/run/service.hpp"

namespace jl2p::ros_node {

// Every step with positions, and velocities and accelerations where the plan has them;
// time_from_start = times_s.
trajectory_msgs::JointTrajectory to_trajectory_msg(const run::PlannedCommand& plan,
                                                   const ros::Time& stamp,
                                                   const std::string& frame_id);
sensor_msgs::JointState to_joint_state_msg(const std::vector<std::string>& names,
                                           const std::vector<double>& positions,
                                           const std::vector<double>& velocities,
                                           const ros::Time& stamp);
// One frame of the human skeleton: bones (LINE_LIST, id 0) and joints (SPHERE_LIST, id 1).
visualization_msgs::MarkerArray to_skeleton_markers(const run::PlannedCommand& plan,
                                                    std::size_t frame, const ros::Time& stamp,
                                                    const std::string& frame_id);

}  // namespace jl2p::ros_node
