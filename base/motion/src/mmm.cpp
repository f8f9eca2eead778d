#include "jl2p/motion/mmm.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <map>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {

const std::array<std::string_view, kit::kJointCount> kMmmNodeOfKitJoint = {
    "root_joint", "BPx_joint",   "BTx_joint",   "BLNx_joint", "BUNx_joint", "LSx_joint",
    "LEx_joint",  "LWx_joint",   "RSx_joint",   "REx_joint",  "RWx_joint",  "LHx_joint",
    "LKx_joint",  "LAx_joint",   "LMrot_joint", "LFx_joint",  "RHx_joint",  "RKx_joint",
    "RAx_joint",  "RMrot_joint", "RFx_joint"};

namespace {

// An XML document with the file name, for messages "file:line: element: what".
class XmlSource {
 public:
  XmlSource(std::string_view xml, std::string source) : source_(std::move(source)), text_(xml) {
    const pugi::xml_parse_result result = doc_.load_buffer(xml.data(), xml.size());
    if (!result) {
      throw InputError(
          source_ + ":" + std::to_string(line_of(static_cast<std::size_t>(result.offset))),
          std::string("malformed XML: ") + result.description());
    }
  }
  const pugi::xml_document& doc() const { return doc_; }

  std::string where(const pugi::xml_node& node, const std::string& path) const {
    const auto offset = node.offset_debug();
    return source_ +
           (offset >= 0 ? ":" + std::to_string(line_of(static_cast<std::size_t>(offset))) : "") +
           (path.empty() ? "" : ": " + path);
  }
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& path,
                         const std::string& message) const {
    throw InputError(where(node, path), message);
  }

  pugi::xml_node child(const pugi::xml_node& node, const char* name,
                       const std::string& path) const {
    const pugi::xml_node found = node.child(name);
    if (!found) fail(node, path, "missing element <" + std::string(name) + ">");
    return found;
  }

  double number(const pugi::xml_node& node, std::string_view text, const std::string& path) const {
    double value = 0;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (first != last && *first == '+') ++first;
    const auto result = std::from_chars(first, last, value);
    if (text.empty() || result.ec != std::errc() || result.ptr != last || !std::isfinite(value)) {
      fail(node, path, "'" + std::string(text) + "' is not a finite number");
    }
    return value;
  }

  double attribute_number(const pugi::xml_node& node, const char* name,
                          const std::string& path) const {
    const pugi::xml_attribute attribute = node.attribute(name);
    if (!attribute) fail(node, path, "missing attribute '" + std::string(name) + "'");
    return number(node, attribute.value(), path + "@" + name);
  }

  // The whitespace-separated numbers of an element's text; exactly `expected` of them unless < 0.
  std::vector<double> numbers(const pugi::xml_node& node, const std::string& path,
                              long expected) const {
    std::vector<double> values;
    const std::string_view text = node.text().get();
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      const std::size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i > start) values.push_back(number(node, text.substr(start, i - start), path));
    }
    if (expected >= 0 && static_cast<long>(values.size()) != expected) {
      fail(node, path,
           std::to_string(values.size()) + " values, expected " + std::to_string(expected));
    }
    return values;
  }

 private:
  int line_of(std::size_t offset) const {
    return 1 + static_cast<int>(std::count(
                   text_.begin(), text_.begin() + static_cast<long>(std::min(offset, text_.size())),
                   '\n'));
  }
  std::string source_;
  std::string_view text_;
  pugi::xml_document doc_;
};

Eigen::Vector3d unit_vector(const XmlSource& xml, const pugi::xml_node& node,
                            const std::string& path) {
  const Eigen::Vector3d v(xml.attribute_number(node, "x", path),
                          xml.attribute_number(node, "y", path),
                          xml.attribute_number(node, "z", path));
  if (v.norm() < 1e-12) xml.fail(node, path, "zero vector");
  return v.normalized();
}

