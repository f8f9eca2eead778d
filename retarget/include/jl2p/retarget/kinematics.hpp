// Forward kinematics, written once over the scalar type so that Ceres autodiff (Jets), tests
// and export share one body (as Ceres' own cost functors do).
//
// `forward_kinematics(model, q, workspace)` fills, for every link, its pose in the robot's
// world frame (metres; z up, x forward): p_world = link_rotation * p_link + link_translation.
// The model is read-only; each thread keeps its own workspace (Pinocchio's Model/Data split).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "jl2p/retarget/robot_model.hpp"

namespace jl2p {

template <typename T>
struct KinematicsWorkspace {
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  std::vector<Matrix3> link_rotation;     // world from link
  std::vector<Vector3> link_translation;  // link origin in the world, metres

  explicit KinematicsWorkspace(const RobotModel& model)
      : link_rotation(model.links().size()), link_translation(model.links().size()) {}
};

// Rotation by `angle` about the unit `axis` (Rodrigues).
template <typename T>
Eigen::Matrix<T, 3, 3> axis_rotation(const Eigen::Vector3d& axis, const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle);
  const T s = sin(angle);
  const T v = T(1.0) - c;
  Eigen::Matrix<T, 3, 3> r;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  r(0, 0) = c + v * (x * x);
  r(0, 1) = v * (x * y) - s * z;
  r(0, 2) = v * (x * z) + s * y;
  r(1, 0) = v * (x * y) + s * z;
  r(1, 1) = c + v * (y * y);
  r(1, 2) = v * (y * z) - s * x;
  r(2, 0) = v * (x * z) - s * y;
  r(2, 1) = v * (y * z) + s * x;
  r(2, 2) = c + v * (z * z);
  return r;
}

// rotation * R(axis, angle) for a unit coordinate axis (+-x, +-y, +-z): only the two columns
// orthogonal to the axis change.
template <typename T, typename Rotation>
Eigen::Matrix<T, 3, 3> rotate_about_coordinate_axis(const Rotation& rotation, int axis, double sign,
                                                    const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle);
  const T s = sign * sin(angle);
  const int a = (axis + 1) % 3,
            b = (axis + 2) % 3;  // R e_a = c e_a + s e_b, R e_b = -s e_a + c e_b
  Eigen::Matrix<T, 3, 3> out;
  out.col(axis) = rotation.col(axis).template cast<T>();
  out.col(a) = rotation.col(a) * c + rotation.col(b) * s;
  out.col(b) = rotation.col(b) * c - rotation.col(a) * s;
  return out;
}

// Link poses for configuration q (dof_count() values: radians, metres).
template <typename T>
void forward_kinematics(const RobotModel& model, const T* q, KinematicsWorkspace<T>& ws) {
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  ws.link_rotation[0].setIdentity();
  ws.link_translation[0].setZero();
  for (const RobotJoint& joint : model.joints()) {
    const auto parent = static_cast<std::size_t>(joint.parent_link);
    const auto child = static_cast<std::size_t>(joint.child_link);
    const Matrix3& parent_rotation = ws.link_rotation[parent];
    // Joint frame in the world at position zero (products with doubles where possible: a
    // Jet times a double is much cheaper than a Jet times a Jet).
    const Eigen::Matrix<T, 3, 1> joint_translation =
        ws.link_translation[parent] + parent_rotation * joint.origin_translation;
    const Matrix3 joint_rotation = joint.origin_is_identity
                                       ? parent_rotation
                                       : Matrix3(parent_rotation * joint.origin_rotation);
    switch (joint.kind) {
      case JointKind::kRevolute:
        if (joint.axis_index >= 0) {
          ws.link_rotation[child] = rotate_about_coordinate_axis(
              joint_rotation, joint.axis_index, joint.axis[joint.axis_index], q[joint.dof]);
        } else {
          ws.link_rotation[child] = joint_rotation * axis_rotation(joint.axis, q[joint.dof]);
        }
        ws.link_translation[child] = joint_translation;
        break;
      case JointKind::kPrismatic:
        ws.link_rotation[child] = joint_rotation;
        ws.link_translation[child] =
            joint_translation + (joint_rotation * joint.axis) * q[joint.dof];
        break;
      case JointKind::kFixed:
        ws.link_rotation[child] = joint_rotation;
        ws.link_translation[child] = joint_translation;
        break;
    }
  }
}

// Position of a named frame in the world (metres), after forward_kinematics().
template <typename T>
Eigen::Matrix<T, 3, 1> frame_position(const RobotModel& model, const KinematicsWorkspace<T>& ws,
                                      int frame) {
  const RobotFrame& f = model.frames()[static_cast<std::size_t>(frame)];
  const auto link = static_cast<std::size_t>(f.link);
  return ws.link_translation[link] + ws.link_rotation[link] * f.offset;
}

// Convenience for doubles: every frame's world position (metres) at configuration q.
std::vector<Eigen::Vector3d> frame_positions(const RobotModel& model, const Eigen::VectorXd& q);

}  // namespace jl2p
