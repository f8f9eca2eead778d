#include "jl2p/retarget/mapping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/text.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p {
namespace {

std::string frame_name_in(const YamlNode& node, const RobotModel& robot) {
  const auto name = node.as<std::string>();
  if (!robot.find_frame(name)) {
    node.fail("robot '" + robot.name() + "' has no frame or link '" + name + "'");
  }
  return name;
}

int human_joint_in(const YamlNode& node) {
  return kit::joint_index(node.as<std::string>(), node.where());
}

std::pair<YamlNode, YamlNode> pair_of(const YamlNode& node) {
  if (!node.is_sequence() || node.size() != 2) node.fail("expected a list of two names [from, to]");
  return {node.at(0), node.at(1)};
}

// A robot is a person seen at most 10x larger, and its targets sit within 10 m of the person's.
constexpr double kMaxTargetScale = 10.0;
constexpr double kMaxTargetOffsetM = 10.0;
// IK weights are relative: a million to one is beyond any tuning.
constexpr double kMaxWeight = 1e6;

MappingTarget parse_position(const YamlNode& node, const RobotModel& robot, BaseMotion base) {
  node.expect_keys({"robot", "human", "anchor", "axes", "floor", "scale", "offset"});
  MappingTarget t;
  t.kind = IkTargetKind::kPosition;
  t.robot_frame = frame_name_in(node["robot"], robot);
  t.human_joint = human_joint_in(node["human"]);
  const YamlNode anchor = node["anchor"];
  if (anchor.is_scalar()) {
    if (anchor.as<std::string>() != "floor")
      anchor.fail("expected 'floor' or {robot: FRAME, human: JOINT}");
    if (base == BaseMotion::kFixed) {
      anchor.fail("a floor anchor needs a moving base (base: planar or floating)");
    }
    t.human_anchor = -1;
  } else {
    anchor.expect_keys({"robot", "human"});
    t.robot_anchor = frame_name_in(anchor["robot"], robot);
    t.human_anchor = human_joint_in(anchor["human"]);
    if (t.robot_anchor == t.robot_frame)
      anchor["robot"].fail("the anchor is the target frame itself");
    if (t.human_anchor == t.human_joint)
      anchor["human"].fail("the anchor is the target joint itself");
  }
  if (const auto axes = node.find("axes")) {
    const auto a = axes->as<std::string>();
    if (a != "xyz" && a != "xy") axes->fail("expected 'xyz' or 'xy'");
    t.horizontal_only = a == "xy";
  }
  if (const auto floor = node.find("floor")) {
    if (t.human_anchor >= 0) floor->fail("'floor' applies to floor anchors only");
    const auto f = floor->as<std::string>();
    if (f != "start" && f != "lowest") floor->fail("expected 'start' or 'lowest'");
    t.floor = f == "lowest" ? FloorReference::kLowest : FloorReference::kStart;
  }
  if (const auto scale = node.find("scale")) {
    t.scale = scale->as<double>();
    if (!(t.scale > 0.0 && t.scale <= kMaxTargetScale))
      scale->fail("must be above 0 and at most " + format_brief(kMaxTargetScale) + ", got " +
                  format_brief(t.scale));
  }
  if (const auto offset = node.find("offset")) {
    if (!offset->is_sequence() || offset->size() != 3)
      offset->fail("expected 3 numbers [x, y, z] in metres");
    for (std::size_t i = 0; i < 3; ++i)
      t.offset[static_cast<Eigen::Index>(i)] =
          offset->at(i).number_in(-kMaxTargetOffsetM, kMaxTargetOffsetM, "m");
  }
  t.label = t.robot_frame + " <- " +
            std::string(kit::kJointNames[static_cast<std::size_t>(t.human_joint)]);
  return t;
}

MappingTarget parse_direction(const YamlNode& node, const RobotModel& robot) {
  node.expect_keys({"robot", "human", "vertical_plane_of"});
  MappingTarget t;
  t.kind = IkTargetKind::kDirection;
  const auto [robot_from, robot_to] = pair_of(node["robot"]);
  const auto [human_from, human_to] = pair_of(node["human"]);
  t.robot_anchor = frame_name_in(robot_from, robot);
  t.robot_frame = frame_name_in(robot_to, robot);
  t.human_anchor = human_joint_in(human_from);
  t.human_joint = human_joint_in(human_to);
  if (t.robot_anchor == t.robot_frame) node["robot"].fail("a direction needs two different frames");
  if (t.human_anchor == t.human_joint) node["human"].fail("a direction needs two different joints");
  t.label = t.robot_anchor + "->" + t.robot_frame + " <- " +
            std::string(kit::kJointNames[static_cast<std::size_t>(t.human_anchor)]) + "->" +
            std::string(kit::kJointNames[static_cast<std::size_t>(t.human_joint)]);
  return t;
}

// Lowest frame of the robot at rest: a floating base stands on the floor (z = 0).
double standing_height(const RobotModel& robot) {
  double lowest = 0.0;
  for (const auto& p : frame_positions(robot, robot.rest_pose())) lowest = std::min(lowest, p.z());
  return -lowest;
}

Eigen::Vector3d kit_to_robot(const Eigen::Vector3d& mm) {
  return Eigen::Vector3d(mm.z(), mm.x(), mm.y()) / 1000.0;
}

Eigen::Matrix3d yaw_rotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// The joints on the KIT tree path from `from` to `to`, both included.
std::vector<int> kit_path(int from, int to) {
  const auto ancestors = [](int j) {
    std::vector<int> out;
    for (; j >= 0; j = kit::kParents[static_cast<std::size_t>(j)]) out.push_back(j);
    return out;
  };
  const auto up = ancestors(from);
  const auto down = ancestors(to);
  std::vector<int> path;
  for (int j : up) {
    path.push_back(j);
    const auto it = std::find(down.begin(), down.end(), j);
    if (it != down.end()) {
      path.insert(path.end(), std::make_reverse_iterator(it), down.rend());
      break;
    }
  }
  return path;
}

// The heading of a body whose left is `left` (radians about z): `previous` for a vertical line.
double heading_of_left(const Eigen::Vector3d& left, double previous) {
  if (std::hypot(left.x(), left.y()) < 1e-6) return previous;
  return std::atan2(left.y(), left.x()) - std::numbers::pi / 2.0;
}

}  // namespace

