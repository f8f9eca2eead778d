#include "jl2p/corpus/procedural.hpp"

#include "animation.hpp"
#include "arm_actions.hpp"
#include "body_actions.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace jl2p {
namespace {

using namespace animation;

// ---- locomotion from a footstep plan ----

struct Foothold {
  Vec3 position;  // on the floor (y = 0)
  double yaw = 0;
};

struct Swing {
  int foot = 0;               // 0 left, 1 right
  double start = 0, end = 0;  // s
  Foothold to;
};

struct GaitStyle {
  double lift = 70;  // ankle lift mm
  double arm_swing = 20 * kDeg;
  double elbow = 15 * kDeg;
  double lean = 4 * kDeg;
  double crouch = 10;   // root lowered mm
  double bob = 0;       // extra vertical oscillation (jog/run), mm
  bool flight = false;  // root from mid-stance interpolation instead of feet midpoint
  double step_period = 0.55;
};

// The feet of every frame of a footstep plan, and which of them are on the ground.
struct FootFrames {
  std::vector<std::array<FootPose, 2>> feet;
  std::vector<std::array<bool, 2>> grounded;  // false while the foot swings
};

// Samples each foot at `frames` frames `dt` s apart: on its last foothold, or eased along its
// swing (lifted by `style.lift` mm at mid-swing, toes pitching).
FootFrames sample_feet(const std::array<Foothold, 2>& start, const std::vector<Swing>& swings,
                       const GaitStyle& style, double ankle_height, double dt, int frames) {
  FootFrames out;
  out.feet.resize(static_cast<std::size_t>(frames));
  out.grounded.resize(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    const double t = f * dt;
    for (int s = 0; s < 2; ++s) {
      Foothold from = start[static_cast<std::size_t>(s)];
      FootPose pose{from.position + Vec3(0, ankle_height, 0), from.yaw, 0};
      bool down = true;
      for (const Swing& swing : swings) {
        if (swing.foot != s) continue;
        if (t >= swing.end) {
          from = swing.to;
          pose = FootPose{from.position + Vec3(0, ankle_height, 0), from.yaw, 0};
          continue;
        }
        if (t > swing.start) {
          const double u = (t - swing.start) / (swing.end - swing.start);
          const double e = ease(u);
          pose.ankle = from.position + (swing.to.position - from.position) * e +
                       Vec3(0, ankle_height + style.lift * bump(u), 0);
          double dyaw = std::remainder(swing.to.yaw - from.yaw, 2 * kPi);
          pose.yaw = from.yaw + dyaw * e;
          pose.pitch = -15 * kDeg * std::sin(2 * kPi * u);
          down = false;
        }
        break;
      }
      out.feet[static_cast<std::size_t>(f)][static_cast<std::size_t>(s)] = pose;
      out.grounded[static_cast<std::size_t>(f)][static_cast<std::size_t>(s)] = down;
    }
  }
  return out;
}

// The root's horizontal path for walking: the midpoint of the feet (their height is replaced
// later).
std::vector<Vec3> feet_midpoints(const std::vector<std::array<FootPose, 2>>& feet) {
  std::vector<Vec3> root(feet.size());
  for (std::size_t f = 0; f < feet.size(); ++f) {
    const auto& p = feet[f];
    root[f] = 0.5 * (p[0].ankle + p[1].ankle);
  }
  return root;
}

// The root's horizontal path for jogging and running (mid-stance interpolation): the root
// passes over each foothold halfway through its stance.
std::vector<Vec3> mid_stance_path(const std::array<Foothold, 2>& start,
                                  const std::vector<Swing>& swings, const GaitStyle& style,
                                  double dt, int frames) {
  std::vector<std::pair<double, Vec3>> keys = {
      {0.0, 0.5 * (start[0].position + start[1].position)}};
  for (std::size_t i = 0; i + 2 < swings.size(); ++i) {
    keys.emplace_back(0.5 * (swings[i].end + swings[i + 2].start), swings[i].to.position);
  }
  const Vec3 final_mid =
      0.5 * (swings[swings.size() - 1].to.position + swings[swings.size() - 2].to.position);
  keys.emplace_back(swings.back().end + 0.2 * style.step_period, final_mid);
  if (swings.size() >= 1) keys[0].first = swings.front().start;
  std::vector<Vec3> root(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    const double t = f * dt;
    Vec3 p = keys.back().second;
    if (t <= keys.front().first) p = keys.front().second;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
      if (t >= keys[k].first && t <= keys[k + 1].first) {
        const double u = (t - keys[k].first) / std::max(1e-9, keys[k + 1].first - keys[k].first);
        p = keys[k].second + (keys[k + 1].second - keys[k].second) * u;
        break;
      }
    }
    root[static_cast<std::size_t>(f)] = p;
  }
  return root;
}

// The heading of every frame from the feet's yaws: their mean, unwrapped from frame to frame.
std::vector<double> feet_headings(const std::vector<std::array<FootPose, 2>>& feet) {
  std::vector<double> raw_heading(feet.size());
  double previous = feet[0][0].yaw;
  for (std::size_t f = 0; f < feet.size(); ++f) {
    const auto& p = feet[f];
    const double a = previous + std::remainder(p[0].yaw - previous, 2 * kPi);
    const double b = a + std::remainder(p[1].yaw - a, 2 * kPi);
    raw_heading[f] = 0.5 * (a + b);
    previous = raw_heading[f];
  }
  return raw_heading;
}

