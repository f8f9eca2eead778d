#include "jl2p/retarget/urdf_export.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <set>
#include <string>

#include "jl2p/util/csv.hpp"

namespace jl2p {
namespace {

constexpr double kStickRadius = 0.015;  // m

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string triple(const Eigen::Vector3d& v) {
  const Eigen::Vector3d w = v.array() + 0.0;  // -0 prints as 0
  return format_number(w.x()) + " " + format_number(w.y()) + " " + format_number(w.z());
}

// Fixed-axis roll, pitch, yaw with R = Rz(yaw) * Ry(pitch) * Rx(roll) (URDF's convention).
Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (std::abs(r(2, 0)) > 1.0 - 1e-12) {  // gimbal lock: the roll folds into the yaw
    return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};
  }
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

std::string origin(const Eigen::Vector3d& xyz, const Eigen::Matrix3d& rotation) {
  return "<origin xyz=\"" + triple(xyz) + "\" rpy=\"" + triple(roll_pitch_yaw(rotation)) + "\"/>";
}

// URDF has no "unlimited": a velocity without a limit is 0 (URDF's "not given"), a position
// bound without one (a joint limited on one side only) is written +-1e9.
std::string velocity_limit(double value) {
  return std::isfinite(value) ? format_number(value) : "0";
}
std::string position_limit(double value) {
  return std::isfinite(value) ? format_number(value + 0.0) : (value > 0 ? "1e9" : "-1e9");
}

void write_visual(std::ostream& out, const LinkVisual& v) {
  out << "    <visual>\n      " << origin(v.origin_translation, v.origin_rotation)
      << "\n      <geometry>";
  switch (v.shape) {
    case LinkVisual::Shape::kBox: out << "<box size=\"" << triple(v.size) << "\"/>"; break;
    case LinkVisual::Shape::kCylinder:
      out << "<cylinder radius=\"" << format_number(v.size.x()) << "\" length=\""
          << format_number(v.size.z()) << "\"/>";
      break;
    case LinkVisual::Shape::kSphere:
      out << "<sphere radius=\"" << format_number(v.size.x()) << "\"/>";
      break;
  }
  out << "</geometry>\n    </visual>\n";
}

// A cylinder from the link origin to `tip` (link frame), or nothing for a tip at the origin.
void write_stick(std::ostream& out, const Eigen::Vector3d& tip) {
  const double length = tip.norm();
  if (length < 1e-6) return;
  LinkVisual stick;
  stick.shape = LinkVisual::Shape::kCylinder;
  stick.origin_translation = tip / 2;
  stick.origin_rotation =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), tip / length).toRotationMatrix();
  stick.size = {kStickRadius, kStickRadius, length};
  write_visual(out, stick);
}

}  // namespace

void write_robot_urdf(std::ostream& out, const RobotModel& model) {
  const auto& links = model.links();
  const auto& joints = model.joints();
  out << "<?xml version=\"1.0\"?>\n<!-- " << xml_escape(model.name())
      << ", written by jl2p robot urdf from " << xml_escape(model.source())
      << " -->\n<robot name=\"" << xml_escape(model.name()) << "\">\n";
  for (std::size_t l = 0; l < links.size(); ++l) {
    out << "  <link name=\"" << xml_escape(links[l].name) << "\">\n";
    const auto& visuals = model.visuals_of(static_cast<int>(l));
    if (!visuals.empty()) {
      for (const LinkVisual& v : visuals) write_visual(out, v);
    } else {
      for (const RobotJoint& j : joints) {
        if (j.parent_link == static_cast<int>(l)) write_stick(out, j.origin_translation);
      }
    }
    out << "  </link>\n";
  }
  for (const RobotJoint& j : joints) {
    const bool continuous = j.kind == JointKind::kRevolute && !std::isfinite(j.limits.lower) &&
                            !std::isfinite(j.limits.upper);
    const std::string type = j.kind == JointKind::kFixed      ? "fixed"
                             : continuous                     ? "continuous"
                             : j.kind == JointKind::kRevolute ? "revolute"
                                                              : "prismatic";
    out << "  <joint name=\"" << xml_escape(j.name) << "\" type=\"" << type << "\">\n"
        << "    <parent link=\"" << xml_escape(links[static_cast<std::size_t>(j.parent_link)].name)
        << "\"/>\n    <child link=\""
        << xml_escape(links[static_cast<std::size_t>(j.child_link)].name) << "\"/>\n    "
        << origin(j.origin_translation, j.origin_rotation) << "\n";
    if (j.kind != JointKind::kFixed) {
      out << "    <axis xyz=\"" << triple(j.axis) << "\"/>\n    <limit";
      if (!continuous) {
        out << " lower=\"" << position_limit(j.limits.lower) << "\" upper=\""
            << position_limit(j.limits.upper) << "\"";
      }
      out << " effort=\"0\" velocity=\"" << velocity_limit(j.limits.velocity) << "\"/>\n";
    }
    out << "  </joint>\n";
  }
  // Tool points: a fixed joint to a link of the frame's name (link origins are links already).
  std::set<std::string> names;
  for (const auto& link : links) names.insert(link.name);
  for (const RobotFrame& frame : model.frames()) {
    if (names.count(frame.name)) continue;
    names.insert(frame.name);
    out << "  <link name=\"" << xml_escape(frame.name) << "\"/>\n  <joint name=\""
        << xml_escape(frame.name) << "_joint\" type=\"fixed\">\n    <parent link=\""
        << xml_escape(links[static_cast<std::size_t>(frame.link)].name)
        << "\"/>\n    <child link=\"" << xml_escape(frame.name) << "\"/>\n    "
        << origin(frame.offset, Eigen::Matrix3d::Identity()) << "\n  </joint>\n";
  }
  out << "</robot>\n";
}

}  // namespace jl2p
