// A robot as a kinematic tree: links connected by revolute, prismatic and fixed joints, named
// frames (tool points) on the links, limits and a rest pose.
//
// Conventions: metres and radians; every link frame is right-handed; the world frame of a
// robot is z up and x forward (ROS REP 103). A joint's `origin` places the joint frame in its
// parent link's frame at position 0 (URDF semantics: xyz, then fixed-axis roll-pitch-yaw,
// R = Rz(yaw) * Ry(pitch) * Rx(roll)); the child link's frame is the joint frame moved by the
// joint: rotated by q about `axis` (revolute) or translated by q along it (prismatic).
//
// The model is immutable once built and shared by threads (Pinocchio's Model); the scratch
// space of a computation lives in a workspace (kinematics.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/trajectory/joint_kind.hpp"
#include "jl2p/trajectory/joint_limits.hpp"

namespace jl2p {

struct RobotJoint {
  std::string name;
  JointKind kind = JointKind::kFixed;
  int parent_link = -1;  // index into RobotModel::links()
  int child_link = -1;
  Eigen::Matrix3d origin_rotation = Eigen::Matrix3d::Identity();  // joint frame in parent link
  Eigen::Vector3d origin_translation = Eigen::Vector3d::Zero();   // metres, parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                // unit, joint frame
  JointLimits limits;  // radians or metres; unused for fixed joints
  double rest = 0.0;   // rest position, within limits
  int dof = -1;        // index into the configuration vector q, -1 when fixed
  // Set by finalize(), for fast kinematics: origin_rotation is the identity; the axis is
  // +-x, +-y or +-z (0, 1, 2; -1 otherwise).
  bool origin_is_identity = true;
  int axis_index = -1;
};

struct RobotLink {
  std::string name;
  int parent_joint = -1;  // -1 for the root link
};

// A URDF <visual> of a link, for viewers: a box (size = its x, y, z extents), a cylinder along
// its local z (size = radius, radius, length) or a sphere (size = radius x 3); metres, placed by
// its origin in the link frame. A mesh is kept as its bounding box.
struct LinkVisual {
  enum class Shape { kBox, kCylinder, kSphere };
  Shape shape = Shape::kBox;
  Eigen::Vector3d origin_translation = Eigen::Vector3d::Zero();
  Eigen::Matrix3d origin_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

// A named point on a link: a link origin (offset zero) or a tool point.
struct RobotFrame {
  std::string name;
  int link = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // metres, in the link frame
};

// How a robot's base may move in the world, added as virtual joints before the root link.
enum class BaseMotion {
  kFixed,     // bolted to the world
  kPlanar,    // base_x, base_y (m, along world x and y), base_yaw (rad, about world z)
  kFloating,  // base_x, base_y, base_z, then base_yaw, base_pitch, base_roll (Z-Y-X Euler)
};

// Limits of the virtual base joints: translations in m, m/s, m/s^2; rotations in rad/s,
// rad/s^2 (positions unlimited except pitch and roll of a floating base, which stay within
// +-max_tilt_rad so that the Euler angles never reach their singularity).
struct BaseLimits {
  double linear_velocity = 1.0;
  double linear_acceleration = 4.0;
  double angular_velocity = 3.0;
  double angular_acceleration = 12.0;
  double max_tilt_rad = 1.3;
};

class RobotModel {
 public:
  // An empty model with one root link.
  explicit RobotModel(std::string name, std::string root_link, std::string source = "robot");

  // Building (the loaders use these; each checks its input and throws InputError naming
  // `where` and the element). Joints may be added in any order: finalize() sorts them
  // parents-first and rejects cycles, unknown parent links and links without a joint.
  void add_joint(RobotJoint joint, const std::string& parent_link, const std::string& child_link,
                 const std::string& where);
  void add_frame(const std::string& name, const std::string& link, const Eigen::Vector3d& offset,
                 const std::string& where);
  void finalize();
  // A visual of a link (the URDF loader); the link must exist by finalize().
  void add_link_visual(const std::string& link, const LinkVisual& visual);
  // The visuals of a link by index (empty for most robots: the YAML format has none).
  const std::vector<LinkVisual>& visuals_of(int link) const;
  bool has_visuals() const { return !visuals_.empty(); }

  // A copy whose base moves: virtual joints (named as in BaseMotion) between a new root link
  // "world" and this model's root link. kFixed returns a copy. A floating base rests at
  // base_z = `base_height` (metres; e.g. the height that puts the feet on the floor).
  RobotModel with_base(BaseMotion motion, const BaseLimits& limits = {},
                       double base_height = 0.0) const;

