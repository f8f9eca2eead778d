#include "jl2p/retarget/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p {
namespace {

// Throws for a joint whose parent link is neither the root (link 0) nor the child of a joint.
void check_parent_links(const std::vector<RobotJoint>& joints, const std::vector<RobotLink>& links,
                        const std::vector<std::string>& wheres) {
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const RobotLink& parent = links[static_cast<std::size_t>(joints[j].parent_link)];
    if (joints[j].parent_link != 0 && parent.parent_joint < 0) {
      throw InputError(wheres[j], "joint '" + joints[j].name + "': unknown parent link '" +
                                      parent.name + "' (neither the root '" + links[0].name +
                                      "' nor the child of a joint)");
    }
  }
}

// The joint indices breadth-first from the root (link 0), parents first; throws for a joint
// never reached (its links form a cycle).
std::vector<int> parents_first_order(const std::vector<RobotJoint>& joints,
                                     const std::vector<RobotLink>& links,
                                     const std::vector<std::string>& wheres) {
  std::vector<int> order;
  std::vector<bool> reached(links.size(), false);
  reached[0] = true;
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const RobotJoint& joint = joints[j];
      if (reached[static_cast<std::size_t>(joint.parent_link)] &&
          !reached[static_cast<std::size_t>(joint.child_link)]) {
        reached[static_cast<std::size_t>(joint.child_link)] = true;
        order.push_back(static_cast<int>(j));
        progress = true;
      }
    }
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (!reached[static_cast<std::size_t>(joints[j].child_link)]) {
      throw InputError(wheres[j], "joint '" + joints[j].name +
                                      "' is part of a cycle (its links never reach the root '" +
                                      links[0].name + "')");
    }
  }
  return order;
}

// Sets the flags fast kinematics reads: RobotJoint::origin_is_identity and axis_index.
void set_kinematics_flags(std::vector<RobotJoint>& joints) {
  for (RobotJoint& j : joints) {
    j.origin_is_identity = j.origin_rotation.isIdentity(1e-15);
    j.axis_index = -1;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(std::abs(j.axis[a]) - 1.0) < 1e-15) j.axis_index = a;
    }
  }
}

// A virtual joint of a moving base (see BaseMotion).
struct VirtualJoint {
  const char* name;
  JointKind kind;
  Eigen::Vector3d axis;
  JointLimits limits;
};

// The virtual joints of a planar or floating base, from the world down to the robot's root.
std::vector<VirtualJoint> virtual_base_chain(BaseMotion motion, const BaseLimits& limits) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const JointLimits linear{-kInf, kInf, limits.linear_velocity, limits.linear_acceleration};
  const JointLimits yaw{-kInf, kInf, limits.angular_velocity, limits.angular_acceleration};
  const JointLimits tilt{-limits.max_tilt_rad, limits.max_tilt_rad, limits.angular_velocity,
                         limits.angular_acceleration};
  std::vector<VirtualJoint> chain;
  chain.push_back({"base_x", JointKind::kPrismatic, Eigen::Vector3d::UnitX(), linear});
  chain.push_back({"base_y", JointKind::kPrismatic, Eigen::Vector3d::UnitY(), linear});
  if (motion == BaseMotion::kFloating) {
    chain.push_back({"base_z", JointKind::kPrismatic, Eigen::Vector3d::UnitZ(), linear});
  }
  chain.push_back({"base_yaw", JointKind::kRevolute, Eigen::Vector3d::UnitZ(), yaw});
  if (motion == BaseMotion::kFloating) {
    chain.push_back({"base_pitch", JointKind::kRevolute, Eigen::Vector3d::UnitY(), tilt});
    chain.push_back({"base_roll", JointKind::kRevolute, Eigen::Vector3d::UnitX(), tilt});
  }
  return chain;
}

}  // namespace

RobotModel::RobotModel(std::string name, std::string root_link, std::string source)
    : name_(std::move(name)), source_(std::move(source)) {
  links_.push_back({std::move(root_link), -1});
}

int RobotModel::link_index_or_add(const std::string& name) {
  if (const auto found = find_link(name)) return *found;
  links_.push_back({name, -1});
  return static_cast<int>(links_.size()) - 1;
}