double body_heading(const std::array<Eigen::Vector3d, kit::kJointCount>& p, double previous) {
  return heading_of_left((p[kit::kLH] - p[kit::kRH]) + (p[kit::kLS] - p[kit::kRS]), previous);
}

double hips_heading(const std::array<Eigen::Vector3d, kit::kJointCount>& p, double previous) {
  return heading_of_left(p[kit::kLH] - p[kit::kRH], previous);
}

double robot_chain_length(const RobotModel& model, int from_frame, int to_frame) {
  const auto positions = frame_positions(model, model.rest_pose());
  const auto ancestors = [&](int link) {
    std::vector<int> out;
    for (; link >= 0;) {
      out.push_back(link);
      const int joint = model.links()[static_cast<std::size_t>(link)].parent_joint;
      link = joint < 0 ? -1 : model.joints()[static_cast<std::size_t>(joint)].parent_link;
    }
    return out;
  };
  const int link_a = model.frames()[static_cast<std::size_t>(from_frame)].link;
  const int link_b = model.frames()[static_cast<std::size_t>(to_frame)].link;
  const auto up = ancestors(link_a);
  const auto down = ancestors(link_b);
  // Frames of the path: from, its links up to the common ancestor, down to `to`'s link, to.
  std::vector<int> points = {from_frame};
  for (int link : up) {
    points.push_back(link);  // a link's frame index is its link index
    const auto it = std::find(down.begin(), down.end(), link);
    if (it != down.end()) {
      points.insert(points.end(), std::make_reverse_iterator(it), down.rend());
      break;
    }
  }
  points.push_back(to_frame);
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length += (positions[static_cast<std::size_t>(points[i])] -
               positions[static_cast<std::size_t>(points[i - 1])])
                  .norm();
  }
  return length;
}

double human_chain_length(const HumanFrames& human, int from_joint, int to_joint) {
  const auto path = kit_path(from_joint, to_joint);
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    double sum = 0.0;
    for (const auto& frame : human) {
      sum +=
          (frame[static_cast<std::size_t>(path[i])] - frame[static_cast<std::size_t>(path[i - 1])])
              .norm();
    }
    length += sum / static_cast<double>(human.size());
  }
  return length;
}

