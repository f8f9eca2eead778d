// HumanML3D joint arrays (NumPy .npy, read by jl2p/util/npy.hpp) as KIT-skeleton Motions.
//
// HumanML3D's `new_joints/NNNNNN.npy` hold one float array of shape (frames, joints, 3): joint
// positions, y up, the floor at y = 0. Two skeletons:
//   22 joints: SMPL's body joints (HumanML3D from AMASS), in the order pelvis, left hip,
//              right hip, spine1, left knee, right knee, spine2, left ankle, right ankle, spine3,
//              left foot, right foot, neck, left collar, right collar, head, left shoulder,
//              right shoulder, left elbow, right elbow, left wrist, right wrist; 20 fps.
//   21 joints: the KIT joints in jl2p's order (HumanML3D's KIT-ML release); 12.5 fps.
// SMPL has no toe tip: the KIT metatarsal (LMrot) is placed midway between ankle and foot and
// the KIT foot tip (LF) at SMPL's foot joint, which keeps the foot's direction; the collars
// (13, 14) and spine2 (6) have no KIT counterpart and are dropped. The motion is turned to face
// +Z at frame 0 (face_forward_at_frame_zero), as the KIT-ML import does.
#pragma once

#include <string>

#include "jl2p/motion/motion.hpp"
#include "jl2p/util/npy.hpp"

namespace jl2p {

inline constexpr double kHumanMl3dFps = 20.0;  // SMPL-skeleton arrays
inline constexpr double kKitMlFps = 12.5;      // KIT-skeleton arrays

struct JointArrayOptions {
  double fps = 0.0;  // 0: the skeleton's rate above
  // Millimetres per unit of the array; 0: found from the body's height at frame 0 (a figure
  // under 10 units tall is in metres, else in millimetres).
  double mm_per_unit = 0.0;
};

// InputError naming `source` for another shape (the shape it has), a non-positive or
// non-finite fps or mm_per_unit, or a motion that fails Motion::validate.
Motion motion_from_joint_array(const NpyArray& array, const std::string& source,
                               const JointArrayOptions& options = {});

}  // namespace jl2p