// The root's horizontal path (mm) and heading (rad) of every frame.
struct RootPath {
  std::vector<Vec3> root;
  std::vector<double> heading;
};

// Both tracks smoothed with one Gaussian of `sigma` frames (cut at 3 sigma, clamped at the ends).
RootPath smoothed(const std::vector<Vec3>& root, const std::vector<double>& raw_heading,
                  double sigma) {
  const int frames = static_cast<int>(root.size());
  const int radius = static_cast<int>(3 * sigma);
  RootPath out;
  out.root.resize(root.size());
  out.heading.resize(root.size());
  for (int f = 0; f < frames; ++f) {
    double total = 0;
    Vec3 sum = Vec3::Zero();
    double heading_sum = 0;
    for (int k = -radius; k <= radius; ++k) {
      const int g = std::clamp(f + k, 0, frames - 1);
      const double w = std::exp(-0.5 * k * k / (sigma * sigma));
      sum += w * root[static_cast<std::size_t>(g)];
      heading_sum += w * raw_heading[static_cast<std::size_t>(g)];
      total += w;
    }
    out.root[static_cast<std::size_t>(f)] = sum / total;
    out.heading[static_cast<std::size_t>(f)] = heading_sum / total;
  }
  return out;
}

// Gait intensity at `t` s: 0 standing, 1 in full stride (ramps over the first and last step).
double gait_intensity(const std::vector<Swing>& swings, const GaitStyle& style, double t) {
  return swings.empty()
             ? 0.0
             : hold(t, swings.front().start - 0.1, swings.front().start + style.step_period,
                    swings.back().end - style.step_period, swings.back().end + 0.1);
}

// `height` (mm) lowered so that every grounded leg of `pose` reaches its foot with the knee a
// little bent; leaves the last tried height in pose.root.
double reachable_root_height(const SkeletonBuilder& builder, Pose& pose,
                             const std::array<bool, 2>& grounded, double height, double leg) {
  for (int s = 0; s < 2; ++s) {
    if (!grounded[static_cast<std::size_t>(s)]) continue;
    pose.root.y() = height;
    const Vec3 hip = builder.hip(pose, s);
    const Vec3 ankle = pose.feet[static_cast<std::size_t>(s)].ankle;
    const double horizontal = Vec3(hip.x() - ankle.x(), 0, hip.z() - ankle.z()).norm();
    const double reach = 0.985 * leg;
    if (horizontal < reach)
      height = std::min(height, ankle.y() + std::sqrt(reach * reach - horizontal * horizontal));
  }
  return height;
}

// Arms swing against the legs: the left arm forward when the right foot is ahead.
void swing_arms(Pose& pose, const GaitStyle& style, double active) {
  const Vec3 facing = forward_of(pose.heading);
  const double right_ahead = facing.dot(pose.feet[1].ankle - pose.feet[0].ankle);
  const double swing = std::clamp(right_ahead / 400.0, -1.0, 1.0) * style.arm_swing * active;
  for (int s = 0; s < 2; ++s) {
    const double sign = s == 0 ? 1.0 : -1.0;
    pose.arms[static_cast<std::size_t>(s)] =
        arm_from_angles(2 * kDeg + sign * swing, 8 * kDeg, 12 * kDeg + style.elbow * active,
                        kSideSign[static_cast<std::size_t>(s)]);
  }
}

// Samples the plan at the frame rate: feet from their footholds and swings, root over the
// feet (midpoint, or mid-stance interpolation for running), heading from the feet.
void play_footsteps(Animator& animator, std::array<Foothold, 2> start,
                    const std::vector<Swing>& swings, const GaitStyle& style, double end_time,
                    const std::string& label) {
  const double dt = animator.dt();
  const int frames = static_cast<int>(std::ceil(end_time / dt)) + 1;
  const double ankle_height = animator.builder().body().ankle_height;
  const FootFrames feet = sample_feet(start, swings, style, ankle_height, dt, frames);
  const std::vector<Vec3> root =
      !style.flight ? feet_midpoints(feet.feet) : mid_stance_path(start, swings, style, dt, frames);
  // Smooth the root path (Gaussian, sigma a third of a step) and take the heading from the
  // footholds' yaws (unwrapped mean), smoothed the same way.
  const double sigma = std::max(1.0, style.step_period / 3.0 / dt);
  const RootPath path = smoothed(root, feet_headings(feet.feet), sigma);
  const double leg = animator.builder().leg_length();
  for (int f = 0; f < frames; ++f) {
    const auto i = static_cast<std::size_t>(f);
    const double t = f * dt;
    Pose pose = animator.standing_pose(path.root[i], path.heading[i]);
    pose.feet = feet.feet[i];
    const double active = gait_intensity(swings, style, t);
    double height = animator.standing_root_height() - 8.0 - style.crouch * active;
    if (style.bob > 0)
      height += style.bob * active * std::cos(4 * kPi * t / (2 * style.step_period));
    pose.root.y() = reachable_root_height(animator.builder(), pose, feet.grounded[i], height, leg);
    pose.lean = 3 * kDeg + style.lean * active;
    swing_arms(pose, style, active);
    animator.push(pose, label);
  }
  animator.finish_at(path.root.back(), path.heading.back());
}

// Footholds of a foot standing beside the path point `center` facing `heading`.
Foothold foothold(const Vec3& center, double heading, double lateral, double side, double toe_out) {
  return {Vec3(center.x(), 0, center.z()) + left_of(heading) * (side * lateral),
          heading + side * toe_out};
}