namespace {

// `base` (fixed, planar or floating) and `base_limits` of a mapping file.
void read_base(const YamlNode& root, Mapping& m) {
  if (const auto base = root.find("base")) {
    const auto b = base->as<std::string>();
    if (b == "fixed") {
      m.base = BaseMotion::kFixed;
    } else if (b == "planar") {
      m.base = BaseMotion::kPlanar;
    } else if (b == "floating") {
      m.base = BaseMotion::kFloating;
    } else {
      base->fail("expected fixed, planar or floating, got '" + b + "'");
    }
  }
  if (const auto limits = root.find("base_limits")) {
    if (m.base == BaseMotion::kFixed) limits->fail("a fixed base has no limits");
    limits->expect_keys({"linear_velocity", "linear_acceleration", "angular_velocity",
                         "angular_acceleration", "max_tilt"});
    BaseLimits& l = m.base_limits;
    l.linear_velocity = limits->get_or<double>("linear_velocity", l.linear_velocity);
    l.linear_acceleration = limits->get_or<double>("linear_acceleration", l.linear_acceleration);
    l.angular_velocity = limits->get_or<double>("angular_velocity", l.angular_velocity);
    l.angular_acceleration = limits->get_or<double>("angular_acceleration", l.angular_acceleration);
    l.max_tilt_rad = limits->get_or<double>("max_tilt", l.max_tilt_rad);
    for (double v : {l.linear_velocity, l.linear_acceleration, l.angular_velocity,
                     l.angular_acceleration, l.max_tilt_rad}) {
      if (!(v > 0.0)) limits->fail("every base limit must be positive");
    }
  }
}

// `body_scale`: a number, or the robot's and the human's pair of frames whose distances give it.
void read_body_scale(const YamlNode& root, const RobotModel& robot, Mapping& m) {
  if (const auto scale = root.find("body_scale")) {
    if (scale->is_scalar()) {
      m.body_scale.fixed = scale->as<double>();
      if (!(m.body_scale.fixed > 0.0)) scale->fail("must be positive");
    } else {
      scale->expect_keys({"robot", "human"});
      const auto [rf, rt] = pair_of((*scale)["robot"]);
      const auto [hf, ht] = pair_of((*scale)["human"]);
      m.body_scale.robot_from = frame_name_in(rf, robot);
      m.body_scale.robot_to = frame_name_in(rt, robot);
      m.body_scale.human_from = human_joint_in(hf);
      m.body_scale.human_to = human_joint_in(ht);
      if (m.body_scale.human_from == m.body_scale.human_to)
        (*scale)["human"].fail("needs two different joints");
      if (m.body_scale.robot_from == m.body_scale.robot_to)
        (*scale)["robot"].fail("needs two different frames");
    }
  }
}

// `regularisation` and `unreachable`: the IK's weights and the thresholds of unreachable frames.
void read_solver_settings(const YamlNode& root, Mapping& m) {
  if (const auto reg = root.find("regularisation")) {
    reg->expect_keys({"smoothness", "damping", "singular_damping", "rest", "max_iterations"});
    const auto weight = [&](std::string_view key, double fallback) {
      const auto node = reg->find(key);
      if (!node) return fallback;
      return node->number_in(0.0, kMaxWeight, "");
    };
    m.ik.smoothness_weight = weight("smoothness", m.ik.smoothness_weight);
    m.ik.damping_weight = weight("damping", m.ik.damping_weight);
    m.ik.singular_damping = weight("singular_damping", m.ik.singular_damping);
    m.ik.rest_weight = weight("rest", m.ik.rest_weight);
    m.ik.max_iterations = reg->get_or<int>("max_iterations", m.ik.max_iterations);
    if (m.ik.max_iterations < 1) (*reg)["max_iterations"].fail("must be at least 1");
  }
  if (const auto unreachable = root.find("unreachable")) {
    unreachable->expect_keys({"position_mm", "direction_deg"});
    m.trajectory.unreachable_position_mm = unreachable->number_in_or(
        "position_mm", m.trajectory.unreachable_position_mm, 1.0, 1e4, "mm");
    m.trajectory.unreachable_direction_deg = unreachable->number_in_or(
        "direction_deg", m.trajectory.unreachable_direction_deg, 0.1, 180.0, "deg");
  }
}

// `targets`: each a position or a direction, and the vertical planes directions keep to.
void read_targets(const YamlNode& root, const RobotModel& robot, Mapping& m) {
  const YamlNode targets = root["targets"];
  if (targets.size() == 0) targets.fail("a mapping needs at least one target");
  for (const YamlNode& node : targets.elements()) {
    node.expect_keys({"position", "direction", "weight"});
    if (node.has("position") == node.has("direction")) {
      node.fail("a target is either a 'position' or a 'direction'");
    }
    MappingTarget t = node.has("position") ? parse_position(node["position"], robot, m.base)
                                           : parse_direction(node["direction"], robot);
    t.weight = node.get_or<double>("weight", 1.0);
    if (!(t.weight > 0.0 && t.weight <= kMaxWeight))
      node["weight"].fail("must be above 0 and at most " + format_brief(kMaxWeight));
    m.targets.push_back(std::move(t));
  }
  // A direction's vertical plane: the position target of the frame it names.
  const std::vector<YamlNode> target_nodes = targets.elements();
  for (std::size_t i = 0; i < m.targets.size(); ++i) {
    const YamlNode& node = target_nodes[i];
    if (!node.has("direction") || !node["direction"].has("vertical_plane_of")) continue;
    const YamlNode plane = node["direction"]["vertical_plane_of"];
    const std::string frame = frame_name_in(plane, robot);
    const auto position = std::find_if(m.targets.begin(), m.targets.end(), [&](const auto& t) {
      return t.kind == IkTargetKind::kPosition && t.robot_frame == frame;
    });
    if (position == m.targets.end())
      plane.fail("no position target of the mapping moves '" + frame + "'");
    // The plane goes through the world's z axis: where a fixed base's yaw joint turns.
    if (m.base != BaseMotion::kFixed && position->human_anchor < 0)
      plane.fail(
          "needs a fixed base or an anchored position target (the plane of a moving "
          "base's arm moves with the base)");
    m.targets[i].vertical_plane_of = static_cast<int>(position - m.targets.begin());
  }
}

// `posture`: per joint of the IK model, the weight that pulls it to its rest.
void read_posture(const YamlNode& root, Mapping& m) {
  if (const auto posture = root.find("posture")) {
    if (!posture->is_map()) posture->fail("expected a map of joint name to weight");
    const std::vector<std::string>& names = m.ik_model->dof_names();
    m.ik.posture_weights.assign(names.size(), m.ik.rest_weight);
    for (const std::string& joint : posture->keys()) {
      const YamlNode node = (*posture)[joint];
      const auto at = std::find(names.begin(), names.end(), joint);
      if (at == names.end()) {
        node.fail("robot '" + m.ik_model->name() + "' has no joint '" + joint + "'" +
                  (m.base == BaseMotion::kFixed ? "" : " (base joints: base_x, base_yaw, ...)"));
      }
      const auto w = node.as<double>();
      if (w < 0.0) node.fail("a weight must not be negative, got " + std::to_string(w));
      m.ik.posture_weights[static_cast<std::size_t>(at - names.begin())] = w;
    }
  }
}

// The targets with their frames resolved in the IK model (the robot with its base joints).
void resolve_ik_targets(Mapping& m) {
  for (const MappingTarget& t : m.targets) {
    IkTarget ik;
    ik.kind = t.kind;
    ik.frame = *m.ik_model->find_frame(t.robot_frame);
    ik.anchor = t.robot_anchor.empty() ? -1 : *m.ik_model->find_frame(t.robot_anchor);
    ik.horizontal_only = t.horizontal_only;
    ik.weight = t.weight;
    ik.label = t.label;
    m.ik_targets.push_back(ik);
  }
}

}  // namespace

