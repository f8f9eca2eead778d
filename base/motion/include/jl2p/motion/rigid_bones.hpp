// Constant bone lengths for a motion whose bones stretch (model output, noisy capture).
//
// The skeleton is the MMM body model's segments (kBvhParents: the shoulders and the neck hang
// from the torso, hips and pelvis from the root). Every bone gets the motion's median length;
// a joint with several children (the torso, the root) carries them as one rigid segment: their
// offsets are a fixed template (the Procrustes mean shape over the motion, scaled to the median
// lengths) turned by the best-fit rotation of each frame. The legs keep their ends: an ankle
// stays where the input has it whenever the rigid leg reaches it (a planted foot stays on the
// floor), the knee in the input's bend plane (two-bone IK); out of reach the leg points
// straight at it. Every other bone keeps its direction (an arm too: keeping the wrist would
// bend the elbow with every stretch of the forearm). The root stays where it is. A motion that is
// already rigid comes back unchanged (to rounding), and a fitted motion written as BVH reproduces
// its positions to rounding.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "jl2p/motion/motion.hpp"

namespace jl2p {

// Rotation R minimising sum |R from_i - to_i|^2 (Kabsch), a proper rotation.
Eigen::Matrix3d best_fit_rotation(const std::vector<Eigen::Vector3d>& from,
                                  const std::vector<Eigen::Vector3d>& to);

struct RigidBonesFit {
  Motion motion;               // the fitted motion (labels kept)
  double max_change_mm = 0.0;  // largest joint displacement from the input
};

// Bones shorter than this (median over the frames) have no direction to keep.
inline constexpr double kMinBoneLengthMm = 1.0;

// Validates `motion` first; InputError naming `source` and the bone when a bone's median
// length is below kMinBoneLengthMm (joints collapsed onto each other, all frames at the origin).
RigidBonesFit fit_rigid_bones(const Motion& motion, std::string_view source);

}  // namespace jl2p