struct LocomotionPlan {
  double speed = 0;  // mm/s along the path
  int steps = 0;
  double turn_deg = 0;
};

constexpr double kToeOut = 5 * kDeg;  // each foot's yaw out from the path's heading

// The style of a gait: walking takes its step period from the speed word, jogging and running
// (with a flight phase) step faster, lift higher and swing their arms more.
GaitStyle gait_style(Animator& animator, Action gait, Speed speed_word, Direction direction) {
  GaitStyle style;
  if (gait == Action::kWalk) {
    style.step_period = (speed_word == Speed::kSlow   ? 0.66
                         : speed_word == Speed::kFast ? 0.47
                                                      : 0.55) *
                        animator.nuisance(0.95, 1.05);
    style.lift = animator.nuisance(70, 95);
    style.arm_swing =
        (direction == Direction::kForward ? animator.nuisance(14, 26) : animator.nuisance(4, 10)) *
        kDeg;
    style.crouch = 10;
  } else {
    style.step_period = (gait == Action::kJog ? 0.36 : 0.31) * animator.nuisance(0.95, 1.05);
    style.lift = gait == Action::kJog ? animator.nuisance(130, 170) : animator.nuisance(190, 250);
    style.arm_swing =
        (gait == Action::kJog ? animator.nuisance(28, 38) : animator.nuisance(38, 50)) * kDeg;
    style.elbow = (gait == Action::kJog ? 70 : 85) * kDeg;
    style.lean = (gait == Action::kJog ? 7 : 12) * kDeg;
    style.crouch = gait == Action::kJog ? 40 : 60;
    style.bob = gait == Action::kJog ? 18 : 25;
    style.flight = true;
  }
  return style;
}

// The direction a straight path travels in when the body faces `heading` (zero in place).
Vec3 travel_direction(Direction direction, double heading) {
  return direction == Direction::kForward    ? forward_of(heading)
         : direction == Direction::kBackward ? Vec3(-forward_of(heading))
         : direction == Direction::kLeft     ? left_of(heading)
         : direction == Direction::kRight    ? Vec3(-left_of(heading))
                                             : Vec3(0, 0, 0);
}

// The path of a locomotion clause: a straight line along `travel`, or a circular arc.
struct LocomotionPath {
  Action action = Action::kWalk;
  Vec3 origin = Vec3::Zero();
  double heading0 = 0;
  Vec3 travel = Vec3::Zero();
  double length = 0;     // mm along the path
  double arc_angle = 0;  // rad, + = turning left
  double radius = 0;     // mm

  // Point and heading of the path at arc length s.
  std::pair<Vec3, double> at(double s) const {
    if (action != Action::kCircle) return {origin + travel * s, heading0};
    const double angle = arc_angle * s / length;
    const double turn_sign = arc_angle > 0 ? 1.0 : -1.0;
    const Vec3 center = origin + left_of(heading0) * (turn_sign * radius);
    const Vec3 from_center = origin - center;
    return {center + rot_y(angle) * from_center, heading0 + angle};
  }
};

// A locomotion clause as it is planned: how it steps and the path it follows.
struct StepPlan {
  Direction direction = Direction::kForward;  // of travel, relative to the body
  bool sideways = false;
  bool in_place = false;
  double speed = 0;  // mm/s along the path
  double duty = 0;   // share of the step cycle each foot is on the ground
  int steps = 0;
  GaitStyle style;
  LocomotionPath path;
};

// A stated duration: the steps, unless stated, from the time at about the gait's period; then
// the period fitted to the time.
void fit_to_duration(const Clause& clause, StepPlan& plan) {
  if (clause.action == Action::kCircle) throw std::invalid_argument("a circle takes no duration");
  // The stepping (first lift to last landing) lasts (steps - 1) periods and one swing.
  const double swing_periods = 2 * (1 - plan.duty);
  if (plan.steps == 0) {
    plan.steps = std::max(2, static_cast<int>(std::lround(
                                 clause.duration_s / plan.style.step_period - swing_periods + 1)));
    if (plan.sideways && plan.steps % 2 != 0) ++plan.steps;
  }
  plan.style.step_period = clause.duration_s / (plan.steps - 1 + swing_periods);
}

// A circle: an arc of the stated angle (a full turn if none; clockwise is negative) on a drawn
// radius, walked in as many steps as it takes at the plan's speed (at least 3).
void plan_circle(Animator& animator, const Clause& clause, StepPlan& plan) {
  LocomotionPath& path = plan.path;
  path.arc_angle = (clause.angle_deg == 0 ? 360.0 : clause.angle_deg) * kDeg *
                   (clause.rotation == Rotation::kClockwise ? -1.0 : 1.0);
  path.radius = animator.nuisance(1000, 1500);
  path.length = std::abs(path.arc_angle) * path.radius;
  plan.steps = std::max(
      3, static_cast<int>(std::lround(path.length / (plan.speed * plan.style.step_period))) + 1);
}