Mapping parse_mapping_yaml(const std::string& text, const std::string& source_name,
                           const std::filesystem::path& base_dir) {
  const YamlNode root = YamlNode::load_string(text, source_name);
  if (!root.is_map()) root.fail("expected a mapping (a map with robot, base, targets)");
  root.expect_keys({"robot", "base", "base_limits", "body_scale", "regularisation", "posture",
                    "unreachable", "targets"});
  Mapping m;
  m.source = source_name;
  const YamlNode robot_node = root["robot"];
  const std::filesystem::path robot_path = base_dir / robot_node.as<std::string>();
  if (!std::filesystem::exists(robot_path)) {
    robot_node.fail("robot file '" + robot_path.string() + "' does not exist");
  }
  m.robot = std::make_shared<const RobotModel>(load_robot_model(robot_path));
  const RobotModel& robot = *m.robot;
  read_base(root, m);
  read_body_scale(root, robot, m);
  read_solver_settings(root, m);
  read_targets(root, robot, m);
  const double height = m.base == BaseMotion::kFloating ? standing_height(robot) : 0.0;
  m.ik_model = std::make_shared<const RobotModel>(robot.with_base(m.base, m.base_limits, height));
  read_posture(root, m);
  resolve_ik_targets(m);
  return m;
}

Mapping load_mapping(const std::filesystem::path& path) {
  return parse_mapping_yaml(read_file(path), path.string(), path.parent_path());
}

