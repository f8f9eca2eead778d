// What a robot joint does, which also fixes the unit of its position.
#pragma once

#include <optional>
#include <string_view>

namespace jl2p {

enum class JointKind {
  kRevolute,   // rotation about the axis; radians (rad/s, rad/s^2)
  kPrismatic,  // translation along the axis; metres (m/s, m/s^2)
  kFixed,      // rigid; has no position (only in robot models, never in trajectories)
};

// "revolute", "prismatic", "fixed".
std::string_view joint_kind_name(JointKind kind);
// The kind named by `name` (the names above, as in URDF), or nothing.
std::optional<JointKind> parse_joint_kind(std::string_view name);

}  // namespace jl2p
