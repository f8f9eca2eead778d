// The JL2P frame vector: 68 numbers per frame (Holden et al.'s representation as the JL2P
// authors' code builds it for KIT-ML), and its inverse.
//
//   0        root_ty                 root height above the floor, mm
//   1..60    BP_tx, BP_ty, ..., RF_tz joints 1..20 relative to the root's floor projection,
//                                    turned so the (smoothed) facing is +Z; y = height, mm
//   61, 62   root_Vx, root_Vz        root's horizontal velocity in the next frame's facing
//                                    frame, mm per frame
//   63       root_Ry                 yaw of R[f+1] * R[f]^T, rad per frame, where R[f] turns
//                                    frame f's facing onto +Z (minus the heading change: a
//                                    turn to the left, towards +X, is negative)
//   64..67   feet_l1, feet_l2,       foot contacts (0 or 1) of LA, LF, RA, RF
//            feet_r1, feet_r2
//
// The floor is Holden's soft minimum of the lowest foot joint (LA, LF, RA, RF) over the motion
// (min + ~0.69 mm). The reference point is the root itself (not smoothed: with root_tx/tz
// dropped from the vector, smoothing it would lose the root's sway; the authors' statistics
// show the same, hips at a constant 50.7 +- 2.9 mm from it). The facing (from hips and
// shoulders) is smoothed by a Gaussian of `facing_sigma_frames` (20 in the authors' code at
// 100 Hz; 0 = off). The last frame repeats the velocities and contacts of the one before.
//
// Round trip: features_to_motion(motion_to_features(m)) == canonical_motion(m) to rounding
// (the smoothing only changes which facing frame is used, and the global heading and start
// position are not in the features, so they come back as "frame 0 at the origin facing +Z").
//
// Note: the authors' KIT-ML data is mirrored (their z-up to y-up swap has determinant -1), so
// their tz, root_Vz and root_Ry have the opposite sign of jl2p's for the same motion.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "jl2p/motion/motion.hpp"

namespace jl2p {

inline constexpr int kFeatureDim = 68;
inline constexpr int kFeatureRootHeight = 0;
inline constexpr int kFeatureVelocityX = 61;
inline constexpr int kFeatureVelocityZ = 62;
inline constexpr int kFeatureYawVelocity = 63;
inline constexpr int kFeatureContacts = 64;  // 4 columns
inline constexpr std::array<int, 4> kContactJoints = {kit::kLA, kit::kLF, kit::kRA, kit::kRF};

// Column of joint j (1..20), axis a (0 x, 1 y, 2 z) in the feature vector.
constexpr int feature_column(int joint, int axis) {
  return 1 + 3 * (joint - 1) + axis;
}

using FeatureMatrix = Eigen::Matrix<double, Eigen::Dynamic, kFeatureDim, Eigen::RowMajor>;

struct FeatureOptions {
  double facing_sigma_frames = 20;      // Gaussian sigma of the facing smoothing; 0 = none
  double contact_speed_mm_per_s = 300;  // a foot joint slower than this ...
  double contact_height_mm = 50;        // ... and this close to its lowest height is in contact
};

// The 68 column names, as in the authors' statistics files ("root_ty", "BP_tx", ...).
const std::array<std::string, kFeatureDim>& feature_names();

// InputError (via Motion::validate) for an invalid motion.
FeatureMatrix motion_to_features(const Motion& motion, const FeatureOptions& options = {});
// Integrates the velocities back: frame 0 at the origin facing +Z. InputError for no rows or
// non-finite values.
Motion features_to_motion(const FeatureMatrix& features, double fps);
// The motion as motion_to_features sees it: on the floor, turned and shifted so that frame 0's
// (smoothed) facing is +Z and its root is above the origin.
Motion canonical_motion(const Motion& motion, const FeatureOptions& options = {});

// The features of the motion's mirror image in the body's sagittal plane (x -> -x, every joint
// swapped with its kit::kMirror partner): joint x columns and root_Vx, root_Ry negated, left
// and right contacts swapped. mirrored_features(motion_to_features(m)) equals the features of
// m reflected in x with its left and right joints swapped, to rounding. Its own inverse.
FeatureMatrix mirrored_features(const FeatureMatrix& features);

// Headings (rad from +Z towards +X) of the smoothed facing per frame, as the features use.
std::vector<double> facing_headings(const Motion& motion, double sigma_frames);

}  // namespace jl2p