Mapping with_tighter_limits(Mapping mapping, std::span<const RobotJointLimits> limits,
                            const std::string& where) {
  mapping.ik_model =
      std::make_shared<const RobotModel>(mapping.ik_model->with_tighter_limits(limits, where));
  return mapping;
}

HumanFrames human_in_robot_frame(const Motion& motion) {
  HumanFrames out(static_cast<std::size_t>(motion.frame_count()));
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j) {
      out[static_cast<std::size_t>(f)][static_cast<std::size_t>(j)] =
          kit_to_robot(motion.joint(f, j));
    }
  }
  if (out.empty()) return out;
  Eigen::Vector3d origin = out[0][kit::kRoot];
  origin.z() = 0.0;
  const Eigen::Matrix3d turn = yaw_rotation(-body_heading(out[0], 0.0));
  for (auto& frame : out) {
    for (auto& p : frame) p = turn * (p - origin);
  }
  return out;
}

namespace {

// The robot's body_scale chain over the human's, or the mapping's fixed scale.
double motion_body_scale(const Mapping& mapping, const HumanFrames& human, const RobotModel& model,
                         const std::string& source) {
  if (!mapping.body_scale.robot_from.empty()) {
    const BodyScale& b = mapping.body_scale;
    const double h = human_chain_length(human, b.human_from, b.human_to);
    if (!(h > 1e-6)) throw InputError(source, "the human chain of body_scale has zero length");
    return robot_chain_length(model, *model.find_frame(b.robot_from),
                              *model.find_frame(b.robot_to)) /
           h;
  }
  return mapping.body_scale.fixed;
}

// Per target: out.target_scale (1 for directions) and out.floor_height (the human height, m,
// an unanchored position rises from; 0 for the others). Reads out.body_scale.
void scale_targets(const Mapping& mapping, const HumanFrames& human, const RobotModel& model,
                   const std::string& source, MappedMotion& out) {
  const std::size_t count = mapping.targets.size();
  std::vector<double> floor_reference(count, 0.0);
  for (std::size_t i = 0; i < count; ++i) {
    const MappingTarget& t = mapping.targets[i];
    const auto joint = static_cast<std::size_t>(t.human_joint);
    if (t.kind == IkTargetKind::kDirection) {
      out.target_scale.push_back(1.0);
    } else if (t.human_anchor < 0) {
      out.target_scale.push_back(t.scale > 0.0 ? t.scale : out.body_scale);
      double ref = human[0][joint].z();
      if (t.floor == FloorReference::kLowest) {
        for (const auto& frame : human) ref = std::min(ref, frame[joint].z());
      }
      floor_reference[i] = ref;
    } else if (t.scale > 0.0) {
      out.target_scale.push_back(t.scale);
    } else {
      const double h = human_chain_length(human, t.human_anchor, t.human_joint);
      if (!(h > 1e-6)) {
        throw InputError(
            source, "target '" + t.label + "': the human bones from " +
                        std::string(kit::kJointNames[static_cast<std::size_t>(t.human_anchor)]) +
                        " have zero length");
      }
      const auto& ik = mapping.ik_targets[i];
      out.target_scale.push_back(robot_chain_length(model, ik.anchor, ik.frame) / h);
    }
  }
  out.floor_height = floor_reference;
}

// Row f of out.desired: every target of the human frame p, which `turn` turns into the robot's
// view. rest_positions: the IK model's frames at rest (m).
void place_targets(const Mapping& mapping, const HumanFrames::value_type& p,
                   const Eigen::Matrix3d& turn, const std::vector<Eigen::Vector3d>& rest_positions,
                   std::size_t f, MappedMotion& out) {
  for (std::size_t i = 0; i < mapping.targets.size(); ++i) {
    const MappingTarget& t = mapping.targets[i];
    const Eigen::Vector3d& joint = p[static_cast<std::size_t>(t.human_joint)];
    Eigen::Vector3d v;
    if (t.kind == IkTargetKind::kDirection) {
      v = turn * (joint - p[static_cast<std::size_t>(t.human_anchor)]);
      const double n = v.norm();
      v = n > 1e-9 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::UnitZ();
    } else if (t.human_anchor < 0) {
      const double s = out.target_scale[i];
      const double rest_z =
          rest_positions[static_cast<std::size_t>(mapping.ik_targets[i].frame)].z();
      v = {s * joint.x(), s * joint.y(), rest_z + s * (joint.z() - out.floor_height[i])};
    } else {
      v = out.target_scale[i] * (turn * (joint - p[static_cast<std::size_t>(t.human_anchor)]));
    }
    if (t.kind == IkTargetKind::kPosition) v += t.offset;
    out.desired.block<1, 3>(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(3 * i)) =
        v.transpose();
  }
}

// Directions into their vertical planes, once row `row` holds the frame's positions: the plane
// through the z axis and the position target's horizontal direction (for an anchored target,
// its vector from the anchor, which lies in the same plane).
void keep_in_vertical_planes(const Mapping& mapping, Eigen::Index row, IkTargetFrames& desired) {
  for (std::size_t i = 0; i < mapping.targets.size(); ++i) {
    const int plane = mapping.targets[i].vertical_plane_of;
    if (plane < 0) continue;
    const Eigen::Vector3d to = desired.block<1, 3>(row, 3 * plane).transpose();
    const Eigen::Vector3d horizontal(to.x(), to.y(), 0.0);
    if (horizontal.norm() < 1e-6) continue;  // straight above or below: every plane holds it
    const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ().cross(horizontal).normalized();
    Eigen::Vector3d d = desired.block<1, 3>(row, static_cast<Eigen::Index>(3 * i)).transpose();
    d -= d.dot(normal) * normal;
    // A direction across the plane keeps the plane's nearest (the horizontal one).
    d = d.norm() > 1e-6 ? Eigen::Vector3d(d.normalized())
                        : Eigen::Vector3d(horizontal.normalized());
    desired.block<1, 3>(row, static_cast<Eigen::Index>(3 * i)) = d.transpose();
  }
}

}  // namespace