void RobotModel::add_joint(RobotJoint joint, const std::string& parent_link,
                           const std::string& child_link, const std::string& where) {
  if (finalized_) throw std::logic_error("RobotModel::add_joint after finalize()");
  if (joint.name.empty()) throw InputError(where, "a joint needs a name");
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == joint.name) {
      throw InputError(
          where, "joint '" + joint.name + "' is defined twice (first at " + joint_wheres_[i] + ")");
    }
  }
  if (parent_link == child_link) {
    throw InputError(where, "joint '" + joint.name + "': parent and child are the same link '" +
                                parent_link + "' (a cycle)");
  }
  if (joint.kind != JointKind::kFixed) {
    const double norm = joint.axis.norm();
    if (!std::isfinite(norm) || norm < 1e-9) {
      throw InputError(where, "joint '" + joint.name + "': axis is zero");
    }
    joint.axis /= norm;
    const JointLimits& l = joint.limits;
    if (std::isnan(l.lower) || std::isnan(l.upper) || !(l.lower <= l.upper)) {
      throw InputError(where, "joint '" + joint.name + "': lower limit " + format_number(l.lower) +
                                  " is above upper limit " + format_number(l.upper));
    }
    if (!(l.velocity > 0.0) || !(l.acceleration > 0.0)) {
      throw InputError(
          where, "joint '" + joint.name + "': velocity and acceleration limits must be positive");
    }
    if (!l.contains(joint.rest)) {
      throw InputError(where, "joint '" + joint.name + "': rest position " +
                                  format_number(joint.rest) + " is outside the limits");
    }
    joint.dof = dof_count_++;
  } else {
    joint.dof = -1;
  }
  joint.parent_link = link_index_or_add(parent_link);
  joint.child_link = link_index_or_add(child_link);
  RobotLink& child = links_[static_cast<std::size_t>(joint.child_link)];
  if (joint.child_link == root_link()) {
    throw InputError(where, "joint '" + joint.name + "': its child is the root link '" +
                                child.name + "' (a cycle)");
  }
  if (child.parent_joint >= 0) {
    throw InputError(where, "joint '" + joint.name + "': link '" + child.name +
                                "' is already the child of joint '" +
                                joints_[static_cast<std::size_t>(child.parent_joint)].name + "'");
  }
  child.parent_joint = static_cast<int>(joints_.size());
  joints_.push_back(std::move(joint));
  joint_wheres_.push_back(where);
}

void RobotModel::add_frame(const std::string& name, const std::string& link,
                           const Eigen::Vector3d& offset, const std::string& where) {
  if (finalized_) throw std::logic_error("RobotModel::add_frame after finalize()");
  if (name.empty()) throw InputError(where, "a frame needs a name");
  if (find_frame(name) || find_link(name)) {
    throw InputError(
        where, "frame '" + name + "' is defined twice (frame and link names share one namespace)");
  }
  const auto link_index = find_link(link);
  if (!link_index) throw InputError(where, "frame '" + name + "': unknown link '" + link + "'");
  frames_.push_back({name, *link_index, offset});
}

void RobotModel::finalize() {
  if (finalized_) return;
  // Every link but the root hangs from a joint; a parent that is neither the root nor the
  // child of a joint is unknown.
  check_parent_links(joints_, links_, joint_wheres_);
  // Breadth-first from the root: joints never reached form a cycle.
  const std::vector<int> order = parents_first_order(joints_, links_, joint_wheres_);
  // Reorder parents-first and renumber the links' parent joints.
  std::vector<RobotJoint> sorted;
  std::vector<std::string> sorted_wheres;
  for (int j : order) {
    sorted.push_back(joints_[static_cast<std::size_t>(j)]);
    sorted_wheres.push_back(joint_wheres_[static_cast<std::size_t>(j)]);
  }
  joints_ = std::move(sorted);
  joint_wheres_ = std::move(sorted_wheres);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    links_[static_cast<std::size_t>(joints_[j].child_link)].parent_joint = static_cast<int>(j);
  }
  set_kinematics_flags(joints_);
  dof_joints_.assign(static_cast<std::size_t>(dof_count_), -1);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (joints_[j].dof >= 0)
      dof_joints_[static_cast<std::size_t>(joints_[j].dof)] = static_cast<int>(j);
  }
  for (const RobotFrame& tool : frames_) {
    if (find_link(tool.name)) {
      throw InputError(source_ + ": frames", "frame '" + tool.name + "' has the name of a link");
    }
  }
  // Frames: one per link (same index), then the tool points.
  std::vector<RobotFrame> frames;
  for (std::size_t l = 0; l < links_.size(); ++l) {
    frames.push_back({links_[l].name, static_cast<int>(l), Eigen::Vector3d::Zero()});
  }
  frames.insert(frames.end(), frames_.begin(), frames_.end());
  frames_ = std::move(frames);
  finalized_ = true;
}

