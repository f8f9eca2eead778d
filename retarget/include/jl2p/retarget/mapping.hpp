// How a human motion drives a robot: which robot frame follows which human joint or segment,
// with what weight, how human proportions scale to the robot's, and how the base moves.
//
// Human motion (jl2p::Motion): millimetres, y up, body facing +Z at frame 0. It is turned into
// the robot's world frame (metres, z up, x forward): robot (x, y, z) = human (z, x, y) / 1000,
// then moved so that the human root starts above the origin, facing +x. For a fixed base the
// vectors of every frame are also turned by the heading of the human's hips in that frame, so
// a performer who turns around does not twist the robot, while shoulders turned over the hips
// turn its torso.
//
// Mapping YAML (documented in docs/retargeting.md):
//   robot: upper_body_11dof.yaml       # robot file (.yaml or .urdf), relative to this file
//   base: fixed                        # fixed | planar | floating
//   base_limits: {linear_velocity: 1.0, linear_acceleration: 4.0,
//                 angular_velocity: 3.0, angular_acceleration: 12.0, max_tilt: 1.3}
//   body_scale: {robot: [r_hip, r_ankle], human: [RH, RA]}   # or a number; default 1
//   regularisation: {smoothness: 0.1, rest: 0.01}
//   unreachable: {position_mm: 30, direction_deg: 15}
//   targets:
//     - position: {robot: r_hand, human: RW, anchor: {robot: r_shoulder, human: RS}}
//       weight: 1.0
//     - position: {robot: pelvis, human: root, anchor: floor, axes: xy, floor: start}
//     - direction: {robot: [r_shoulder, r_elbow], human: [RS, RE]}
//       weight: 0.5
//     - position: {robot: tip, human: RW, anchor: {robot: shoulder, human: RS},
//                  scale: 0.45, offset: [0.1, 0, 0.15]}   # a desk arm: fixed ratio, moved
//     - direction: {robot: [wrist, tip], human: [RE, RW], vertical_plane_of: tip}
// A position target anchored at a (robot frame, human joint) pair asks
//   p_robot(frame) - p_robot(anchor) = s * (p_human(joint) - p_human(anchor)),
// s = (length of the robot's kinematic chain anchor -> frame at rest) / (length of the human's
// bone chain anchor -> joint, mean over the motion). Anchored at the floor it asks the frame's
// world position: x, y = body_scale * human x, y; z = the frame's rest height + body_scale *
// (human height - the joint's height at the start, or its lowest in the motion with
// `floor: lowest`, which keeps a foot on the ground exactly where the human's is). `scale`
// replaces the measured ratio, `offset` (metres, robot world) is added to the target. A
// direction target asks the unit vector robot from -> to to equal the human's from -> to;
// with `vertical_plane_of: FRAME` that vector projected into the vertical plane through the
// world z axis and FRAME's position target (a target of the mapping, anchored at a frame in
// that plane, or at the floor on a fixed base whose yaw axis is the world z axis; checked
// where it can be: a floor target on a moving base is refused), the only directions an arm of a
// base yaw joint and pitch joints can point in (the SO-100's gripper).
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "jl2p/motion/motion.hpp"
#include "jl2p/retarget/ik_solver.hpp"
#include "jl2p/retarget/ik_trajectory.hpp"
#include "jl2p/retarget/robot_model.hpp"

namespace jl2p {

enum class FloorReference { kStart, kLowest };

struct MappingTarget {
  IkTargetKind kind = IkTargetKind::kPosition;
  double weight = 1.0;
  std::string label;  // "r_hand <- RW"
  // Positions: robot frame <- human joint, anchored at (robot_anchor, human_anchor) or the floor.
  // Directions: robot_anchor -> robot_frame <- human_anchor -> human_joint.
  std::string robot_frame;
  std::string robot_anchor;  // empty: the floor
  int human_joint = 0;
  int human_anchor = -1;  // -1: the floor
  bool horizontal_only = false;
  FloorReference floor = FloorReference::kStart;
  double scale = 0.0;                                // > 0: replaces the measured limb ratio
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // metres, robot world, added to positions
  // Directions: the index of the position target whose vertical plane through the world z axis
  // the direction is projected into (`vertical_plane_of`), -1: none. A desk arm of a base yaw
  // and pitch joints points only within the vertical plane its yaw turns to.
  int vertical_plane_of = -1;
};

// A length ratio robot / human: a fixed number, or two chains measured per motion.
struct BodyScale {
  double fixed = 1.0;
  std::string robot_from, robot_to;  // when set: chain lengths decide
  int human_from = -1, human_to = -1;
};

struct Mapping {
  std::string source;                          // the mapping file
  std::shared_ptr<const RobotModel> robot;     // as loaded (fixed to the world)
  std::shared_ptr<const RobotModel> ik_model;  // `robot` with the base's virtual joints: what IK
                                               // solves, and what trajectories name
  BaseMotion base = BaseMotion::kFixed;
  BaseLimits base_limits;
  BodyScale body_scale;
  std::vector<MappingTarget> targets;
  std::vector<IkTarget> ik_targets;  // the targets, frames resolved in `ik_model`
  IkOptions ik;
  IkTrajectoryOptions trajectory;  // unreachable thresholds (start pose: rest)
};

// InputError naming the file, line and key for every problem: an unknown key, robot frame or
// human joint name, a missing robot file, a zero-length chain, a floor anchor on a fixed base.
Mapping parse_mapping_yaml(const std::string& text, const std::string& source_name,
                           const std::filesystem::path& base_dir);
Mapping load_mapping(const std::filesystem::path& path);
// The mapping whose IK model plans within the tighter of the robot's limits and `limits` (a
// hardware config's joints, named as the robot's: RobotModel::with_tighter_limits, InputError
// naming `where`), so that what is retargeted plays on that hardware as planned. `robot` stays
// as loaded.
Mapping with_tighter_limits(Mapping mapping, std::span<const RobotJointLimits> limits,
                            const std::string& where);

// The human motion in the robot's world frame (metres, z up, x forward), per frame and joint,
// moved so the root starts above the origin facing +x.
using HumanFrames = std::vector<std::array<Eigen::Vector3d, kit::kJointCount>>;
HumanFrames human_in_robot_frame(const Motion& motion);

// Heading (yaw about z, radians) of a body in the robot's frame: its left is the mean of the
// hip and shoulder lines, and it faces left turned -90 deg about z. `previous` when the body
// gives no horizontal line.
double body_heading(const std::array<Eigen::Vector3d, kit::kJointCount>& body, double previous);
// Heading of the hips alone (their left is the hip line): what a fixed base sees the body in.
double hips_heading(const std::array<Eigen::Vector3d, kit::kJointCount>& body, double previous);

struct MappedMotion {
  IkTargetFrames desired;            // frames x (3 per target), see IkSolver
  std::vector<double> target_scale;  // per target: the limb ratio used (1 for directions)
  std::vector<double> floor_height;  // per target: the human height (m) a floor target rises from
  double body_scale = 1.0;
};

// The IK targets of every frame of `motion` (validated first: InputError naming `source`).
MappedMotion map_motion(const Mapping& mapping, const Motion& motion, const std::string& source);

// Length (metres) of the kinematic chain between two frames at the model's rest pose: the
// sum of the distances between the link origins along the tree path.
double robot_chain_length(const RobotModel& model, int from_frame, int to_frame);
// Mean length (metres) of the bone chain between two KIT joints over the motion.
double human_chain_length(const HumanFrames& human, int from_joint, int to_joint);

}  // namespace jl2p