MappedMotion map_motion(const Mapping& mapping, const Motion& motion, const std::string& source) {
  motion.validate(source);
  const HumanFrames human = human_in_robot_frame(motion);
  const RobotModel& model = *mapping.ik_model;
  MappedMotion out;
  out.body_scale = motion_body_scale(mapping, human, model, source);
  const auto rest_positions = frame_positions(model, model.rest_pose());
  const std::size_t frames = human.size();
  const std::size_t count = mapping.targets.size();
  scale_targets(mapping, human, model, source, out);
  out.desired.resize(static_cast<Eigen::Index>(frames), static_cast<Eigen::Index>(3 * count));
  double heading = 0.0;
  for (std::size_t f = 0; f < frames; ++f) {
    const auto& p = human[f];
    // A fixed base sees the body in its hips' heading (a turn of the whole body is not its to
    // show, the shoulders turned over the hips are: its torso's yaw); a moving base follows the
    // body in the world.
    heading = hips_heading(p, heading);
    const Eigen::Matrix3d turn =
        mapping.base == BaseMotion::kFixed ? yaw_rotation(-heading) : Eigen::Matrix3d::Identity();
    place_targets(mapping, p, turn, rest_positions, f, out);
    keep_in_vertical_planes(mapping, static_cast<Eigen::Index>(f), out.desired);
  }
  return out;
}

}  // namespace jl2p