void RobotModel::add_link_visual(const std::string& link, const LinkVisual& visual) {
  visuals_[link].push_back(visual);
}

const std::vector<LinkVisual>& RobotModel::visuals_of(int link) const {
  static const std::vector<LinkVisual> none;
  const auto it = visuals_.find(links_[static_cast<std::size_t>(link)].name);
  return it == visuals_.end() ? none : it->second;
}

RobotModel RobotModel::with_base(BaseMotion motion, const BaseLimits& limits,
                                 double base_height) const {
  if (!finalized_) throw std::logic_error("RobotModel::with_base before finalize()");
  if (motion == BaseMotion::kFixed) return *this;
  const std::vector<VirtualJoint> chain = virtual_base_chain(motion, limits);
  RobotModel out(name_, "world", source_);
  out.visuals_ = visuals_;
  const std::string where = source_ + ": root";
  for (std::size_t i = 0; i < chain.size(); ++i) {
    RobotJoint joint;
    joint.name = chain[i].name;
    joint.kind = chain[i].kind;
    joint.axis = chain[i].axis;
    joint.limits = chain[i].limits;
    if (joint.name == "base_z") joint.rest = base_height;
    const std::string parent = i == 0 ? "world" : std::string(chain[i - 1].name) + "_link";
    const std::string child =
        i + 1 == chain.size() ? links_[0].name : std::string(chain[i].name) + "_link";
    if (find_link(child) && i + 1 < chain.size()) {
      throw InputError(where, "link name '" + child + "' is reserved for the moving base");
    }
    out.add_joint(std::move(joint), parent, child, where);
  }
  // The robot's own joints, in configuration order so that their q indices follow the base's.
  for (int dof_joint : dof_joints_) {
    const RobotJoint& j = joints_[static_cast<std::size_t>(dof_joint)];
    out.add_joint(j, links_[static_cast<std::size_t>(j.parent_link)].name,
                  links_[static_cast<std::size_t>(j.child_link)].name,
                  joint_wheres_[static_cast<std::size_t>(dof_joint)]);
  }
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (joints_[j].dof >= 0) continue;
    out.add_joint(joints_[j], links_[static_cast<std::size_t>(joints_[j].parent_link)].name,
                  links_[static_cast<std::size_t>(joints_[j].child_link)].name, joint_wheres_[j]);
  }
  for (std::size_t f = links_.size(); f < frames_.size(); ++f) {
    out.add_frame(frames_[f].name, links_[static_cast<std::size_t>(frames_[f].link)].name,
                  frames_[f].offset, source_ + ": frames");
  }
  out.finalize();
  return out;
}

std::vector<std::string> RobotModel::dof_names() const {
  std::vector<std::string> out;
  for (int j : dof_joints_) out.push_back(joints_[static_cast<std::size_t>(j)].name);
  return out;
}

std::vector<JointKind> RobotModel::dof_kinds() const {
  std::vector<JointKind> out;
  for (int j : dof_joints_) out.push_back(joints_[static_cast<std::size_t>(j)].kind);
  return out;
}

std::vector<JointLimits> RobotModel::dof_limits() const {
  std::vector<JointLimits> out;
  for (int j : dof_joints_) out.push_back(joints_[static_cast<std::size_t>(j)].limits);
  return out;
}

