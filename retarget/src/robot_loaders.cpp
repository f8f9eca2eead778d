// Building a RobotModel from the project's YAML or from URDF (urdfdom).
#include <console_bridge/console.h>

#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>

#include "jl2p/retarget/robot_model.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// URDF's fixed-axis roll-pitch-yaw: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d yaml_vector3(const YamlNode& node) {
  const auto values = node.as<std::vector<double>>();
  if (values.size() != 3) node.fail("expected 3 numbers, got " + std::to_string(values.size()));
  return {values[0], values[1], values[2]};
}

// The same with every number within +-`bound` (`unit` for the message).
Eigen::Vector3d yaml_vector3_within(const YamlNode& node, double bound, std::string_view unit) {
  const Eigen::Vector3d v = yaml_vector3(node);
  for (std::size_t i = 0; i < 3; ++i) (void)node.at(i).number_in(-bound, bound, unit);
  return v;
}

// What a robot model's numbers can be: a body within 100 m of its root, angles within a few
// turns, joint ranges within 1000 rad (m), speeds and accelerations below 10^4 and 10^6.
constexpr double kMaxOriginM = 100.0;
constexpr double kMaxAngleRad = 10.0;
constexpr double kMaxJointRange = 1000.0;
constexpr double kMaxJointVelocity = 1e4;
constexpr double kMaxJointAcceleration = 1e6;

// A YAML joint's origin {xyz, rpy} (metres, radians; each optional) into `joint`.
void read_yaml_origin(const YamlNode& origin, RobotJoint& joint) {
  origin.expect_keys({"xyz", "rpy"});
  if (const auto xyz = origin.find("xyz"))
    joint.origin_translation = yaml_vector3_within(*xyz, kMaxOriginM, "m");
  if (const auto rpy = origin.find("rpy")) {
    const Eigen::Vector3d r = yaml_vector3_within(*rpy, kMaxAngleRad, "rad");
    joint.origin_rotation = rpy_rotation(r[0], r[1], r[2]);
  }
}

// A movable YAML joint's limits {lower, upper, velocity, acceleration} (a continuous joint has
// no lower and upper: unlimited); `joint` names it in the messages.
JointLimits yaml_joint_limits(const YamlNode& limits, bool continuous, const std::string& joint) {
  JointLimits l;
  if (continuous) {
    limits.expect_keys({"velocity", "acceleration"});
    l.lower = -kInf;
    l.upper = kInf;
  } else {
    limits.expect_keys({"lower", "upper", "velocity", "acceleration"});
    l.lower = limits["lower"].number_in(-kMaxJointRange, kMaxJointRange, "");
    l.upper = limits["upper"].number_in(-kMaxJointRange, kMaxJointRange, "");
    if (l.lower > l.upper) {
      limits["lower"].fail("joint '" + joint + "': lower limit " +
                           limits["lower"].as<std::string>() + " is above upper limit " +
                           limits["upper"].as<std::string>());
    }
  }
  l.velocity = limits["velocity"].number_in(-kMaxJointVelocity, kMaxJointVelocity, "");
  l.acceleration =
      limits["acceleration"].number_in(-kMaxJointAcceleration, kMaxJointAcceleration, "");
  if (l.velocity <= 0) limits["velocity"].fail("must be positive");
  if (l.acceleration <= 0) limits["acceleration"].fail("must be positive");
  return l;
}

RobotJoint yaml_joint(const YamlNode& node, std::string& parent, std::string& child) {
  node.expect_keys({"name", "type", "parent", "child", "origin", "axis", "limits", "rest"});
  RobotJoint joint;
  joint.name = node.get<std::string>("name");
  const YamlNode type_node = node["type"];
  const auto type = type_node.as<std::string>();
  const bool continuous = type == "continuous";
  const auto kind =
      continuous ? std::optional<JointKind>(JointKind::kRevolute) : parse_joint_kind(type);
  if (!kind)
    type_node.fail("unknown joint type '" + type +
                   "' (expected revolute, continuous, prismatic or fixed)");
  joint.kind = *kind;
  parent = node.get<std::string>("parent");
  child = node.get<std::string>("child");
  if (const auto origin = node.find("origin")) read_yaml_origin(*origin, joint);
  if (joint.kind == JointKind::kFixed) {
    for (const char* key : {"axis", "limits", "rest"}) {
      if (node.has(key)) node[key].fail("a fixed joint has no " + std::string(key));
    }
    return joint;
  }
  const YamlNode axis = node["axis"];
  joint.axis = yaml_vector3(axis);
  if (joint.axis.norm() < 1e-9) axis.fail("joint '" + joint.name + "': axis is zero");
  joint.limits = yaml_joint_limits(node["limits"], continuous, joint.name);
  if (const auto rest = node.find("rest")) {
    joint.rest = rest->as<double>();
    if (!joint.limits.contains(joint.rest)) rest->fail("rest position is outside the limits");
  } else {
    joint.rest = joint.limits.clamp(0.0);
  }
  return joint;
}