Eigen::Isometry3d node_transform(const XmlSource& xml, const pugi::xml_node& transform,
                                 const std::string& path) {
  const pugi::xml_node matrix = transform.child("Matrix4x4");
  if (!matrix) {
    const pugi::xml_node first = transform.first_child();
    xml.fail(transform, path,
             std::string("unsupported transform <") + (first ? first.name() : "") +
                 "> (expected <Matrix4x4>)");
  }
  const std::string units = matrix.attribute("units").as_string("mm");
  double to_mm = 1.0;
  if (units == "m" || units == "meter") {
    to_mm = 1000.0;
  } else if (units != "mm" && units != "millimeter") {
    xml.fail(matrix, path + "/Matrix4x4@units", "unknown units '" + units + "' (expected mm or m)");
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    const std::string row_name = "row" + std::to_string(r + 1);
    const pugi::xml_node row = xml.child(matrix, row_name.c_str(), path + "/Matrix4x4");
    for (int c = 0; c < 4; ++c) {
      const std::string column = "c" + std::to_string(c + 1);
      m(r, c) = xml.attribute_number(row, column.c_str(), path + "/Matrix4x4/" + row_name);
    }
  }
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  if ((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() >
      1e-4) {
    xml.fail(matrix, path + "/Matrix4x4", "rotation part is not orthonormal");
  }
  result.linear() = rotation;
  result.translation() = m.topRightCorner<3, 1>() * to_mm;
  return result;
}

}  // namespace

