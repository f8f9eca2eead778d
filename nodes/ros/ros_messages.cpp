#include "ros_messages.hpp"

namespace jl2p::ros_node {
namespace {

// Parent of each KIT joint (jl2p/motion/skeleton.hpp kParents, which is C++20-only here).
constexpr int kKitParents[21] = {-1, 0,  1,  2,  3,  3, 5,  6,  3,  8, 9,
                                 0,  11, 12, 13, 14, 0, 16, 17, 18, 19};

}  // namespace

trajectory_msgs::JointTrajectory to_trajectory_msg(const run::PlannedCommand& plan,
                                                   const ros::Time& stamp,
                                                   const std::string& frame_id) {
  trajectory_msgs::JointTrajectory msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame_id;
  msg.joint_names = plan.joint_names;
  msg.points.resize(plan.times_s.size());
  for (std::size_t k = 0; k < plan.times_s.size(); ++k) {
    trajectory_msgs::JointTrajectoryPoint& p = msg.points[k];
    p.positions = plan.positions[k];
    if (k < plan.velocities.size()) p.velocities = plan.velocities[k];
    if (k < plan.accelerations.size()) p.accelerations = plan.accelerations[k];
    p.time_from_start = ros::Duration(plan.times_s[k]);
  }
  return msg;
}

sensor_msgs::JointState to_joint_state_msg(const std::vector<std::string>& names,
                                           const std::vector<double>& positions,
                                           const std::vector<double>& velocities,
                                           const ros::Time& stamp) {
  sensor_msgs::JointState msg;
  msg.header.stamp = stamp;
  msg.name = names;
  msg.position = positions;
  msg.velocity = velocities;
  return msg;
}

visualization_msgs::MarkerArray to_skeleton_markers(const run::PlannedCommand& plan,
                                                    std::size_t frame, const ros::Time& stamp,
                                                    const std::string& frame_id) {
  const auto& joints = plan.human.at(frame);
  const auto point = [](const std::array<double, 3>& v) {
    geometry_msgs::Point p;
    p.x = v[0];
    p.y = v[1];
    p.z = v[2];
    return p;
  };
  visualization_msgs::Marker bones;
  bones.header.stamp = stamp;
  bones.header.frame_id = frame_id;
  bones.ns = "jl2p_human";
  bones.id = 0;
  bones.type = visualization_msgs::Marker::LINE_LIST;
  bones.action = visualization_msgs::Marker::ADD;
  bones.pose.orientation.w = 1.0;
  bones.scale.x = 0.02;  // line width, m
  bones.color.r = 0.2F;
  bones.color.g = 0.6F;
  bones.color.b = 1.0F;
  bones.color.a = 1.0F;
  visualization_msgs::Marker spheres = bones;
  spheres.id = 1;
  spheres.type = visualization_msgs::Marker::SPHERE_LIST;
  spheres.scale.x = spheres.scale.y = spheres.scale.z = 0.04;  // sphere diameter, m
  spheres.color.r = 1.0F;
  spheres.color.g = 0.5F;
  spheres.color.b = 0.1F;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    spheres.points.push_back(point(joints[j]));
    const int parent = kKitParents[j];
    if (parent < 0) continue;
    bones.points.push_back(point(joints[static_cast<std::size_t>(parent)]));
    bones.points.push_back(point(joints[j]));
  }
  visualization_msgs::MarkerArray msg;
  msg.markers = {bones, spheres};
  return msg;
}

}  // namespace jl2p::ros_node