// Collects urdfdom's console messages so that a parse failure becomes one InputError.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty())
      first_error = text;
  }
  std::string first_error;
};

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

RobotModel parse_robot_yaml(const std::string& text, const std::string& source_name) {
  const YamlNode root = YamlNode::load_string(text, source_name);
  if (!root.is_map()) root.fail("expected a robot description (a map with name, root, joints)");
  root.expect_keys({"name", "root", "joints", "frames"});
  RobotModel model(root.get<std::string>("name"), root.get<std::string>("root"), source_name);
  const YamlNode joints = root["joints"];
  if (joints.size() == 0) joints.fail("a robot needs at least one joint");
  for (const YamlNode& node : joints.elements()) {
    std::string parent, child;
    RobotJoint joint = yaml_joint(node, parent, child);
    model.add_joint(std::move(joint), parent, child, node.where());
  }
  std::vector<YamlNode> frame_nodes;
  if (const auto frames = root.find("frames")) frame_nodes = frames->elements();
  // Tool frames go on links that exist once every joint is known.
  for (const YamlNode& node : frame_nodes) {
    node.expect_keys({"name", "link", "xyz"});
    const auto xyz = node.find("xyz");
    model.add_frame(node.get<std::string>("name"), node.get<std::string>("link"),
                    xyz ? yaml_vector3(*xyz) : Eigen::Vector3d::Zero(), node.where());
  }
  model.finalize();
  return model;
}

namespace {

// Bounding box (min, max) of a binary or ASCII STL file, in its own units; nothing when it
// cannot be read.
std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> stl_bounds(
    const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  const auto add = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  // Binary: 80-byte header, uint32 count, 50 bytes per triangle (normal, 3 vertices, attribute).
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, sizeof count);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(count) && count > 0) {
      for (std::size_t t = 0; t < count; ++t) {
        for (int v = 0; v < 3; ++v) {
          float xyz[3];
          std::memcpy(xyz, bytes.data() + 84 + 50 * t + 12 + 12 * static_cast<std::size_t>(v),
                      sizeof xyz);
          add({xyz[0], xyz[1], xyz[2]});
        }
      }
      return std::pair{lo, hi};
    }
  }
  // ASCII: "vertex x y z" lines.
  std::istringstream text(bytes);
  for (std::string word; text >> word;) {
    if (word != "vertex") continue;
    Eigen::Vector3d p;
    if (!(text >> p.x() >> p.y() >> p.z())) return std::nullopt;
    add(p);
  }
  if (!(lo.array() <= hi.array()).all()) return std::nullopt;
  return std::pair{lo, hi};
}

// The viewer's shape of a URDF visual; a mesh becomes its bounding box (an STL file given by a
// path relative to the URDF, absolute, or file://; anything else is skipped with a warning).
std::optional<LinkVisual> link_visual(const urdf::Visual& visual, const std::string& source) {
  LinkVisual v;
  const auto& o = visual.origin;
  v.origin_translation = {o.position.x, o.position.y, o.position.z};
  v.origin_rotation = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z)
                          .normalized()
                          .toRotationMatrix();
  const urdf::Geometry& g = *visual.geometry;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      v.shape = LinkVisual::Shape::kBox;
      v.size = {box.dim.x, box.dim.y, box.dim.z};
      return v;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      v.shape = LinkVisual::Shape::kCylinder;
      v.size = {c.radius, c.radius, c.length};
      return v;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(g);
      v.shape = LinkVisual::Shape::kSphere;
      v.size = Eigen::Vector3d::Constant(sphere.radius);
      return v;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      std::string file = mesh.filename;
      if (file.rfind("file://", 0) == 0) file = file.substr(7);
      const std::filesystem::path path = std::filesystem::path(file).is_absolute()
                                             ? std::filesystem::path(file)
                                             : std::filesystem::path(source).parent_path() / file;
      const auto bounds = file.find("://") == std::string::npos ? stl_bounds(path) : std::nullopt;
      if (!bounds) {
        log_warn(source, ": mesh '", mesh.filename,
                 "' is not an STL file jl2p can find; the viewer leaves it out");
        return std::nullopt;
      }
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      v.shape = LinkVisual::Shape::kBox;
      v.size = (bounds->second - bounds->first).cwiseProduct(scale);
      v.origin_translation +=
          v.origin_rotation * (0.5 * (bounds->first + bounds->second)).cwiseProduct(scale);
      return v;
    }
  }
  return std::nullopt;
}

// urdfdom's model of a URDF text; InputError with urdfdom's first error when it fails.
urdf::ModelInterfaceSharedPtr parse_urdf_model(const std::string& text,
                                               const std::string& source_name) {
  static std::mutex console_mutex;  // console_bridge's handler is process-wide
  urdf::ModelInterfaceSharedPtr urdf_model;
  {
    const std::lock_guard lock(console_mutex);
    CapturingOutput capture;
    console_bridge::useOutputHandler(&capture);
    urdf_model = urdf::parseURDF(text);
    console_bridge::restorePreviousOutputHandler();
    if (!urdf_model) {
      throw InputError(source_name,
                       "invalid URDF: " + (capture.first_error.empty()
                                               ? std::string("urdfdom could not parse it")
                                               : capture.first_error));
    }
  }
  return urdf_model;
}