// A straight line of the stated steps (else drawn: 4 to 8, or 2 to 4 pairs sideways), a step
// length (speed times period) apart; sideways the feet close up after each pair.
void plan_line(std::mt19937_64& rng, StepPlan& plan) {
  int& steps = plan.steps;
  if (steps == 0) steps = plan.sideways ? 2 * uniform_int(rng, 2, 4) : uniform_int(rng, 4, 8);
  if (plan.sideways && steps % 2 != 0)
    throw std::invalid_argument("sideways walking takes an even number of steps");
  if (steps < 2) throw std::invalid_argument("locomotion needs at least 2 steps");
  const double step_length = plan.in_place ? 0.0 : plan.speed * plan.style.step_period;
  plan.path.length = plan.sideways ? step_length * steps : step_length * (steps - 1);
}

// The footholds the feet start on and the swings that step along the path.
struct Footsteps {
  std::array<Foothold, 2> start;
  std::vector<Swing> swings;
};

// One swing a period after the other from a drawn start, the feet alternating from the lead
// foot; each lands beside the point of the path it has reached.
Footsteps plan_footsteps(Animator& animator, const StepPlan& plan) {
  const LocomotionPath& path = plan.path;
  const double lateral = animator.stance_half_width();
  const double swing_time = (1 - plan.duty) * 2 * plan.style.step_period;
  Footsteps out;
  out.start = {foothold(path.origin, path.heading0, lateral, 1, kToeOut),
               foothold(path.origin, path.heading0, lateral, -1, kToeOut)};
  const double t0 = animator.nuisance(0.05, 0.15);
  // The first foot: the lead side for sideways steps, otherwise either.
  const int first =
      plan.sideways ? (plan.direction == Direction::kLeft ? 0 : 1) : animator.nuisance_choice(2);
  for (int i = 0; i < plan.steps; ++i) {
    Swing swing;
    swing.foot = (i % 2 == 0) ? first : 1 - first;
    swing.start = t0 + i * plan.style.step_period;
    swing.end = swing.start + swing_time;
    double s = 0;
    if (plan.in_place) {
      s = 0;
    } else if (plan.sideways) {
      s = path.length * std::ceil((i + 1) / 2.0) / (plan.steps / 2.0);
    } else {
      s = path.length * std::min(i + 1, plan.steps - 1) / (plan.steps - 1.0);
    }
    const auto [point, path_heading] = path.at(s);
    swing.to = foothold(point, path_heading, lateral,
                        kSideSign[static_cast<std::size_t>(swing.foot)], kToeOut);
    out.swings.push_back(swing);
  }
  return out;
}

// Walk/jog/run along a straight line (forward, backward, sideways) or a circular arc.
LocomotionPlan locomotion(Animator& animator, const Clause& clause, const std::string& label) {
  const Action action = clause.action;
  StepPlan plan;
  plan.direction = action == Action::kCircle              ? Direction::kForward
                   : clause.direction == Direction::kNone ? Direction::kForward
                                                          : clause.direction;
  const Speed speed_word = clause.speed == Speed::kNone ? Speed::kNormal : clause.speed;
  const Action gait = action == Action::kCircle ? Action::kWalk : action;
  const SpeedBand band = locomotion_speed_band(gait, speed_word);
  plan.speed = animator.nuisance(band.low, band.high) * direction_speed_factor(plan.direction);
  plan.style = gait_style(animator, gait, speed_word, plan.direction);
  plan.duty = gait == Action::kWalk ? 0.6 : gait == Action::kJog ? 0.4 : 0.35;
  plan.sideways = plan.direction == Direction::kLeft || plan.direction == Direction::kRight;
  plan.in_place = plan.direction == Direction::kInPlace;
  if (plan.in_place && action == Action::kRun)
    throw std::invalid_argument("running is never in place");
  if (plan.in_place) plan.style.arm_swing *= 0.7;
  plan.steps = clause.count;
  if (clause.duration_s > 0) fit_to_duration(clause, plan);
  plan.path.action = action;
  plan.path.origin = animator.position();
  plan.path.heading0 = animator.heading();
  plan.path.travel = travel_direction(plan.direction, plan.path.heading0);
  if (action == Action::kCircle) {
    plan_circle(animator, clause, plan);
  } else {
    plan_line(animator.rng(), plan);
  }
  const Footsteps footsteps = plan_footsteps(animator, plan);
  const double end_time = footsteps.swings.back().end + 0.35;
  play_footsteps(animator, footsteps.start, footsteps.swings, plan.style, end_time, label);
  // The plan's end pose: exactly on the path's end (the smoothing may leave a few mm).
  const auto [end_point, end_heading] = plan.path.at(plan.path.length);
  animator.finish_at(end_point, end_heading);
  return {plan.in_place ? 0.0 : plan.speed, plan.steps, plan.path.arc_angle / kDeg};
}

// Turning on the spot by stepping: each swing rotates one foot further.
LocomotionPlan turn_in_place(Animator& animator, const Clause& clause, const std::string& label) {
  const double angle = (clause.angle_deg == 0 ? 90.0 : clause.angle_deg) * kDeg *
                       (clause.direction == Direction::kRight ? -1.0 : 1.0);
  const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(angle) / (60 * kDeg)))) + 1;
  GaitStyle style;
  style.step_period = animator.nuisance(0.5, 0.6);
  style.lift = animator.nuisance(55, 75);
  style.arm_swing = 0;
  const double heading0 = animator.heading();
  const Vec3 origin = animator.position();
  const double lateral = animator.stance_half_width();
  std::array<Foothold, 2> start = {foothold(origin, heading0, lateral, 1, 5 * kDeg),
                                   foothold(origin, heading0, lateral, -1, 5 * kDeg)};
  // The foot on the side of the turn moves first.
  const int first = angle > 0 ? 0 : 1;
  std::vector<Swing> swings;
  const double t0 = animator.nuisance(0.05, 0.15);
  for (int i = 0; i < steps; ++i) {
    Swing swing;
    swing.foot = (i % 2 == 0) ? first : 1 - first;
    swing.start = t0 + i * style.step_period;
    swing.end = swing.start + 0.8 * style.step_period;
    const double heading = heading0 + angle * std::min(i + 1, steps - 1) / (steps - 1.0);
    swing.to = foothold(origin, heading, lateral, kSideSign[static_cast<std::size_t>(swing.foot)],
                        5 * kDeg);
    swings.push_back(swing);
  }
  play_footsteps(animator, start, swings, style, swings.back().end + 0.35, label);
  animator.finish_at(origin, heading0 + angle);
  return {0, steps, angle / kDeg};
}

