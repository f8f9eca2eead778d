#include "jl2p/eval/robot_view.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/retarget/kinematics.hpp"

namespace jl2p {
namespace {

using Body = std::array<Eigen::Vector3d, kit::kJointCount>;

// The person at fractional frame s (linear between frames), in the robot's frame as
// human_in_robot_frame gives it (only its bone lengths are used).
Body person_at(const HumanFrames& human, double s) {
  const auto last = static_cast<double>(human.size() - 1);
  s = std::clamp(s, 0.0, last);
  const auto i = static_cast<std::size_t>(std::floor(s));
  const std::size_t j = std::min(i + 1, human.size() - 1);
  const double f = s - static_cast<double>(i);
  Body out;
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = (1.0 - f) * human[i][k] + f * human[j][k];
  return out;
}

// Which target places each joint: the first position target following it, else the first
// direction target (-1: none).
std::array<int, kit::kJointCount> placing_targets(const Mapping& mapping) {
  std::array<int, kit::kJointCount> placed_by;
  placed_by.fill(-1);
  for (const IkTargetKind kind : {IkTargetKind::kPosition, IkTargetKind::kDirection}) {
    for (std::size_t t = 0; t < mapping.targets.size(); ++t) {
      const MappingTarget& target = mapping.targets[t];
      int& slot = placed_by[static_cast<std::size_t>(target.human_joint)];
      if (target.kind == kind && slot < 0) slot = static_cast<int>(t);
    }
  }
  return placed_by;
}

// Per joint, the wrist that places it by two_bone_middle (-1: none): an elbow no target places
// whose wrist a target does, the target not hanging from the elbow itself (the SO-100 follows
// the right wrist alone). Only elbows: the steady bend below is an arm's.
std::array<int, kit::kJointCount> elbow_wrists(const Mapping& mapping,
                                               const std::array<int, kit::kJointCount>& placed_by) {
  std::array<int, kit::kJointCount> wrist_of;
  wrist_of.fill(-1);
  for (const auto& [elbow, wrist] :
       {std::pair{kit::kLE, kit::kLW}, std::pair{kit::kRE, kit::kRW}}) {
    const int t = placed_by[static_cast<std::size_t>(wrist)];
    if (placed_by[static_cast<std::size_t>(elbow)] < 0 && t >= 0 &&
        mapping.targets[static_cast<std::size_t>(t)].human_anchor != elbow)
      wrist_of[static_cast<std::size_t>(elbow)] = wrist;
  }
  return wrist_of;
}

// The elbow between a placed shoulder and wrist, with the person's upper arm and forearm at
// this frame (`now_*`): as far out of the shoulder-to-wrist line as the two bones need to span
// the distance between them (on the line, at the upper arm's length, when the wrist is an arm's
// length away or further), towards the side the person's elbow is on, turned as the person's
// shoulder-to-wrist line turns into this one. A small steady bend down and back (`turn`: the
// base's yaw) is added to that side: where the person's arm is nearly straight, its side is
// noise and would swing the forearm about; next to a clearly bent arm's it is small. Metres,
// the robot's frame (x forward, z up).
Eigen::Vector3d two_bone_middle(const Eigen::Vector3d& root, const Eigen::Vector3d& tip,
                                const Eigen::Vector3d& now_root, const Eigen::Vector3d& now_middle,
                                const Eigen::Vector3d& now_tip, const Eigen::Matrix3d& turn) {
  const double upper = (now_middle - now_root).norm();
  const double lower = (now_tip - now_middle).norm();
  const Eigen::Vector3d line = tip - root;
  const Eigen::Vector3d person_line = now_tip - now_root;
  constexpr double kTiny = 1e-9;  // m
  if (line.norm() < kTiny || person_line.norm() < kTiny || upper + lower < kTiny)
    return root + (now_middle - now_root);
  const Eigen::Vector3d axis = line.normalized();
  const auto across_axis = [&axis](const Eigen::Vector3d& v) -> Eigen::Vector3d {
    return v - v.dot(axis) * axis;
  };
  constexpr double kSteadyBend = 0.15;  // of the upper arm's length
  const Eigen::Vector3d person_side =
      across_axis(Eigen::Quaterniond::FromTwoVectors(person_line, line) * (now_middle - now_root));
  // Normalised after the projection, so as strong in every direction of the arm but two, where
  // it turns over: down and back 27 deg from vertical, up and forward at 63 deg. Left to fade
  // out there instead, it let a raised arm's noise through on its way up (the test of a shaking
  // elbow fails so, and the SO-100 showed one canonical sample fewer).
  const Eigen::Vector3d down_back =
      across_axis(turn * Eigen::Vector3d(-0.5, 0.0, -1.0)).normalized();
  Eigen::Vector3d side = person_side + kSteadyBend * upper * down_back;
  side = side.norm() < kTiny ? axis.unitOrthogonal() : side.normalized();
  // The law of cosines, over the ends' distance within what the two bones can span.
  const double span =
      std::clamp(line.norm(), std::max(std::abs(upper - lower), kTiny), upper + lower);
  const double along = (upper * upper - lower * lower + span * span) / (2.0 * span);
  const double across = std::sqrt(std::max(0.0, upper * upper - along * along));
  return root + along * axis + across * side;
}

// What places the person's joints in every frame: the mapping and its result, the robot's
// frame positions at rest, the person's first frame, each joint's placing target, and each
// elbow's wrist where two_bone_middle places it (elbow_wrists).
struct Placement {
  const Mapping& mapping;
  const RetargetResult& result;
  const RobotModel& model;
  std::vector<Eigen::Vector3d> rest;
  Body first;
  std::array<int, kit::kJointCount> placed_by;
  std::array<int, kit::kJointCount> wrist_of;
};

// Joint jj placed by target t from the robot's pose in `ws` (after forward_kinematics), its
// anchor (if any) already in `body`; `now` is the person at this frame. Metres, robot frame.
Eigen::Vector3d placed_joint(const Placement& p, int t, std::size_t jj, const Body& body,
                             const Body& now, const KinematicsWorkspace<double>& ws) {
  const auto robot = [&](int frame) { return frame_position(p.model, ws, frame); };
  const MappingTarget& target = p.mapping.targets[static_cast<std::size_t>(t)];
  const IkTarget& ik = p.mapping.ik_targets[static_cast<std::size_t>(t)];
  const auto anchor = static_cast<std::size_t>(target.human_anchor);
  const double scale = p.result.mapped.target_scale[static_cast<std::size_t>(t)];
  if (target.kind == IkTargetKind::kDirection) {
    const Eigen::Vector3d direction = (robot(ik.frame) - robot(ik.anchor)).normalized();
    return body[anchor] + (now[jj] - now[anchor]).norm() * direction;
  }
  if (target.human_anchor >= 0)
    return body[anchor] + (robot(ik.frame) - robot(ik.anchor) - target.offset) / scale;
  const Eigen::Vector3d q = robot(ik.frame) - target.offset;
  const double rest_z = p.rest[static_cast<std::size_t>(ik.frame)].z();
  return {q.x() / scale, q.y() / scale,
          target.horizontal_only ? p.first[jj].z()
                                 : p.result.mapped.floor_height[static_cast<std::size_t>(t)] +
                                       (q.z() - rest_z) / scale};
}

// The person's joints at one frame (metres, robot frame): each placed by its target on the
// robot's pose in `ws`; an elbow no target places whose wrist one does, by two_bone_middle;
// any other joint no target places, from its parent turned by the base's yaw
// `turn`. `now` is the person at this frame.
Body person_from_robot(const Placement& p, const Body& now, const Eigen::Matrix3d& turn,
                       const KinematicsWorkspace<double>& ws) {
  const Body& first = p.first;
  Body body;
  std::array<bool, kit::kJointCount> done{};
  // Anchors before the joints they place (a shoulder line places LS from RS): a few passes.
  for (int pass = 0; pass < kit::kJointCount; ++pass) {
    for (int j = 0; j < kit::kJointCount; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      if (done[jj]) continue;
      const int t = p.placed_by[jj];
      const int parent = kit::kParents[jj];
      if (t < 0) {
        if (parent >= 0 && !done[static_cast<std::size_t>(parent)]) continue;
        const int wrist = p.wrist_of[jj];
        if (wrist >= 0) {
          const auto ww = static_cast<std::size_t>(wrist);
          const auto pp = static_cast<std::size_t>(parent);
          if (!done[ww]) continue;
          body[jj] = two_bone_middle(body[pp], body[ww], now[pp], now[jj], now[ww], turn);
        } else {
          body[jj] = parent < 0 ? first[jj]
                                : body[static_cast<std::size_t>(parent)] +
                                      turn * (first[jj] - first[static_cast<std::size_t>(parent)]);
        }
        done[jj] = true;
        continue;
      }
      const MappingTarget& target = p.mapping.targets[static_cast<std::size_t>(t)];
      if (target.human_anchor >= 0 && !done[static_cast<std::size_t>(target.human_anchor)])
        continue;
      body[jj] = placed_joint(p, t, jj, body, now, ws);
      done[jj] = true;
    }
  }
  // A joint whose anchor no target places (a mapping whose anchors form a cycle) stands where
  // the person's first frame has it.
  for (std::size_t j = 0; j < done.size(); ++j) {
    if (!done[j]) body[j] = first[j];
  }
  return body;
}

}  // namespace

Motion robot_motion_as_person(const Mapping& mapping, const RetargetResult& result) {
  const Motion& human = result.human;
  HumanFrames person = human_in_robot_frame(human);
  // A fixed base sees the person in their hips' heading (map_motion): so do the joints no
  // target follows, which stand as in the first frame (its shoulders may start turned).
  if (mapping.base == BaseMotion::kFixed && !person.empty()) {
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(-hips_heading(person.front(), 0.0), Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    for (auto& frame : person) {
      for (auto& p : frame) p = turn * p;
    }
  }
  const RobotModel& model = *mapping.ik_model;
  const std::array<int, kit::kJointCount> placed_by = placing_targets(mapping);
  const Placement placement{mapping,
                            result,
                            model,
                            frame_positions(model, model.rest_pose()),
                            person.front(),
                            placed_by,
                            elbow_wrists(mapping, placed_by)};
  // A moving base turns the joints no target follows with it (its yaw; 0 for a fixed base,
  // which sees the person in their hips' heading).
  const std::optional<int> base_yaw = model.find_dof("base_yaw");
  const auto frames = static_cast<int>(result.ik.frames.size());
  Motion out(frames, human.fps());
  KinematicsWorkspace<double> ws(model);
  for (int k = 0; k < frames; ++k) {
    const IkFrameReport& report = result.ik.frames[static_cast<std::size_t>(k)];
    const Eigen::VectorXd q = result.ik.trajectory.positions.row(report.step).transpose();
    forward_kinematics(model, q.data(), ws);
    const Body now = person_at(person, result.human_frames[static_cast<std::size_t>(k)]);
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(base_yaw ? q[*base_yaw] : 0.0, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    const Body body = person_from_robot(placement, now, turn, ws);
    for (int j = 0; j < kit::kJointCount; ++j) {
      const Eigen::Vector3d& p = body[static_cast<std::size_t>(j)];  // m, z up, x forward
      out.set_joint(k, j, 1000.0 * Eigen::Vector3d(p.y(), p.z(), p.x()));
    }
  }
  return out;
}

namespace {

// What a mapping makes the robot follow of the person, as robot_can_show needs it.
struct Followed {
  std::array<bool, kit::kJointCount> joint{};  // a target places the joint
  bool root_over_floor = false;                // the root's place over the floor
  bool root_in_height = false;                 // ... and its height

  explicit Followed(const Mapping& mapping) {
    for (const MappingTarget& t : mapping.targets) {
      joint[static_cast<std::size_t>(t.human_joint)] = true;
      if (t.human_joint != kit::kRoot || t.human_anchor >= 0 || t.kind != IkTargetKind::kPosition)
        continue;
      root_over_floor = true;
      root_in_height = root_in_height || !t.horizontal_only;
    }
  }
  bool follows(int j) const { return joint[static_cast<std::size_t>(j)]; }
  // The stated side's wrists (both when unstated: the motion may use either).
  bool wrists(Side side) const {
    return (side == Side::kRight || follows(kit::kLW)) &&
           (side == Side::kLeft || follows(kit::kRW));
  }
  bool either_wrist() const { return follows(kit::kLW) || follows(kit::kRW); }
  bool legs() const { return root_in_height && follows(kit::kLA) && follows(kit::kRA); }
  bool trunk() const { return follows(kit::kBT) || follows(kit::kBLN); }  // the spine bends
  bool head() const { return follows(kit::kBUN) || follows(kit::kBLN); }  // the head pitches
  // The shoulder line turns over the hips (a line of one shoulder from the other turns it).
  bool shoulders() const { return follows(kit::kLS) || follows(kit::kRS) || follows(kit::kBT); }
};

// Whether the robot shows an arm or head action: its hand(s), head or shoulders.
bool shows_arms_or_head(const Followed& f, const Clause& c) {
  switch (c.action) {
    case Action::kReach:  // down to the floor bends over
      return f.wrists(c.side) && (c.direction != Direction::kDown || f.trunk());
    case Action::kWave:
    case Action::kRaiseArms:
    case Action::kPoint:
    case Action::kWipe:
    case Action::kThrow:
    case Action::kPunch: return f.wrists(c.side);
    case Action::kClap:
    case Action::kStretch: return f.wrists(Side::kBoth);
    case Action::kNod: return f.head();
    case Action::kLook:
      return c.direction == Direction::kUp || c.direction == Direction::kDown ? f.head()
                                                                              : f.shoulders();
    default: return true;
  }
}

// Whether the robot shows a clause: arms and head as above; the trunk, the legs, the root.
bool shows(const Followed& f, const Clause& c) {
  // Picking up or lifting from the floor (what is unstated, as the corpus animates it) squats.
  const bool from_floor = completed_clause(c).manner == Manner::kFloor;
  switch (c.action) {
    case Action::kStand: return true;
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun:
    case Action::kTurn:
    case Action::kCircle: return f.root_over_floor;
    case Action::kBow:
    case Action::kBend: return f.trunk();
    case Action::kPickUp: return f.either_wrist() && f.trunk() && (!from_floor || f.legs());
    case Action::kLift: return f.wrists(Side::kBoth) && (!from_floor || f.legs());
    case Action::kJump:
    case Action::kHop:
    case Action::kKick:
    case Action::kSquat:
    case Action::kKneel:
    case Action::kSit:
    case Action::kStandUp: return f.legs();
    default: return shows_arms_or_head(f, c);
  }
}

}  // namespace

bool robot_can_show(const Mapping& mapping, const Meaning& meaning) {
  const Followed followed(mapping);
  return std::all_of(meaning.clauses.begin(), meaning.clauses.end(),
                     [&followed](const Clause& c) { return shows(followed, c); });
}

ShownParts robot_shown_parts(const Mapping& mapping) {
  const Followed followed(mapping);
  return {.trunk = followed.trunk(), .heels = followed.legs()};
}

}  // namespace jl2p