// The joint names in URDF document order (the order of <joint> elements in the file), then any
// joint urdfdom knows that the scan missed, by name.
std::vector<std::string> urdf_joint_order(const std::string& text,
                                          const urdf::ModelInterface& urdf_model) {
  std::vector<std::string> order;
  for (std::size_t pos = text.find("<joint"); pos != std::string::npos;
       pos = text.find("<joint", pos + 1)) {
    const std::size_t name_at = text.find("name=", pos);
    if (name_at == std::string::npos) break;
    const char quote = text[name_at + 5];
    const std::size_t end = text.find(quote, name_at + 6);
    const std::string name = text.substr(name_at + 6, end - name_at - 6);
    if (urdf_model.joints_.count(name) &&
        std::find(order.begin(), order.end(), name) == order.end()) {
      order.push_back(name);
    }
  }
  for (const auto& [name, j] : urdf_model.joints_) {
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
  }
  return order;
}

// A URDF joint as a RobotJoint: acceleration limit `acceleration_per_velocity` x its velocity
// limit (per second), rest 0 clamped into the limits. InputError naming `where` and the joint
// for an unsupported type or a movable joint without <limit>.
RobotJoint urdf_joint(const urdf::Joint& j, const std::string& name,
                      double acceleration_per_velocity, const std::string& where) {
  RobotJoint joint;
  joint.name = name;
  const auto& p = j.parent_to_joint_origin_transform;
  joint.origin_translation = {p.position.x, p.position.y, p.position.z};
  joint.origin_rotation = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                              .normalized()
                              .toRotationMatrix();
  joint.axis = {j.axis.x, j.axis.y, j.axis.z};
  switch (j.type) {
    case urdf::Joint::REVOLUTE: joint.kind = JointKind::kRevolute; break;
    case urdf::Joint::CONTINUOUS: joint.kind = JointKind::kRevolute; break;
    case urdf::Joint::PRISMATIC: joint.kind = JointKind::kPrismatic; break;
    case urdf::Joint::FIXED: joint.kind = JointKind::kFixed; break;
    default:
      throw InputError(
          where, "joint '" + name +
                     "': type is not supported (only revolute, continuous, prismatic and fixed)");
  }
  if (joint.kind != JointKind::kFixed) {
    if (!j.limits) throw InputError(where, "joint '" + name + "': a movable joint needs a <limit>");
    if (j.type == urdf::Joint::CONTINUOUS) {
      joint.limits.lower = -kInf;
      joint.limits.upper = kInf;
    } else {
      joint.limits.lower = j.limits->lower;
      joint.limits.upper = j.limits->upper;
    }
    joint.limits.velocity = j.limits->velocity;
    joint.limits.acceleration = acceleration_per_velocity * j.limits->velocity;
    if (joint.limits.lower <= joint.limits.upper) joint.rest = joint.limits.clamp(0.0);
  }
  return joint;
}

}  // namespace

RobotModel parse_robot_urdf(const std::string& text, const std::string& source_name,
                            double acceleration_per_velocity) {
  const urdf::ModelInterfaceSharedPtr urdf_model = parse_urdf_model(text, source_name);
  const auto root_link = urdf_model->getRoot();
  if (!root_link) throw InputError(source_name, "invalid URDF: no root link");
  RobotModel model(urdf_model->getName(), root_link->name, source_name);
  // urdfdom keeps joints in a map (sorted by name); URDF document order is what a user sees,
  // so keep it: configuration order = order of <joint> elements in the file.
  for (const std::string& name : urdf_joint_order(text, *urdf_model)) {
    const std::string& where = source_name;  // the messages name the joint
    const auto& j = *urdf_model->joints_.at(name);
    RobotJoint joint = urdf_joint(j, name, acceleration_per_velocity, where);
    model.add_joint(std::move(joint), j.parent_link_name, j.child_link_name, where);
  }
  for (const auto& [link_name, link] : urdf_model->links_) {
    for (const auto& visual : link->visual_array) {
      if (!visual || !visual->geometry) continue;
      if (const auto v = link_visual(*visual, source_name)) model.add_link_visual(link_name, *v);
    }
  }
  model.finalize();
  return model;
}

RobotModel load_robot_model(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".yaml" || ext == ".yml") return parse_robot_yaml(read_file(path), path.string());
  if (ext == ".urdf") return parse_robot_urdf(read_file(path), path.string());
  throw InputError(path.string(), "unknown robot file type '" + path.extension().string() +
                                      "' (expected .yaml, .yml or .urdf)");
}

}  // namespace jl2p