// ---- the other actions: a pose as a function of time around the current standing pose ----

// A run of jumps (both feet) or hops (one leg): each a crouch to take off, a ballistic flight
// and a landing, with the free leg of a hop held up behind for the whole clause.
struct JumpPlan {
  int count = 0;
  bool one_leg = false;
  int stance = -1;       // the leg hopped on (0 left, 1 right), -1 for jumps
  double leg = 0;        // mm
  double crouch = 0;     // mm the root goes down before each take-off
  double apex = 0;       // feet clearance at the top, mm
  double flight = 0;     // s
  double prepare = 0;    // s from the start of a jump to take-off
  double land = 0;       // s from touch-down to the next jump
  double cycle = 0;      // s per jump
  double lift_time = 0;  // s raising the free leg before the first hop (and lowering it after)
  double duration = 0;   // s
  double distance = 0;   // mm travelled per jump
  Vec3 origin = Vec3::Zero();
  double heading = 0;
  Vec3 facing = Vec3::Zero();
  double ankle_height = 0;  // mm
  double lateral = 0;       // mm from the path to each foot
  double standing_root_height = 0;

  // Sets the root, lean, feet and arms of `pose` at `t` s into the clause.
  void shape(Pose& pose, double t) const {
    const double tj = t - lift_time;
    const int k = std::clamp(static_cast<int>(std::floor(tj / cycle)), 0, count - 1);
    const double u = tj - k * cycle;  // time within jump k
    double travelled = tj < 0 ? 0.0 : distance * (k + std::clamp((u - prepare) / flight, 0.0, 1.0));
    if (tj >= count * cycle) travelled = distance * count;
    Vec3 base = origin + facing * travelled;
    double rise = 0;  // root height above standing, mm (negative = crouched)
    bool airborne = false;
    if (tj >= 0 && tj < count * cycle) {
      if (u < prepare) {
        rise = -crouch * bump(u / prepare);  // down and back up by the take-off
      } else if (u < prepare + flight) {
        const double s = u - prepare;
        rise = (apex + 30) * 4 * (s / flight) * (1 - s / flight);
        airborne = true;
      } else {
        rise = -crouch * 0.8 * std::sin(kPi * (u - prepare - flight) / land);
      }
    }
    pose.root = Vec3(base.x(), standing_root_height - 8.0 + rise, base.z());
    pose.lean = 3 * kDeg + 0.25 * std::max(0.0, -rise) / crouch * 20 * kDeg;
    place_feet(pose, base, t, rise, airborne);
    // Arms swing up for the take-off.
    const double arms = airborne ? 1.0 : (rise < 0 ? -0.5 * (-rise / crouch) : 0.0);
    for (int s = 0; s < 2; ++s) {
      pose.arms[static_cast<std::size_t>(s)] =
          arm_from_angles((one_leg ? 15 : 35) * kDeg * arms, (one_leg ? 25 : 10) * kDeg, 25 * kDeg,
                          kSideSign[static_cast<std::size_t>(s)]);
    }
  }

  // The feet beside `base`, lifted with the root in flight (`rise` mm above standing).
  void place_feet(Pose& pose, const Vec3& base, double t, double rise, bool airborne) const {
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      FootPose& foot = pose.feet[i];
      foot.yaw = heading + kSideSign[i] * 5 * kDeg;
      const Vec3 spot = base + left_of(heading) * (kSideSign[i] * lateral);
      foot.ankle = spot + Vec3(0, ankle_height, 0);
      if (airborne && (stance < 0 || s == stance)) foot.ankle.y() += std::max(0.0, rise - 30);
      if (one_leg && s != stance) {
        // The free leg: the foot raised behind, knee bent, held for the whole clause.
        const double raised = hold(t, 0, lift_time, duration - lift_time - 0.2, duration - 0.2);
        foot.ankle = spot + Vec3(0, ankle_height + raised * (0.28 * leg + std::max(0.0, rise)), 0) -
                     facing * (raised * 0.22 * leg);
        foot.pitch = -raised * 30 * kDeg;
      }
    }
  }
};

