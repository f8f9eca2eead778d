// The 21-joint KIT-ML skeleton used by the JL2P reference code, TEMOS and HumanML3D.
//
// Joint order and parents are fixed (kJointNames, kParents below): index 0 is the root, every
// joint's parent has a smaller index, so a forward pass over the indices visits parents first.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace jl2p::kit {

inline constexpr int kJointCount = 21;

// BP pelvis, BT torso, BLN/BUN lower/upper neck, S shoulder, E elbow, W wrist, H hip,
// K knee, A ankle, Mrot metatarsal, F foot; L/R left/right of the performer.
enum Joint : int {
  kRoot = 0,
  kBP,
  kBT,
  kBLN,
  kBUN,
  kLS,
  kLE,
  kLW,
  kRS,
  kRE,
  kRW,
  kLH,
  kLK,
  kLA,
  kLMrot,
  kLF,
  kRH,
  kRK,
  kRA,
  kRMrot,
  kRF,
};

inline constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "root", "BP", "BT", "BLN",   "BUN", "LS", "LE", "LW", "RS",    "RE", "RW",
    "LH",   "LK", "LA", "LMrot", "LF",  "RH", "RK", "RA", "RMrot", "RF"};

inline constexpr std::array<int, kJointCount> kParents = {-1, 0,  1,  2,  3,  3, 5,  6,  3,  8, 9,
                                                          0,  11, 12, 13, 14, 0, 16, 17, 18, 19};

// kMirror[j] is the joint on the other side of the body (itself on the spine).
inline constexpr std::array<int, kJointCount> kMirror = {0,  1,  2,  3,  4,  8,  9,  10, 5,  6, 7,
                                                         16, 17, 18, 19, 20, 11, 12, 13, 14, 15};

// Index of a joint by its exact name ("LW"), or nothing.
std::optional<int> find_joint(std::string_view name);
// Index of a joint by name; InputError "`where`: unknown KIT joint 'X' (expected one of ...)".
int joint_index(std::string_view name, std::string_view where);

}  // namespace jl2p::kit
