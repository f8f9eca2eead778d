// The motion viewer: one self-contained HTML page (inline CSS and JavaScript, data embedded as
// JSON, no network fetch, no external library) that animates a human motion in 3D and, when a
// robot is given, the retargeted robot's stick figure beside it with its joint-angle plots.
//
// The page: drag to orbit, wheel to zoom, play/pause (space), step a frame back or on (left and
// right arrows), first and last frame (Home, End), a time slider, a speed choice; VIEW.html#t=1.5
// opens it paused at 1.5 s. The human (KIT skeleton, mm, y up) is drawn with its root's path on
// the floor; the robot by its URDF visual geometry where it has it (boxes, cylinders, spheres;
// meshes as bounding boxes) and capsules along its kinematic chain between its link origins
// elsewhere (forward kinematics of each step's joint positions), left blue and right red as the
// human, standing on the floor grid. The joint plots show each joint's position over time (revolute
// in degrees, prismatic in metres) with its lower and upper position limits as dashed red lines.
//
// On load the page checks itself and writes the result, as JSON, into the hidden element
// <pre id="jl2p-selftest">: {"ok", "errors", "drawn_pixels", "hash_first", "hash_later",
// "changed", "robot_bodies", "start_time"} (pixels that differ from the background in the 3D
// view at time 0; FNV-1a hashes of the view's pixels at time 0 and at 60% of the duration; the
// robot bodies drawn; the time the page opened at, from #t=). Script errors and console.error
// messages are also shown in a red banner (<pre id="jl2p-errors">).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/motion/motion.hpp"
#include "jl2p/retarget/mapping.hpp"
#include "jl2p/retarget/retarget.hpp"
#include "jl2p/trajectory/joint_trajectory.hpp"
#include "jl2p/util/atomic_file.hpp"

namespace jl2p::viz {

// A body of the robot as the viewer draws it: a capsule along the kinematic chain, from a
// point's parent point (`from`) to the point (`to`), `radius_mm` thick on each side. Sides by the
// name of the point: l_/left_ left (blue), r_/right_ right (red), else centre (grey).
struct RobotBody {
  int from = 0, to = 0;  // indices into RobotAnimation::point_names
  double radius_mm = 20.0;
  std::string side;  // "left", "right" or "centre"
};

// A URDF visual of a link as the viewer draws it, placed per step (viewer frame, mm): a box by
// its 8 corners (x, y, z signs - - -, + - -, - + -, + + -, - - +, + - +, - + +, + + +), a
// cylinder by the centres of its two ends, a sphere by its centre.
struct RobotVisual {
  std::string shape;       // "box", "cylinder" or "sphere"
  std::string side;        // as RobotBody
  double radius_mm = 0.0;  // cylinders and spheres
  Eigen::MatrixXd points;  // steps x (3 x 8, 2 or 1 points)
};

// A retargeted robot as the viewer draws it.
struct RobotAnimation {
  std::string name;
  // Points drawn: the robot's link origins, then its tool frames. A point with parent -1 has
  // no line to another (the root, and the virtual links of a moving base, which are hidden).
  std::vector<std::string> point_names;
  std::vector<int> point_parents;
  std::vector<bool> point_visible;
  // Steps x (3 x points): positions in the viewer's frame (the human's: mm, y up), converted
  // from the robot's world frame (m, z up, x forward): (x, y, z)_view = 1000 (y, z, x)_robot.
  Eigen::MatrixXd point_positions;
  JointTrajectory trajectory;    // the steps, with kinds and limits
  std::vector<int> human_frame;  // per step: the frame of the human motion shown with it
  // A capsule per visible point with a visible parent, except into a link that has visuals.
  std::vector<RobotBody> bodies;
  std::vector<RobotVisual> visuals;  // the URDF visuals of the visible links
};

// Forward kinematics of every step of `result.ik.trajectory` (the motion-rate solve, ramp and
// braking included) on `mapping.ik_model`.
RobotAnimation animate_robot(const Mapping& mapping, const RetargetResult& result);

struct ViewerScene {
  std::string title;  // the sentence or file name, shown as the page's heading
  Motion human;
  std::optional<RobotAnimation> robot;
};

// The page as text. InputError naming `source` for an invalid motion.
std::string viewer_html(const ViewerScene& scene, const std::string& source);
// Writes the page atomically; InputError if `out` does not end in .html or .htm, or exists and
// `overwrite` is kRefuse.
void write_viewer_html(const std::filesystem::path& out, const ViewerScene& scene,
                       const std::string& source, Overwrite overwrite);

}  // namespace jl2p::viz