int jump(Animator& animator, const Clause& clause, const std::string& label, bool one_leg) {
  std::mt19937_64& rng = animator.rng();
  JumpPlan plan;
  plan.one_leg = one_leg;
  plan.count = clause.count > 0 ? clause.count : uniform_int(rng, 1, one_leg ? 5 : 3);
  const bool forward = clause.direction == Direction::kForward;
  plan.stance = one_leg ? (clause.side == Side::kLeft ? 0 : 1) : -1;
  plan.leg = animator.builder().leg_length();
  plan.crouch = one_leg ? animator.nuisance(50, 80) : animator.nuisance(120, 180);
  plan.apex = one_leg ? animator.nuisance(90, 130) : animator.nuisance(160, 240);
  plan.flight = 2 * std::sqrt(2 * (plan.apex + 30) / 9810.0);  // ballistic
  plan.prepare = one_leg ? 0.22 : animator.nuisance(0.35, 0.45);
  plan.land = one_leg ? 0.2 : 0.3;
  plan.cycle = plan.prepare + plan.flight + plan.land;
  plan.lift_time = one_leg ? 0.4 : 0.0;
  plan.duration = plan.lift_time + plan.count * plan.cycle + plan.lift_time + 0.2;
  plan.distance =
      forward ? animator.nuisance(400, 800) : (one_leg ? animator.nuisance(0, 150) : 0.0);
  plan.origin = animator.position();
  plan.heading = animator.heading();
  plan.facing = forward_of(plan.heading);
  plan.ankle_height = animator.builder().body().ankle_height;
  plan.lateral = animator.stance_half_width();
  plan.standing_root_height = animator.standing_root_height();
  play(animator, plan.duration, label, [&plan](Pose& pose, double t) { plan.shape(pose, t); });
  animator.finish_at(plan.origin + plan.facing * (plan.distance * plan.count), plan.heading);
  return plan.count;
}

int wave(Animator& animator, const Clause& clause, const std::string& label) {
  std::mt19937_64& rng = animator.rng();
  int count = clause.count > 0 ? clause.count : uniform_int(rng, 2, 5);
  double frequency = animator.nuisance(1.1, 1.6);  // waves per second
  const double raise = animator.nuisance(0.45, 0.65);
  if (clause.duration_s > 0) {
    // The hand is above the shoulder from about the middle of the raise to the middle of the
    // lowering: waving lasts the stated time less one raise.
    const double waving = std::max(0.5, clause.duration_s - raise);
    if (clause.count == 0) count = std::max(1, static_cast<int>(std::lround(waving * frequency)));
    frequency = count / waving;
  }
  const double duration = raise + count / frequency + raise;
  const double amplitude = animator.nuisance(28, 40) * kDeg;
  const double abduction = animator.nuisance(70, 90) * kDeg;
  const double phase0 = animator.nuisance_coin() ? 0.0 : kPi;
  const bool left = clause.side == Side::kLeft || clause.side == Side::kBoth;
  const bool right =
      clause.side == Side::kRight || clause.side == Side::kBoth || clause.side == Side::kNone;
  play(animator, duration, label, [&](Pose& pose, double t) {
    const double up = hold(t, 0, raise, duration - raise, duration);
    const double waving = (t > raise && t < duration - raise)
                              ? std::sin(2 * kPi * frequency * (t - raise) + phase0)
                              : 0.0;
    for (int s = 0; s < 2; ++s) {
      if (!(s == 0 ? left : right)) continue;
      const double side = kSideSign[static_cast<std::size_t>(s)];
      const ArmPose rest = pose.arms[static_cast<std::size_t>(s)];
      ArmPose raised;
      raised.upper = (rot_x(-20 * kDeg) * rot_z(side * abduction) * Vec3(0, -1, 0)).normalized();
      // Forearm up, swinging side to side in the frontal plane.
      const double tilt = side * (15 * kDeg + amplitude * waving * (s == 0 ? 1.0 : -1.0));
      raised.fore = Vec3(std::sin(tilt), std::cos(tilt), 0.25).normalized();
      ArmPose& arm = pose.arms[static_cast<std::size_t>(s)];
      arm.upper = ((1 - up) * rest.upper + up * raised.upper).normalized();
      arm.fore = ((1 - up) * rest.fore + up * raised.fore).normalized();
    }
  });
  return count;
}

void raise_arms(Animator& animator, const Clause& clause, const std::string& label) {
  const double raise = animator.nuisance(0.6, 0.9);
  // Held up for the stated time (measured from the middle of the raise to the middle of the
  // lowering), else for about a second.
  const double held = clause.duration_s > 0 ? std::max(0.2, clause.duration_s - raise)
                                            : animator.nuisance(0.8, 1.4);
  const double duration = 2 * raise + held;
  const bool sideways = animator.nuisance_coin();  // up through the side or through the front
  const double angle = animator.nuisance(150, 172) * kDeg;
  const bool left = clause.side != Side::kRight;
  const bool right = clause.side != Side::kLeft;
  const bool seated = animator.posture() == Posture::kSeated;
  play(animator, duration, label, [&](Pose& pose, double t) {
    const double up = hold(t, 0, raise, raise + held, duration);
    for (int s = 0; s < 2; ++s) {
      if (!(s == 0 ? left : right)) continue;
      const double side = kSideSign[static_cast<std::size_t>(s)];
      ArmPose& arm = pose.arms[static_cast<std::size_t>(s)];
      const ArmPose rest = arm;
      arm = sideways ? arm_from_angles(5 * kDeg, 7 * kDeg + up * (angle - 7 * kDeg),
                                       12 * kDeg * (1 - up), side)
                     : arm_from_angles(2 * kDeg + up * angle, 7 * kDeg, 12 * kDeg * (1 - up), side);
      // Seated, from the hands on the thighs: turned from there over the whole (eased) raise.
      if (seated) arm = blend(rest, arm, up);
    }
  });
}