RobotModel RobotModel::with_tighter_limits(std::span<const RobotJointLimits> limits,
                                           const std::string& where) const {
  RobotModel copy = *this;
  for (const RobotJointLimits& given : limits) {
    const std::optional<int> dof = find_dof(given.name);
    if (!dof) {
      throw InputError(where, "joint '" + given.name + "' is not a movable joint of robot '" +
                                  name_ + "' (" + join(dof_names()) + ")");
    }
    RobotJoint& joint =
        copy.joints_[static_cast<std::size_t>(dof_joints_[static_cast<std::size_t>(*dof)])];
    JointLimits& l = joint.limits;
    const JointLimits& g = given.limits;
    const std::string what = "joint '" + given.name + "': ";
    if (g.lower > l.upper || g.upper < l.lower) {
      throw InputError(where, what + "its range [" + format_number(g.lower) + ", " +
                                  format_number(g.upper) + "] and the robot model's [" +
                                  format_number(l.lower) + ", " + format_number(l.upper) +
                                  "] do not overlap");
    }
    l.lower = std::max(l.lower, g.lower);
    l.upper = std::min(l.upper, g.upper);
    l.velocity = std::min(l.velocity, g.velocity);
    l.acceleration = std::min(l.acceleration, g.acceleration);
    if (!l.contains(joint.rest)) {
      throw InputError(where, what + "the robot's rest position " + format_number(joint.rest) +
                                  " is outside the range [" + format_number(l.lower) + ", " +
                                  format_number(l.upper) +
                                  "] (the tighter of the robot model's and these limits)");
    }
  }
  return copy;
}

std::vector<std::string> tightened_limits(const RobotModel& before, const RobotModel& after) {
  std::vector<std::string> out;
  const std::vector<std::string> names = before.dof_names();
  const std::vector<JointLimits> was = before.dof_limits();
  const std::vector<JointLimits> now = after.dof_limits();
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::vector<std::string> fields;
    const auto field = [&](const char* what, double a, double b) {
      if (a != b)
        fields.push_back(std::string(what) + " " + format_number(b) + " (robot " +
                         format_number(a) + ")");
    };
    field("lower", was[i].lower, now[i].lower);
    field("upper", was[i].upper, now[i].upper);
    field("velocity", was[i].velocity, now[i].velocity);
    field("acceleration", was[i].acceleration, now[i].acceleration);
    if (!fields.empty()) out.push_back(names[i] + ": " + join(fields));
  }
  return out;
}

std::string limits_used_text(const RobotModel& before, const RobotModel& after,
                             const std::string& hardware) {
  const std::string robot = "the robot model's (" + before.name() + ")";
  if (hardware.empty()) return "limits: " + robot;
  const std::vector<std::string> tightened = tightened_limits(before, after);
  std::string text = "limits: the tighter of " + robot + " and " + hardware + "'s";
  if (tightened.empty()) return text + " (the robot's on every joint)";
  return text + " (tighter on " + std::to_string(tightened.size()) +
         (tightened.size() == 1 ? " joint: " : " joints: ") + join(tightened, "; ") + ")";
}

std::vector<RobotJointLimits> robot_joint_limits(const RobotModel& model) {
  std::vector<RobotJointLimits> out;
  const auto names = model.dof_names();
  const auto limits = model.dof_limits();
  for (std::size_t i = 0; i < names.size(); ++i) out.push_back({names[i], limits[i]});
  return out;
}

Eigen::VectorXd RobotModel::rest_pose() const {
  Eigen::VectorXd q(dof_count_);
  for (int i = 0; i < dof_count_; ++i)
    q[i] = joints_[static_cast<std::size_t>(dof_joints_[static_cast<std::size_t>(i)])].rest;
  return q;
}

std::optional<int> RobotModel::find_frame(std::string_view name) const {
  for (std::size_t f = 0; f < frames_.size(); ++f) {
    if (frames_[f].name == name) return static_cast<int>(f);
  }
  return std::nullopt;
}

std::optional<int> RobotModel::find_link(std::string_view name) const {
  for (std::size_t l = 0; l < links_.size(); ++l) {
    if (links_[l].name == name) return static_cast<int>(l);
  }
  return std::nullopt;
}

std::optional<int> RobotModel::find_dof(std::string_view joint_name) const {
  for (int i = 0; i < dof_count_; ++i) {
    if (joints_[static_cast<std::size_t>(dof_joints_[static_cast<std::size_t>(i)])].name ==
        joint_name)
      return i;
  }
  return std::nullopt;
}

int RobotModel::frame_index(std::string_view name, const std::string& where) const {
  if (const auto f = find_frame(name)) return *f;
  throw InputError(where, "robot '" + name_ + "' has no frame or link '" + std::string(name) + "'");
}

}  // namespace jl2p
