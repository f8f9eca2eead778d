#include "jl2p/viz/viewer.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "canvas.hpp"
#include "jl2p/retarget/kinematics.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/viz/file_names.hpp"
#include "skeleton_style.hpp"
#include "viewer_page.hpp"

namespace jl2p::viz {
namespace {

using nlohmann::json;

// Coordinates to 0.1 mm: finer than any motion capture, and it keeps the page small.
double round_mm(double value) {
  return std::round(value * 10.0) / 10.0;
}
double round_to(double value, double quantum) {
  return std::round(value / quantum) * quantum;
}

json human_json(const Motion& motion) {
  json joints = json::array(), parents = json::array(), sides = json::array();
  for (int j = 0; j < kit::kJointCount; ++j) {
    joints.push_back(std::string(kit::kJointNames[static_cast<std::size_t>(j)]));
    parents.push_back(kit::kParents[static_cast<std::size_t>(j)]);
    const BodySide side = body_side(j);
    sides.push_back(side == BodySide::kLeft    ? "left"
                    : side == BodySide::kRight ? "right"
                                               : "centre");
  }
  json frames = json::array();
  for (int f = 0; f < motion.frame_count(); ++f) {
    json row = json::array();
    for (int c = 0; c < 3 * kit::kJointCount; ++c)
      row.push_back(round_mm(motion.positions()(f, c)));
    frames.push_back(std::move(row));
  }
  return {{"fps", motion.fps()}, {"joints", joints}, {"parents", parents},
          {"sides", sides},      {"frames", frames}, {"labels", motion.labels()}};
}

// The trajectory's joints: name, unit, values per step (revolute in degrees, prismatic in
// metres) and the position limits where known.
json trajectory_joints_json(const JointTrajectory& t) {
  json joints = json::array();
  for (int j = 0; j < t.joint_count(); ++j) {
    const bool prismatic = t.joint_kind(j) == JointKind::kPrismatic;
    // Revolute joints are shown in degrees, prismatic ones in metres.
    const double to_unit = prismatic ? 1.0 : 180.0 / std::numbers::pi;
    json values = json::array();
    for (int s = 0; s < t.step_count(); ++s)
      values.push_back(round_to(t.positions(s, j) * to_unit, 1e-3));
    json joint = {{"name", t.joint_names[static_cast<std::size_t>(j)]},
                  {"unit", prismatic ? "m" : "deg"},
                  {"values", values}};
    if (static_cast<std::size_t>(j) < t.limits.size()) {
      const JointLimits& l = t.limits[static_cast<std::size_t>(j)];
      // Unlimited (continuous) joints get null limits and no limit lines.
      joint["lower"] = std::isfinite(l.lower) ? json(l.lower * to_unit) : json(nullptr);
      joint["upper"] = std::isfinite(l.upper) ? json(l.upper * to_unit) : json(nullptr);
    }
    joints.push_back(std::move(joint));
  }
  return joints;
}

// The robot's visual shapes with their points per step (mm, to 0.1).
json visuals_json(const std::vector<RobotVisual>& robot_visuals) {
  json visuals = json::array();
  for (const RobotVisual& v : robot_visuals) {
    json steps = json::array();
    for (Eigen::Index s = 0; s < v.points.rows(); ++s) {
      json row = json::array();
      for (Eigen::Index c = 0; c < v.points.cols(); ++c)
        row.push_back(round_to(v.points(s, c), 0.1));
      steps.push_back(std::move(row));
    }
    visuals.push_back({{"shape", v.shape},
                       {"side", v.side},
                       {"radius", round_to(v.radius_mm, 0.1)},
                       {"frames", std::move(steps)}});
  }
  return visuals;
}

json robot_json(const RobotAnimation& robot) {
  const JointTrajectory& t = robot.trajectory;
  json frames = json::array();
  for (Eigen::Index s = 0; s < robot.point_positions.rows(); ++s) {
    json row = json::array();
    for (Eigen::Index c = 0; c < robot.point_positions.cols(); ++c) {
      row.push_back(round_mm(robot.point_positions(s, c)));
    }
    frames.push_back(std::move(row));
  }
  const json joints = trajectory_joints_json(t);
  json visible = json::array();
  for (const bool v : robot.point_visible) visible.push_back(v);
  const json visuals = visuals_json(robot.visuals);
  json bodies = json::array();
  for (const RobotBody& b : robot.bodies) {
    bodies.push_back(
        {{"from", b.from}, {"to", b.to}, {"radius", round_to(b.radius_mm, 0.1)}, {"side", b.side}});
  }
  return {{"name", robot.name},
          {"times", t.times_s},
          {"points", robot.point_names},
          {"parents", robot.point_parents},
          {"visible", visible},
          {"frames", frames},
          {"joints", joints},
          {"human_frame", robot.human_frame},
          {"bodies", bodies},
          {"visuals", visuals}};
}

}  // namespace

namespace {

// Where each drawn point of the robot hangs: a link (its origin) or a tool frame (an offset from
// its link), by point.
struct PointFrames {
  std::vector<int> link;
  std::vector<Eigen::Vector3d> offset;  // m, in the link's frame
};

// The points of the robot: link origins first, then the tool frames (offset from their link).
PointFrames add_points(const RobotModel& model, RobotAnimation& a) {
  const auto& links = model.links();
  PointFrames frames;
  for (std::size_t l = 0; l < links.size(); ++l) {
    a.point_names.push_back(links[l].name);
    const int joint = links[l].parent_joint;
    a.point_parents.push_back(
        joint < 0 ? -1 : model.joints()[static_cast<std::size_t>(joint)].parent_link);
    frames.link.push_back(static_cast<int>(l));
    frames.offset.push_back(Eigen::Vector3d::Zero());
  }
  for (const RobotFrame& f : model.frames()) {
    if (f.offset.isZero() && static_cast<std::size_t>(f.link) < links.size() &&
        links[static_cast<std::size_t>(f.link)].name == f.name) {
      continue;  // a link's own frame, already a point
    }
    a.point_names.push_back(f.name);
    a.point_parents.push_back(f.link);
    frames.link.push_back(f.link);
    frames.offset.push_back(f.offset);
  }
  return frames;
}

// The robot as loaded starts at its own root link; the links before it (the world and a moving
// base's virtual links) stay hidden, as do lines into them.
void mark_visible(const Mapping& mapping, const RobotModel& model, RobotAnimation& a) {
  const auto& robot_links = mapping.robot->links();
  const int root =
      model.find_link(robot_links[static_cast<std::size_t>(mapping.robot->root_link())].name)
          .value_or(model.root_link());
  a.point_visible.assign(a.point_names.size(), false);
  for (std::size_t p = 0; p < a.point_names.size(); ++p) {
    const int parent = a.point_parents[p];
    a.point_visible[p] =
        static_cast<int>(p) == root || (parent >= 0 && parent < static_cast<int>(p) &&
                                        a.point_visible[static_cast<std::size_t>(parent)]);
    if (static_cast<int>(p) == root) a.point_parents[p] = -1;
  }
}

// Viewer coordinates (mm, y up, the person's axes) of a point in the robot's world (m, z up).
Eigen::RowVector3d viewer_point(const Eigen::Vector3d& w) {
  return 1000.0 * Eigen::RowVector3d(w.y(), w.z(), w.x());
}

// Every point at every step of the trajectory.
void place_points(const RobotModel& model, const JointTrajectory& t, const PointFrames& frames,
                  RobotAnimation& a) {
  const auto points = static_cast<Eigen::Index>(a.point_names.size());
  a.point_positions.resize(t.step_count(), 3 * points);
  KinematicsWorkspace<double> ws(model);
  for (int s = 0; s < t.step_count(); ++s) {
    const Eigen::VectorXd q = t.positions.row(s).transpose();
    forward_kinematics(model, q.data(), ws);
    for (Eigen::Index p = 0; p < points; ++p) {
      const auto link = static_cast<std::size_t>(frames.link[static_cast<std::size_t>(p)]);
      const Eigen::Vector3d w = ws.link_translation[link] +
                                ws.link_rotation[link] * frames.offset[static_cast<std::size_t>(p)];
      a.point_positions.block<1, 3>(s, 3 * p) = viewer_point(w);
    }
  }
}

const char* side_of(const std::string& name) {
  if (name.rfind("l_", 0) == 0 || name.rfind("left", 0) == 0) return "left";
  if (name.rfind("r_", 0) == 0 || name.rfind("right", 0) == 0) return "right";
  return "centre";
}

// Bodies: a capsule per visible segment whose link has no visual, of radius 3.5% of the robot's
// height at rest (10-45 mm).
void add_bodies(const RobotModel& model, const PointFrames& frames, RobotAnimation& a) {
  const auto rest = frame_positions(model, model.rest_pose());
  double low = 0.0, high = 0.0;
  for (const auto& p : rest) {
    low = std::min(low, p.z());
    high = std::max(high, p.z());
  }
  const double radius = std::clamp(0.035 * 1000.0 * (high - low), 10.0, 45.0);
  for (std::size_t p = 0; p < a.point_names.size(); ++p) {
    const int parent = a.point_parents[p];
    if (parent < 0 || !a.point_visible[p] || !a.point_visible[static_cast<std::size_t>(parent)])
      continue;
    // A link drawn by its visuals (a tool point on it too) needs no capsule.
    if (!model.visuals_of(frames.link[p]).empty()) continue;
    a.bodies.push_back({parent, static_cast<int>(p), radius, side_of(a.point_names[p])});
  }
}

// A visual's local points (box corners, cylinder ends, sphere centre) and where it hangs.
struct VisualCorners {
  int link;
  LinkVisual visual;
  std::vector<Eigen::Vector3d> local;  // in the visual's frame, m
};

// The URDF visuals of the visible links, with room for their points at every step.
std::vector<VisualCorners> add_visuals(const RobotModel& model, int steps, RobotAnimation& a) {
  std::vector<VisualCorners> corners;
  const auto& links = model.links();
  for (std::size_t l = 0; l < links.size(); ++l) {
    if (!a.point_visible[l]) continue;
    for (const LinkVisual& v : model.visuals_of(static_cast<int>(l))) {
      RobotVisual out;
      out.side = side_of(links[l].name);
      std::vector<Eigen::Vector3d> local;
      if (v.shape == LinkVisual::Shape::kBox) {
        out.shape = "box";
        for (int c = 0; c < 8; ++c) {
          local.push_back(0.5 * Eigen::Vector3d((c & 1) ? v.size.x() : -v.size.x(),
                                                (c & 2) ? v.size.y() : -v.size.y(),
                                                (c & 4) ? v.size.z() : -v.size.z()));
        }
      } else if (v.shape == LinkVisual::Shape::kCylinder) {
        out.shape = "cylinder";
        out.radius_mm = 1000.0 * v.size.x();
        local = {Eigen::Vector3d(0, 0, -0.5 * v.size.z()), Eigen::Vector3d(0, 0, 0.5 * v.size.z())};
      } else {
        out.shape = "sphere";
        out.radius_mm = 1000.0 * v.size.x();
        local = {Eigen::Vector3d::Zero()};
      }
      out.points.resize(steps, 3 * static_cast<Eigen::Index>(local.size()));
      a.visuals.push_back(std::move(out));
      corners.push_back({static_cast<int>(l), v, std::move(local)});
    }
  }
  return corners;
}

// Every visual's points at every step of the trajectory.
void place_visuals(const RobotModel& model, const JointTrajectory& t,
                   const std::vector<VisualCorners>& corners, RobotAnimation& a) {
  KinematicsWorkspace<double> ws(model);
  for (int s = 0; s < t.step_count() && !corners.empty(); ++s) {
    const Eigen::VectorXd q = t.positions.row(s).transpose();
    forward_kinematics(model, q.data(), ws);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const VisualCorners& c = corners[i];
      const auto link = static_cast<std::size_t>(c.link);
      const Eigen::Matrix3d rotation = ws.link_rotation[link] * c.visual.origin_rotation;
      const Eigen::Vector3d origin =
          ws.link_translation[link] + ws.link_rotation[link] * c.visual.origin_translation;
      for (std::size_t k = 0; k < c.local.size(); ++k) {
        a.visuals[i].points.block<1, 3>(s, 3 * static_cast<Eigen::Index>(k)) =
            viewer_point(origin + rotation * c.local[k]);
      }
    }
  }
}

}  // namespace