void kick(Animator& animator, const Clause& clause, const std::string& label) {
  const int kicker = clause.side == Side::kLeft ? 0 : 1;
  const double leg = animator.builder().leg_length();
  const double duration = animator.nuisance(1.1, 1.5);
  const double reach = animator.nuisance(0.45, 0.6) * leg;
  const double height = animator.nuisance(0.35, 0.5) * leg;
  const Vec3 facing = forward_of(animator.heading());
  play(animator, duration, label, [&](Pose& pose, double t) {
    const double u = t / duration;
    // Back-swing, strike forward and up, return.
    const double strike = bump(std::clamp((u - 0.25) / 0.5, 0.0, 1.0));
    const double back = u < 0.3 ? bump(u / 0.3) : 0.0;
    FootPose& foot = pose.feet[static_cast<std::size_t>(kicker)];
    foot.ankle += facing * (reach * strike - 0.15 * leg * back) +
                  Vec3(0, height * strike + 0.12 * leg * back, 0);
    foot.pitch = -25 * kDeg * strike;
    pose.lean = 3 * kDeg - 10 * kDeg * strike;
    pose.root -= facing * (40 * strike);
    for (int s = 0; s < 2; ++s) {
      const double counter = (s == kicker ? -1.0 : 1.0) * 25 * kDeg * strike;
      pose.arms[static_cast<std::size_t>(s)] = arm_from_angles(
          2 * kDeg + counter, 15 * kDeg, 20 * kDeg, kSideSign[static_cast<std::size_t>(s)]);
    }
  });
}

void squat(Animator& animator, const Clause& clause, const std::string& label) {
  const double down = animator.nuisance(0.8, 1.2);
  const double held = held_time(clause, down, animator.nuisance(0.4, 1.0));
  const double duration = 2 * down + held;
  const double depth = animator.nuisance(0.36, 0.46) * animator.standing_root_height();
  const double lean = animator.nuisance(25, 40) * kDeg;
  const Vec3 facing = forward_of(animator.heading());
  play(animator, duration, label, [&](Pose& pose, double t) {
    const double d = hold(t, 0, down, down + held, duration);
    pose.root.y() -= depth * d;
    pose.root -= facing * (80 * d);
    pose.lean = 3 * kDeg + lean * d;
    for (int s = 0; s < 2; ++s) {
      pose.feet[static_cast<std::size_t>(s)].yaw +=
          kSideSign[static_cast<std::size_t>(s)] * 10 * kDeg * d;
      pose.arms[static_cast<std::size_t>(s)] =
          arm_from_angles(2 * kDeg + d * 80 * kDeg - d * lean, 8 * kDeg, 12 * kDeg,
                          kSideSign[static_cast<std::size_t>(s)]);
    }
  });
}

// Down on one knee in 1.0-1.4 s, held (the stated time, else 0.6-1.2 s) and up again, the feet
// gliding as before issue 30 (FeetPath::kGlided); or, when
// the stand up after it rises from the knees (`stays_down`), held and left kneeling: the held
// time is then measured from the middle of going down to the clause's end, as a sit's.
void kneel(Animator& animator, const Clause& clause, bool stays_down, const std::string& label) {
  const int knee_down = animator.nuisance_choice(2);
  const double down = animator.nuisance(1.0, 1.4);
  const double usual = animator.nuisance(0.6, 1.2);
  const Vec3 position = animator.position();
  const double heading = animator.heading();
  if (stays_down) {
    const double held = clause.duration_s > 0
                            ? std::max(0.2, clause.duration_s - down / 2 - 0.5 * animator.dt())
                            : usual;
    play(animator, down + held, label, [&](Pose& pose, double t) {
      pose = animator.kneeling_pose(position, heading, knee_down, ease(t / down));
    });
    animator.kneel_on(knee_down);
    return;
  }
  const double held = held_time(clause, down, usual);
  const double duration = 2 * down + held;
  play(animator, duration, label, [&](Pose& pose, double t) {
    pose = animator.kneeling_pose(position, heading, knee_down,
                                  hold(t, 0, down, down + held, duration), FeetPath::kGlided);
  });
}

void bow(Animator& animator, const Clause& clause, const std::string& label) {
  const double down = animator.nuisance(0.7, 1.0);
  const double held = held_time(clause, down, animator.nuisance(0.3, 0.8));
  const double duration = 2 * down + held;
  const double lean = animator.nuisance(25, 40) * kDeg;
  const double chest = animator.nuisance(10, 20) * kDeg;
  const Vec3 facing = forward_of(animator.heading());
  play(animator, duration, label, [&](Pose& pose, double t) {
    const double d = hold(t, 0, down, down + held, duration);
    pose.lean = 3 * kDeg + lean * d;
    pose.chest_bend = chest * d;
    pose.neck_bend = 20 * kDeg * d;
    pose.root -= facing * (60 * d);
    for (int s = 0; s < 2; ++s) {
      // Arms hang: undo the trunk's bend so they point down.
      pose.arms[static_cast<std::size_t>(s)] =
          arm_from_angles(2 * kDeg - (lean + chest) * d * 0.8, 7 * kDeg, 12 * kDeg,
                          kSideSign[static_cast<std::size_t>(s)]);
    }
  });
}

