// HumanML3D joint arrays (NumPy .npy) as KIT-skeleton Motions.
//
// HumanML3D's `new_joints/NNNNNN.npy` hold one float array of shape (frames, joints, 3): joint
// positions, y up, the person facing +Z at frame 0, the floor at y = 0. Two skeletons:
//   22 joints: SMPL's body joints (HumanML3D from AMASS), in the order pelvis, left hip,
//              right hip, spine1, left knee, right knee, spine2, left ankle, right ankle, spine3,
//              left foot, right foot, neck, left collar, right collar, head, left shoulder,
//              right shoulder, left elbow, right elbow, left wrist, right wrist; 20 fps.
//   21 joints: the KIT joints in jl2p's order (HumanML3D's KIT-ML release); 12.5 fps.
// SMPL has no toe tip: the KIT metatarsal (LMrot) is placed midway between ankle and foot and
// the KIT foot tip (LF) at SMPL's foot joint, which keeps the foot's direction; the collars
// (13, 14) and spine2 (6) have no KIT counterpart and are dropped. Units are found from the
// body's size at frame 0: a figure under 10 units tall is in metres, else in millimetres.
#pragma once

#include <string>
#include <string_view>

#include "jl2p/motion/motion.hpp"

namespace jl2p {

inline constexpr double kHumanMl3dFps = 20.0;  // SMPL-skeleton arrays
inline constexpr double kKitMlFps = 12.5;      // KIT-skeleton arrays

// `bytes`: the whole .npy file (format 1.0 to 3.0, little-endian float32 or float64, C order).
// `fps` 0 takes the skeleton's rate above. InputError naming `source` for another dtype, shape
// or order, a truncated file, a NaN, or a non-positive `fps`.
Motion parse_motion_npy(std::string_view bytes, const std::string& source, double fps = 0.0);

}  // namespace jl2p
