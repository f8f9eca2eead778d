// How the joints of another skeleton stand for the 21 KIT joints, so that BVH files of other
// namings (LAFAN1, CMU, Mixamo: config/skeletons/) read as KIT motions.
//
// A skeleton map file (YAML):
//   name: lafan1
//   description: Ubisoft La Forge LAFAN1, centimetres, y up
//   mm_per_unit: 10             # millimetres per BVH unit
//   joints:                     # KIT joint: the BVH joint whose origin it is
//     root: Hips
//     LF: [LeftToe_End, LeftToe.end]   # alternatives, the first the file has wins
//     ...                       # all 21 KIT joints (jl2p/motion/skeleton.hpp)
//   dropped: [Spine1, LeftShoulder, RightShoulder]   # joints with no KIT counterpart
// "X.end" is the End Site of joint X. BVH joint names are compared without a namespace prefix
// ("mixamorig:Hips" is "Hips"), as Maya and Mixamo write them. Every BVH joint not named in
// `joints` is ignored; `dropped` documents which a user should expect to lose.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/motion/skeleton.hpp"

namespace jl2p {

struct SkeletonMap {
  std::string name;
  std::string description;
  std::string source;           // the file it was read from ("" for the built-in KIT map)
  double mm_per_unit = 1000.0;  // jl2p's own BVH files are in metres
  bool face_forward = false;    // turn the motion to face +Z at frame 0 (other skeletons)
  std::array<std::vector<std::string>, kit::kJointCount> joints;  // alternatives per KIT joint
  std::vector<std::string> dropped;
};

// The KIT naming itself (jl2p's BVH export, jl2p/motion/bvh.hpp): each joint by its own name.
SkeletonMap kit_skeleton_map();

// Every problem is one InputError naming file:line:column and the key: a missing or unknown
// KIT joint, an empty alternative list, a non-positive mm_per_unit, an unknown key.
SkeletonMap parse_skeleton_map(const std::string& yaml, const std::string& source);
SkeletonMap load_skeleton_map(const std::filesystem::path& path);
// Every *.yaml in `folder`, sorted by file name (none if the folder does not exist).
std::vector<SkeletonMap> load_skeleton_maps(const std::filesystem::path& folder);

// A BVH joint name without its namespace prefix ("mixamorig:LeftArm" -> "LeftArm").
std::string_view without_namespace(std::string_view joint_name);

}  // namespace jl2p
