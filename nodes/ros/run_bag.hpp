// `jl2p run --bag out.bag`: a run as ROS 1 messages in a rosbag, for rqt_bag, RViz (rosbag
// play) and analysis scripts. C++17-clean and free of ROS headers, so the C++20 `jl2p` program
// includes it; built only where librosbag is found (JL2P_HAVE_ROSBAG).
//
// Topics (times from the bag's start stamp, the time of writing):
//   /joint_trajectory  trajectory_msgs/JointTrajectory: the planned trajectory, once
//   /joint_states      sensor_msgs/JointState: the measured positions and their velocities
//                      (differentiated_velocities), one per control cycle of the execution
//                      (none without one), stamped start + trajectory time
//   /human_motion      visualization_msgs/MarkerArray: the human skeleton, one per motion frame,
//                      stamped when the robot shows that frame (time scaling included)
#pragma once

#include <string>
#include <vector>

#include "jl2p/run/service.hpp"

namespace jl2p::ros_node {

struct MeasuredJointStates {
  std::vector<std::string> joint_names;  // hardware order
  std::vector<double> times_s;           // trajectory time of each row
  std::vector<std::vector<double>> positions;
  std::vector<std::vector<double>> velocities;  // per row (rad/s), or empty
};

// Velocities of measured positions by central differences over the rows' times (one-sided at
// the ends; zero where two rows share a time), for joint states of a backend that reports none.
std::vector<std::vector<double>> differentiated_velocities(const MeasuredJointStates& states);

// Writes the bag to a temporary beside `path` and renames it onto `path` when complete (an
// existing file is replaced: the caller refuses one without --force first). jl2p::RuntimeError
// naming the file when rosbag fails.
void write_run_bag(const std::string& path, const run::PlannedCommand& plan,
                   const MeasuredJointStates& states, const std::string& frame_id = "world");

}  // namespace jl2p::ros_node