  // A copy whose movable joints named in `limits` (a hardware config's) take the tighter of
  // their own limits and those, field by field. InputError naming `where` and the joint for a
  // name that is not a movable joint, position ranges that do not overlap, or a rest position
  // outside the tightened range.
  RobotModel with_tighter_limits(std::span<const RobotJointLimits> limits,
                                 const std::string& where) const;

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }              // the file it was loaded from
  const std::vector<RobotJoint>& joints() const { return joints_; }  // parents first
  const std::vector<RobotLink>& links() const { return links_; }
  const std::vector<RobotFrame>& frames() const { return frames_; }  // links first, then tools
  int dof_count() const { return dof_count_; }
  int root_link() const { return 0; }

  // The movable joints in configuration order: dof_joints()[i] is the joint of q[i].
  const std::vector<int>& dof_joints() const { return dof_joints_; }
  std::vector<std::string> dof_names() const;
  std::vector<JointKind> dof_kinds() const;
  std::vector<JointLimits> dof_limits() const;
  Eigen::VectorXd rest_pose() const;

  std::optional<int> find_frame(std::string_view name) const;
  std::optional<int> find_link(std::string_view name) const;
  std::optional<int> find_dof(std::string_view joint_name) const;
  // Index of a frame; InputError "`where`: robot 'R' has no frame 'X'".
  int frame_index(std::string_view name, const std::string& where) const;

 private:
  int link_index_or_add(const std::string& name);

  std::string name_;
  std::string source_;
  std::vector<RobotLink> links_;
  std::map<std::string, std::vector<LinkVisual>> visuals_;  // by link name
  std::vector<RobotJoint> joints_;
  std::vector<std::string> joint_wheres_;  // per joint, for errors found at finalize()
  std::vector<RobotFrame> frames_;
  std::vector<int> dof_joints_;
  int dof_count_ = 0;
  bool finalized_ = false;
};

// The movable joints of a robot model (virtual base joints included) with their limits: what a
// hardware config is matched against (hw::load_hardware_config).
std::vector<RobotJointLimits> robot_joint_limits(const RobotModel& model);

// What with_tighter_limits changed, one entry per joint of `before` whose limits `after`
// tightened, its fields in the order lower, upper, velocity, acceleration: "wrist_flex:
// velocity 3 (robot 4), acceleration 15 (robot 20)" (the units of JointLimits). `after` must be a
// with_tighter_limits copy of `before`.
std::vector<std::string> tightened_limits(const RobotModel& before, const RobotModel& after);
// One line naming the limits a plan is made within: "limits: the robot model's (so100_arm)"
// or, with a hardware config (`hardware`, its file name), "limits: the tighter of the robot
// model's (so100_arm) and HW.yaml's (tighter on 2 joints: wrist_flex: ...; ...)".
std::string limits_used_text(const RobotModel& before, const RobotModel& after,
                             const std::string& hardware);

// Loaders. Every problem is one InputError naming the file and the element (and, for YAML,
// line:column): a lower limit above the upper, a cycle, an unknown parent link, a zero axis, a
// duplicate name, a non-positive velocity or acceleration limit, a rest pose outside limits.
//
// The project's YAML (documented in docs/retargeting.md):
//   name: arm5                       # robot name
//   root: base_link                  # root link
//   joints:                          # any order; parents are found by name
//     - name: shoulder_pan
//       type: revolute               # revolute | continuous | prismatic | fixed
//       parent: base_link
//       child: shoulder_link
//       origin: {xyz: [0, 0, 0.05], rpy: [0, 0, 0]}   # metres, radians; default zero
//       axis: [0, 0, 1]              # normalised on load; must not be zero
//       limits: {lower: -2.0, upper: 2.0, velocity: 3.0, acceleration: 15.0}
//       rest: 0.0                    # optional, default 0 (clamped into the limits)
//   frames:                          # optional tool points, metres in the link frame
//     - {name: gripper_tip, link: wrist_link, xyz: [0, 0, 0.1]}
// A continuous joint is revolute without position limits (limits: velocity and acceleration).
RobotModel parse_robot_yaml(const std::string& text, const std::string& source_name);
// URDF via urdfdom. URDF has no acceleration limits: each movable joint gets
// `acceleration_per_velocity` x its velocity limit (per second), and the rest pose is 0 clamped
// into the limits. Named frames are the links. <visual> geometry is kept for viewers
// (LinkVisual; a mesh as the bounding box of its STL file, a mesh jl2p cannot read is left out
// with a warning).
RobotModel parse_robot_urdf(const std::string& text, const std::string& source_name,
                            double acceleration_per_velocity = 5.0);
// By extension: .yaml/.yml or .urdf.
RobotModel load_robot_model(const std::filesystem::path& path);

}  // namespace jl2p
