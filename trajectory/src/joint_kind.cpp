#include "jl2p/trajectory/joint_kind.hpp"

namespace jl2p {

std::string_view joint_kind_name(JointKind kind) {
  switch (kind) {
    case JointKind::kRevolute: return "revolute";
    case JointKind::kPrismatic: return "prismatic";
    case JointKind::kFixed: return "fixed";
  }
  return "unknown";
}

std::optional<JointKind> parse_joint_kind(std::string_view name) {
  if (name == "revolute") return JointKind::kRevolute;
  if (name == "prismatic") return JointKind::kPrismatic;
  if (name == "fixed") return JointKind::kFixed;
  return std::nullopt;
}

}  // namespace jl2p