int MmmModel::find(std::string_view name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

MmmModel parse_mmm_model(std::string_view text, const std::string& source) {
  const XmlSource xml(text, source);
  const pugi::xml_node robot = xml.doc().child("Robot");
  if (!robot) throw InputError(source, "not an MMM reference model: no <Robot> element");
  const std::string root_name = robot.attribute("RootNode").as_string();
  if (root_name.empty()) xml.fail(robot, "Robot@RootNode", "missing attribute");
  std::map<std::string, pugi::xml_node, std::less<>> by_name;
  for (const pugi::xml_node node : robot.children("RobotNode")) {
    const std::string name = node.attribute("name").as_string();
    if (name.empty()) xml.fail(node, "RobotNode@name", "missing attribute");
    if (!by_name.emplace(name, node).second)
      xml.fail(node, "RobotNode '" + name + "'", "defined twice");
  }
  if (!by_name.contains(root_name))
    xml.fail(robot, "Robot@RootNode", "no RobotNode named '" + root_name + "'");

  // Breadth first from the root, so parents precede children; a node reached twice is a cycle.
  MmmModel model;
  std::deque<std::pair<std::string, int>> pending = {{root_name, -1}};
  while (!pending.empty()) {
    const auto [name, parent] = pending.front();
    pending.pop_front();
    const auto it = by_name.find(name);
    if (model.find(name) >= 0)
      xml.fail(it->second, "RobotNode '" + name + "'", "is the child of two nodes (or of itself)");
    const pugi::xml_node node = it->second;
    const std::string path = "RobotNode '" + name + "'";
    MmmNode parsed;
    parsed.name = name;
    parsed.parent = parent;
    if (const pugi::xml_node transform = node.child("Transform"))
      parsed.transform = node_transform(xml, transform, path + "/Transform");
    if (const pugi::xml_node joint = node.child("Joint")) {
      const std::string type = joint.attribute("type").as_string("fixed");
      if (type == "revolute") {
        parsed.kind = MmmNode::Kind::kRevolute;
        parsed.axis =
            unit_vector(xml, xml.child(joint, "axis", path + "/Joint"), path + "/Joint/axis");
      } else if (type == "prismatic") {
        parsed.kind = MmmNode::Kind::kPrismatic;
        parsed.axis = unit_vector(xml, xml.child(joint, "translationdirection", path + "/Joint"),
                                  path + "/Joint/translationdirection");
      } else if (type != "fixed") {
        xml.fail(joint, path + "/Joint@type",
                 "unknown joint type '" + type + "' (expected revolute, prismatic or fixed)");
      }
    }
    model.nodes.push_back(std::move(parsed));
    const int index = static_cast<int>(model.nodes.size()) - 1;
    for (const pugi::xml_node child : node.children("Child")) {
      const std::string child_name = child.attribute("name").as_string();
      if (!by_name.contains(child_name))
        xml.fail(child, path + "/Child", "no RobotNode named '" + child_name + "'");
      pending.emplace_back(child_name, index);
    }
  }
  return model;
}

MmmModel load_mmm_model(const std::filesystem::path& path) {
  return parse_mmm_model(read_file(path), path.string());
}

namespace {

// The first <Motion> of the <MMM> element that has a <JointOrder>.
pugi::xml_node motion_with_joint_order(const XmlSource& xml, const pugi::xml_node& root) {
  for (const pugi::xml_node candidate : root.children("Motion")) {
    if (candidate.child("JointOrder")) return candidate;
  }
  xml.fail(root, "MMM", "no <Motion> with a <JointOrder>");
}

// ModelProcessorConfig/Height: the subject's height, m, within 0.5..2.5.
double subject_height_m(const XmlSource& xml, const pugi::xml_node& motion_node) {
  const pugi::xml_node config = xml.child(motion_node, "ModelProcessorConfig", "Motion");
  const pugi::xml_node height = xml.child(config, "Height", "Motion/ModelProcessorConfig");
  const double height_m =
      xml.number(height, height.text().get(), "Motion/ModelProcessorConfig/Height");
  if (height_m < 0.5 || height_m > 2.5) {
    xml.fail(height, "Motion/ModelProcessorConfig/Height",
             "subject height " + format_number(height_m) + " m is outside 0.5..2.5 m");
  }
  return height_m;
}

// The names of <JointOrder>, in order, each once.
std::vector<std::string> joint_order(const XmlSource& xml, const pugi::xml_node& motion_node) {
  std::vector<std::string> names;
  for (const pugi::xml_node joint : motion_node.child("JointOrder").children("Joint")) {
    const std::string name = joint.attribute("name").as_string();
    if (name.empty()) xml.fail(joint, "Motion/JointOrder/Joint@name", "missing attribute");
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      xml.fail(joint, "Motion/JointOrder", "joint '" + name + "' listed twice");
    }
    names.push_back(name);
  }
  return names;
}

// The values of every <MotionFrame>, frame after frame (row major).
struct FrameValues {
  std::vector<double> root_position;  // 3 per frame
  std::vector<double> root_rotation;  // 3 per frame
  std::vector<double> angles;         // one per JointOrder joint per frame
};

// Reads each <MotionFrame>: its Timestep onto motion.timesteps_s, its root pose and joint
// positions (one per motion.joint_names) into the result.
FrameValues read_motion_frames(const XmlSource& xml, const pugi::xml_node& frames,
                               MmmMotion& motion) {
  const auto joint_count = static_cast<long>(motion.joint_names.size());
  FrameValues values;
  for (const pugi::xml_node frame : frames.children("MotionFrame")) {
    const std::string path = "MotionFrame[" + std::to_string(motion.timesteps_s.size()) + "]";
    const pugi::xml_node timestep = xml.child(frame, "Timestep", path);
    motion.timesteps_s.push_back(xml.number(timestep, timestep.text().get(), path + "/Timestep"));
    for (const double v :
         xml.numbers(xml.child(frame, "RootPosition", path), path + "/RootPosition", 3))
      values.root_position.push_back(v);
    for (const double v :
         xml.numbers(xml.child(frame, "RootRotation", path), path + "/RootRotation", 3))
      values.root_rotation.push_back(v);
    const pugi::xml_node joint_position = frame.child("JointPosition");
    if (joint_count > 0 || joint_position) {
      for (const double v : xml.numbers(xml.child(frame, "JointPosition", path),
                                        path + "/JointPosition", joint_count)) {
        values.angles.push_back(v);
      }
    }
  }
  return values;
}

// At least one frame, timesteps strictly increasing and evenly spaced (a Motion has one frame
// rate; 1% of a step of slack).
void check_timesteps(const XmlSource& xml, const pugi::xml_node& frames,
                     const std::vector<double>& timesteps_s) {
  const int count = static_cast<int>(timesteps_s.size());
  if (count == 0) xml.fail(frames, "Motion/MotionFrames", "no <MotionFrame>");
  for (int f = 1; f < count; ++f) {
    if (!(timesteps_s[static_cast<std::size_t>(f)] >
          timesteps_s[static_cast<std::size_t>(f - 1)])) {
      xml.fail(frames, "MotionFrame[" + std::to_string(f) + "]/Timestep",
               "timesteps do not increase");
    }
  }
  if (count > 1) {
    const double step = (timesteps_s.back() - timesteps_s.front()) / (count - 1);
    for (int f = 1; f < count; ++f) {
      const double dt =
          timesteps_s[static_cast<std::size_t>(f)] - timesteps_s[static_cast<std::size_t>(f - 1)];
      if (std::abs(dt - step) > 0.01 * step) {
        xml.fail(frames, "MotionFrame[" + std::to_string(f) + "]/Timestep",
                 "frames are not evenly spaced (step " + format_number(dt) + " s, mean " +
                     format_number(step) + " s)");
      }
    }
  }
}

}  // namespace