RobotAnimation animate_robot(const Mapping& mapping, const RetargetResult& result) {
  const RobotModel& model = *mapping.ik_model;
  const JointTrajectory& t = result.ik.trajectory;
  RobotAnimation a;
  a.name = model.name();
  a.trajectory = t;
  const PointFrames frames = add_points(model, a);
  mark_visible(mapping, model, a);
  place_points(model, t, frames, a);
  add_bodies(model, frames, a);
  place_visuals(model, t, add_visuals(model, t.step_count(), a), a);
  // Which human frame goes with each step: the one the last frame solved at or before it
  // follows (time scaling may hold a human frame over several steps).
  a.human_frame.assign(static_cast<std::size_t>(t.step_count()), 0);
  for (std::size_t k = 0; k < result.ik.frames.size(); ++k) {
    const int step = result.ik.frames[k].step;
    const int human = static_cast<int>(std::lround(result.human_frames[k]));
    for (int s = step; s < t.step_count(); ++s) a.human_frame[static_cast<std::size_t>(s)] = human;
  }
  return a;
}

std::string viewer_html(const ViewerScene& scene, const std::string& source) {
  scene.human.validate(source);
  json data = {{"title", scene.title}, {"human", human_json(scene.human)}};
  data["robot"] = scene.robot ? robot_json(*scene.robot) : json(nullptr);
  // "</" would end the <script> element early; "<\/" is the same JSON string.
  std::string text = data.dump(-1, ' ', true, json::error_handler_t::replace);
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3)) {
    text.replace(at, 2, "<\\/");
  }
  std::string page(kViewerPageTemplate);
  const std::size_t at = page.find(kViewerSceneToken);
  if (at == std::string::npos)
    throw RuntimeError("viewer", "the page template lost its scene token");
  page.replace(at, kViewerSceneToken.size(), text);
  return page;
}

void check_viewer_file_name(const std::filesystem::path& out) {
  const std::string ext = lower_extension(out);
  if (ext != ".html" && ext != ".htm") {
    throw InputError(out.string(), "the viewer is an HTML page: name it .html");
  }
}

void write_viewer_html(const std::filesystem::path& out, const ViewerScene& scene,
                       const std::string& source, Overwrite overwrite) {
  check_viewer_file_name(out);
  const std::string page = viewer_html(scene, source);
  write_file_atomically(out, overwrite, [&](std::ostream& stream) { stream << page; });
}

}  // namespace jl2p::viz
