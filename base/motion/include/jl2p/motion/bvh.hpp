// BVH (Biovision hierarchy) export and import of KIT-skeleton Motions.
//
// Export: the 21 KIT joints as a BVH hierarchy (names as kit::kJointNames) whose rest offsets
// are the mean bone lengths along the bone directions of frame 0, and per frame a root
// translation plus one ZXY Euler rotation per joint (degrees, channel order "Zrotation
// Xrotation Yrotation", local = Rz * Rx * Ry applied to column vectors). Units are metres and
// y is up, so Blender's BVH importer shows the figure at its real size with default settings.
// The hierarchy follows the MMM body model rather than kit::kParents for the shoulders: LS and
// RS hang from BT (torso), BLN carries only BUN, so every rigid segment of the MMM model is one
// BVH bone and motions of a rigid skeleton (KIT-ML via FK, the procedural corpus) come back
// through FK to within 1e-6 mm. A motion whose bone lengths vary (model output) comes back
// with each joint off by at most about the sum of its ancestors' bone length deviations.
//
// Import: any BVH whose hierarchy names all 21 KIT joints (other joints are allowed and
// ignored), or of another naming through a skeleton map (jl2p/motion/skeleton_map.hpp: LAFAN1,
// CMU, Mixamo), any channel order, translation channels on any joint (they replace the joint's
// OFFSET, as in Blender). Positions come out in mm: the map's mm_per_unit converts the file's
// units; a map of another skeleton also turns the motion to face +Z at frame 0.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/motion/motion.hpp"
#include "jl2p/motion/skeleton_map.hpp"

namespace jl2p {

// The BVH parent of each KIT joint (-1 for the root): kit::kParents except LS, RS -> BT.
extern const std::array<int, kit::kJointCount> kBvhParents;

inline constexpr double kBvhMillimetresPerUnit = 1000.0;  // jl2p writes metres

struct BvhExportStats {
  double max_error_mm = 0;  // largest |FK of the BVH - input| over all frames and joints
};

// Writes `motion` (validated by the caller) as BVH; returns how well the file reproduces it.
BvhExportStats write_motion_bvh(std::ostream& out, const Motion& motion);

// Parses a BVH file's text; InputError "source:line: what" for malformed input, a missing KIT
// joint, a wrong number of channel values, a NaN, zero frames or a non-positive frame time.
Motion parse_motion_bvh(std::string_view text, const std::string& source,
                        double mm_per_unit = kBvhMillimetresPerUnit);
// The same with the first of `skeletons` whose joints the hierarchy has (names compared without
// a namespace prefix). InputError when none fits (listing the file's joints and the skeletons
// tried) or when two fit (ambiguous: the caller picks one). `skeleton_used` gets the map's name.
Motion parse_motion_bvh(std::string_view text, const std::string& source,
                        const std::vector<SkeletonMap>& skeletons,
                        std::string* skeleton_used = nullptr);

}  // namespace jl2p