MmmMotion parse_mmm_motion(std::string_view text, const std::string& source) {
  const XmlSource xml(text, source);
  const pugi::xml_node root = xml.doc().child("MMM");
  if (!root) throw InputError(source, "not an MMM motion file: no <MMM> element");
  const pugi::xml_node motion_node = motion_with_joint_order(xml, root);
  MmmMotion motion;
  motion.height_m = subject_height_m(xml, motion_node);
  motion.joint_names = joint_order(xml, motion_node);
  const pugi::xml_node frames = xml.child(motion_node, "MotionFrames", "Motion");
  const auto joint_count = static_cast<long>(motion.joint_names.size());
  const FrameValues values = read_motion_frames(xml, frames, motion);
  check_timesteps(xml, frames, motion.timesteps_s);
  const int count = motion.frame_count();
  motion.root_position_mm =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
          values.root_position.data(), count, 3);
  motion.root_rotation_rad =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
          values.root_rotation.data(), count, 3);
  motion.joint_angles.resize(count, joint_count);
  if (joint_count > 0) {
    motion.joint_angles =
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            values.angles.data(), count, joint_count);
  }
  return motion;
}

MmmMotion load_mmm_motion(const std::filesystem::path& path) {
  return parse_mmm_motion(read_file(path), path.string());
}

void face_forward_at_frame_zero(Motion& motion) {
  if (motion.frame_count() == 0) return;
  const Eigen::Vector3d across = (motion.joint(0, kit::kLH) - motion.joint(0, kit::kRH)) +
                                 (motion.joint(0, kit::kLS) - motion.joint(0, kit::kRS));
  // Left is +X when facing +Z with y up, so forward = left x up.
  const Eigen::Vector3d forward = across.cross(Eigen::Vector3d::UnitY());
  const double heading = std::atan2(forward.x(), forward.z());  // rad from +Z towards +X
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d origin(motion.joint(0, kit::kRoot).x(), 0.0,
                               motion.joint(0, kit::kRoot).z());
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j)
      motion.set_joint(f, j, turn * (motion.joint(f, j) - origin));
  }
}

