// KIT-ML's release format: MMM motion files (`NNNNN_mmm.xml`) and the MMM reference model.
//
// The reference model (Simox robot XML) is a tree of nodes; each has an optional fixed
// transform from its parent (4x4, translation in mm for a body of 1 m height) and an optional
// joint: revolute (axis, angle in rad) or prismatic (direction, mm). A motion file gives per
// frame the root pose (RootPosition in mm and RootRotation roll/pitch/yaw in rad, z up, in the
// capture lab) and the angles of the joints named in its JointOrder (44 for KIT-ML); every
// other joint of the model stays at 0.
//
// kit_motion_from_mmm runs forward kinematics to the 21 KIT joints (the origin of the node
// listed in kMmmNodeOfKitJoint), converts z up to y up (a proper rotation, no mirroring: the
// performer's left ends up on +X when facing +Z), turns the motion about the vertical so that
// at frame 0 the body (hips + shoulders) faces +Z with the root above the origin.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/motion/motion.hpp"

namespace jl2p {

struct MmmNode {
  enum class Kind { kFixed, kRevolute, kPrismatic };
  std::string name;
  int parent = -1;                                              // index into MmmModel::nodes
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // from the parent, mm (1 m body)
  Kind kind = Kind::kFixed;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit; rotation axis or translation direction
};

// The model's nodes, every parent before its children (index 0 is the root node).
struct MmmModel {
  std::vector<MmmNode> nodes;
  int find(std::string_view name) const;  // -1 if absent
};

MmmModel parse_mmm_model(std::string_view xml, const std::string& source);
MmmModel load_mmm_model(const std::filesystem::path& path);

struct MmmMotion {
  double height_m = 0;                   // subject height (ModelProcessorConfig/Height)
  std::vector<std::string> joint_names;  // JointOrder
  std::vector<double> timesteps_s;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> root_position_mm;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> root_rotation_rad;  // roll, pitch, yaw
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
      joint_angles;  // frames x joints
  int frame_count() const { return static_cast<int>(timesteps_s.size()); }
};

// The first <Motion> of an MMM file that has a JointOrder. InputError naming file and element
// (e.g. "00001_mmm.xml: MotionFrame[12]/JointPosition: 43 values, JointOrder has 44") for any
// malformed, truncated or non-finite content, zero frames or unevenly spaced timesteps.
MmmMotion parse_mmm_motion(std::string_view xml, const std::string& source);
MmmMotion load_mmm_motion(const std::filesystem::path& path);

// How the model's segment offsets are sized.
enum class KitScale {
  kSubjectHeight,  // offsets x subject height: the real body; the capture floor stays at y = 0
  kReference,      // offsets as in the model (1 m body), as the JL2P authors' code did; the
                   // root path is the captured one, so the motion is lowered until its lowest
                   // foot joint (LA, LMrot, LF, RA, RMrot, RF) over all frames is at y = 0
};

// Model node whose origin is each KIT joint (root_joint, BPx_joint, ..., LMrot_joint, LFx_joint).
extern const std::array<std::string_view, kit::kJointCount> kMmmNodeOfKitJoint;

// The 21 KIT joints over time (mm, y up, facing +Z at frame 0), at the file's frame rate.
// InputError naming `source` if a JointOrder joint or a KIT joint node is not in the model.
Motion kit_motion_from_mmm(const MmmModel& model, const MmmMotion& motion, KitScale scale,
                           const std::string& source);

// Turns `motion` about the vertical (y) axis and shifts it horizontally so that at frame 0 the
// root is above the origin and the body faces +Z; the facing is the horizontal direction
// perpendicular to the hips' and shoulders' left-right line ((LH - RH) + (LS - RS)).
void face_forward_at_frame_zero(Motion& motion);

}  // namespace jl2p