// std::invalid_argument unless `meaning` has 1 to kMaxClauses clauses whose durations are
// allowed and within (0, kMaxClauseSeconds] s when stated.
void check_animatable(const Meaning& meaning) {
  if (meaning.clauses.empty())
    throw std::invalid_argument("animate: a meaning needs at least one clause");
  if (meaning.clauses.size() > kMaxClauses)
    throw std::invalid_argument("animate: a meaning has at most 3 clauses");
  for (const Clause& clause : meaning.clauses) {
    if (clause.duration_s != 0 && !takes_duration(clause.action))
      throw std::invalid_argument("animate: " + std::string(action_name(clause.action)) +
                                  " takes no duration");
    if (clause.duration_s < 0 || clause.duration_s > kMaxClauseSeconds)
      throw std::invalid_argument("animate: a duration outside (0, 600] s");
  }
  if (const std::string problem = posture_problem(meaning); !problem.empty())
    throw std::invalid_argument("animate: " + problem);
}

// Animates `clause` at the end of the timeline; its frames and what it drew.
ClauseRealisation perform_clause(Animator& animator, const Meaning& meaning, std::size_t c,
                                 const std::string& label) {
  const Clause& clause = meaning.clauses[c];
  ClauseRealisation realised;
  realised.first_frame = animator.frame_count();
  switch (clause.action) {
    case Action::kStand:
      if (clause.duration_s > 0) {
        animator.idle(clause.duration_s + animator.dt(), label);
      } else {
        animator.idle(animator.nuisance(1.5, 3.0), label);
      }
      break;
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun:
    case Action::kCircle: {
      const LocomotionPlan plan = locomotion(animator, clause, label);
      realised.speed_mm_per_s = plan.speed;
      realised.repetitions = plan.steps;
      realised.turn_deg = plan.turn_deg;
      break;
    }
    case Action::kTurn: {
      if (clause.angle_deg != 0 && clause.angle_deg != 90 && clause.angle_deg != 180) {
        throw std::invalid_argument("turns are 90 or 180 degrees");
      }
      const LocomotionPlan plan = turn_in_place(animator, clause, label);
      realised.repetitions = plan.steps;
      realised.turn_deg = plan.turn_deg;
      break;
    }
    case Action::kJump: realised.repetitions = jump(animator, clause, label, false); break;
    case Action::kHop: realised.repetitions = jump(animator, clause, label, true); break;
    case Action::kWave: realised.repetitions = wave(animator, clause, label); break;
    case Action::kRaiseArms: raise_arms(animator, clause, label); break;
    case Action::kKick: kick(animator, clause, label); break;
    case Action::kSquat: squat(animator, clause, label); break;
    case Action::kKneel: kneel(animator, clause, kneels_until_stand_up(meaning, c), label); break;
    case Action::kBow: bow(animator, clause, label); break;
    default:  // the arm, head and trunk actions (arm_actions.hpp, body_actions.hpp)
      realised.repetitions = is_trunk_action(clause.action)
                                 ? perform_trunk_action(animator, clause, label)
                                 : perform_arm_action(animator, clause, label);
      break;
  }
  realised.end_frame = animator.frame_count();
  return realised;
}

}  // namespace

const std::map<std::string, Variation>& variation_names() {
  static const std::map<std::string, Variation> names = {{"varied", Variation::kVaried},
                                                         {"canonical", Variation::kCanonical}};
  return names;
}

BodyShape make_body(double height, std::mt19937_64& rng, double jitter) {
  const auto j = [&] { return 1.0 + uniform(rng, -jitter, jitter); };
  BodyShape body;
  body.height = height;
  // Fractions of height after Winter (hip 0.530, chest 0.720, shoulder 0.818, chin 0.870).
  body.pelvis_to_waist = 0.080 * height * j();
  body.waist_to_chest = 0.115 * height * j();
  body.chest_to_neck = 0.125 * height * j();
  body.neck_to_head = 0.045 * height * j();
  body.shoulder_height = 0.095 * height * j();
  body.shoulder_half_width = 0.100 * height * j();
  body.upper_arm = 0.186 * height * j();
  body.forearm = 0.146 * height * j();
  body.hip_half_width = 0.052 * height * j();
  const double leg = j();
  body.thigh = 0.245 * height * leg * j();
  body.shin = 0.246 * height * leg * j();
  body.ankle_height = 0.039 * height * j();
  body.foot_scale = height / 1000.0 * j();
  return body;
}

ProceduralMotion animate(const Meaning& meaning, const BodyShape& body, double fps,
                         std::mt19937_64& rng, Variation variation) {
  check_animatable(meaning);
  Animator animator(body, fps, rng, variation);
  ProceduralMotion result;
  // No idle inside a stated time (idles_in_gap): beside a timed stand, after a timed last sit.
  const double first_idle = animator.nuisance(0.3, 0.7);
  // A first stand up rises from a seat, or from the knees if it says so.
  if (start_posture(meaning) != Posture::kStanding) start_low(animator, start_posture(meaning));
  if (idles_in_gap(meaning, 0)) animator.idle(first_idle, "idle");
  for (std::size_t c = 0; c < meaning.clauses.size(); ++c) {
    result.clauses.push_back(perform_clause(animator, meaning, c, std::to_string(c)));
    const double idle =
        c + 1 < meaning.clauses.size() ? animator.nuisance(0.2, 0.4) : animator.nuisance(0.3, 0.7);
    if (idles_in_gap(meaning, c + 1)) animator.idle(idle, "idle");
  }
  result.motion = animator.build();
  return result;
}

}  // namespace jl2p
