// How the pictures tell the sides of the KIT skeleton apart (one rule for the cairo pictures
// and the HTML viewer): joints named L* are left, R* right, the rest (root, spine, head) centre.
#pragma once

#include "jl2p/motion/skeleton.hpp"

namespace jl2p::viz {

enum class BodySide { kCentre, kLeft, kRight };

inline BodySide body_side(int joint) {
  const char first = kit::kJointNames[static_cast<std::size_t>(joint)][0];
  return first == 'L' ? BodySide::kLeft : first == 'R' ? BodySide::kRight : BodySide::kCentre;
}

}  // namespace jl2p::viz