namespace {

// Which motion column drives each model node (-1: held at 0); InputError for a motion joint
// the model does not have.
std::vector<int> motion_column_of_node(const MmmModel& model, const MmmMotion& mmm,
                                       const std::string& source) {
  std::vector<int> column_of_node(model.nodes.size(), -1);
  for (std::size_t c = 0; c < mmm.joint_names.size(); ++c) {
    const int node = model.find(mmm.joint_names[c]);
    if (node < 0) {
      throw InputError(source + ": JointOrder",
                       "joint '" + mmm.joint_names[c] + "' is not in the MMM reference model");
    }
    column_of_node[static_cast<std::size_t>(node)] = static_cast<int>(c);
  }
  return column_of_node;
}

// The model node at each KIT joint (kMmmNodeOfKitJoint); InputError when one is missing.
std::array<int, kit::kJointCount> node_of_kit_joint(const MmmModel& model,
                                                    const std::string& source) {
  std::array<int, kit::kJointCount> node_of_joint{};
  for (int j = 0; j < kit::kJointCount; ++j) {
    node_of_joint[static_cast<std::size_t>(j)] =
        model.find(kMmmNodeOfKitJoint[static_cast<std::size_t>(j)]);
    if (node_of_joint[static_cast<std::size_t>(j)] < 0) {
      throw InputError(source, "MMM reference model has no node '" +
                                   std::string(kMmmNodeOfKitJoint[static_cast<std::size_t>(j)]) +
                                   "' for KIT joint " +
                                   std::string(kit::kJointNames[static_cast<std::size_t>(j)]));
    }
  }
  return node_of_joint;
}

// The root's pose in frame `f`: roll-pitch-yaw rotation (rad) and position (mm), z up.
Eigen::Isometry3d mmm_root_pose(const MmmMotion& mmm, int f) {
  const Eigen::Vector3d rpy = mmm.root_rotation_rad.row(f).transpose();
  Eigen::Isometry3d root_pose = Eigen::Isometry3d::Identity();
  root_pose.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  root_pose.translation() = mmm.root_position_mm.row(f).transpose();
  return root_pose;
}

// Every model node's pose in one frame, parents before children (MMM frame, mm, z up).
struct NodePoses {
  std::vector<Eigen::Isometry3d> global;  // the node's frame after its joint
  std::vector<Eigen::Vector3d> origin;    // the node's origin (before its joint moves it)
};

// Forward kinematics of frame `f`: each node's offset (scaled by `offset_scale`) from its
// parent, then its joint at the driving column's value.
void pose_nodes(const MmmModel& model, const MmmMotion& mmm, const std::vector<int>& column_of_node,
                double offset_scale, int f, NodePoses& poses) {
  const Eigen::Isometry3d root_pose = mmm_root_pose(mmm, f);
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const MmmNode& node = model.nodes[n];
    Eigen::Isometry3d offset = node.transform;
    offset.translation() *= offset_scale;
    const Eigen::Isometry3d placed =
        (node.parent < 0 ? root_pose : poses.global[static_cast<std::size_t>(node.parent)]) *
        offset;
    poses.origin[n] = placed.translation();
    const int column = column_of_node[n];
    const double q = column < 0 ? 0.0 : mmm.joint_angles(f, column);
    Eigen::Isometry3d joint = Eigen::Isometry3d::Identity();
    if (node.kind == MmmNode::Kind::kRevolute)
      joint.linear() = Eigen::AngleAxisd(q, node.axis).toRotationMatrix();
    if (node.kind == MmmNode::Kind::kPrismatic) joint.translation() = node.axis * q * offset_scale;
    poses.global[n] = placed * joint;
  }
}

// Moves the motion up or down so that the lowest foot joint of any frame is at y = 0.
void put_lowest_foot_on_floor(Motion& motion) {
  const int frames = motion.frame_count();
  double lowest = motion.joint(0, kit::kLA).y();
  for (int f = 0; f < frames; ++f) {
    for (const int j : {kit::kLA, kit::kLMrot, kit::kLF, kit::kRA, kit::kRMrot, kit::kRF})
      lowest = std::min(lowest, motion.joint(f, j).y());
  }
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < kit::kJointCount; ++j) motion.positions()(f, 3 * j + 1) -= lowest;
  }
}

}  // namespace

Motion kit_motion_from_mmm(const MmmModel& model, const MmmMotion& mmm, KitScale scale,
                           const std::string& source) {
  const std::vector<int> column_of_node = motion_column_of_node(model, mmm, source);
  const std::array<int, kit::kJointCount> node_of_joint = node_of_kit_joint(model, source);
  const double offset_scale = scale == KitScale::kSubjectHeight ? mmm.height_m : 1.0;
  // z up (MMM) to y up: a rotation of -90 degrees about x, (x, y, z) -> (x, z, -y).
  Eigen::Matrix3d z_up_to_y_up;
  z_up_to_y_up << 1, 0, 0, 0, 0, 1, 0, -1, 0;

  const int frames = mmm.frame_count();
  const double fps =
      frames > 1 ? (frames - 1) / (mmm.timesteps_s.back() - mmm.timesteps_s.front()) : 100.0;
  Motion motion(frames, fps);
  NodePoses poses{std::vector<Eigen::Isometry3d>(model.nodes.size()),
                  std::vector<Eigen::Vector3d>(model.nodes.size())};
  for (int f = 0; f < frames; ++f) {
    pose_nodes(model, mmm, column_of_node, offset_scale, f, poses);
    for (int j = 0; j < kit::kJointCount; ++j) {
      motion.set_joint(
          f, j,
          z_up_to_y_up *
              poses.origin[static_cast<std::size_t>(node_of_joint[static_cast<std::size_t>(j)])]);
    }
  }
  if (scale == KitScale::kReference) put_lowest_foot_on_floor(motion);
  face_forward_at_frame_zero(motion);
  motion.validate(source);
  return motion;
}

}  // namespace jl2p
