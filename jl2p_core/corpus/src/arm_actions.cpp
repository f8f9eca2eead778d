// The arm and head actions: each goes out from the rest pose (standing, or seated after a sit),
// does its gesture and comes back, the trunk and legs helping where a person's would. An arm
// goes straight along a direction (its bones swung along great circles from rest), or its wrist
// goes along a line to a point (two-bone IK); timings and ranges not stated are nuisances.
#include "arm_actions.hpp"

#include <cmath>
#include <stdexcept>

namespace jl2p::animation {
namespace {

// ---- shared geometry ----

// The facing frame's left, up and forward.
struct Facing {
  Vec3 left, up, forward;
  explicit Facing(double heading)
      : left(left_of(heading)), up(0, 1, 0), forward(forward_of(heading)) {}
  // A direction given in the facing frame (x left, y up, z forward), in the world.
  Vec3 world(const Vec3& local) const {
    return local.x() * left + local.y() * up + local.z() * forward;
  }
};

// The arm straight along `world_direction`, in the pose's chest frame.
ArmPose straight_arm(const SkeletonBuilder& builder, const Pose& pose,
                     const Vec3& world_direction) {
  ArmPose arm;
  arm.upper = arm.fore = builder.trunk(pose).chest.transpose() * world_direction.normalized();
  return arm;
}

Vec3 shoulder_of(const SkeletonBuilder& builder, const Pose& pose, int side) {
  return builder.shoulder(builder.trunk(pose), side);
}

// The arm of `side` the share `u` of its way from `rest` to its wrist at `goal` (world): the
// wrist on the straight line between, the elbow's bend turning from rest's towards `pole` (so
// the arm is `rest` at 0; bones swung directly could cross the body's middle).
ArmPose toward(const SkeletonBuilder& builder, const Pose& pose, int side, const ArmPose& rest,
               const Vec3& goal, const Vec3& pole, double u) {
  const TrunkFrames trunk = builder.trunk(pose);
  const BodyShape& body = builder.body();
  const Vec3 shoulder = builder.shoulder(trunk, side);
  const Vec3 elbow = trunk.chest * rest.upper.normalized() * body.upper_arm;  // from the shoulder
  const Vec3 wrist = elbow + trunk.chest * rest.fore.normalized() * body.forearm;
  const Vec3 along = wrist.normalized();
  Vec3 bend = elbow - elbow.dot(along) * along;
  bend = bend.norm() > 1e-6 ? Vec3(bend.normalized()) : Vec3(pole.normalized());
  const Vec3 target = shoulder + wrist + (goal - shoulder - wrist) * u;
  return builder.arm_reaching(pose, side, target, slerp(bend, pole.normalized(), u));
}

// A smooth swing from `from` to `to` near `via` at its middle (a quadratic Bezier of each
// bone's direction through `via`), at the share `u`.
ArmPose swing_through(const ArmPose& from, const ArmPose& via, const ArmPose& to, double u) {
  const auto bezier = [u](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 control = 2 * b - 0.5 * (a + c);
    return Vec3(((1 - u) * (1 - u) * a + 2 * u * (1 - u) * control + u * u * c).normalized());
  };
  ArmPose arm;
  arm.upper = bezier(from.upper, via.upper, to.upper);
  arm.fore = bezier(from.fore, via.fore, to.fore);
  return arm;
}

// `arm` turned forward (up in front) by `angle` rad about the chest's left-right axis.
ArmPose turned_forward(const ArmPose& arm, double angle) {
  const Mat3 turn = rot_x(-angle);
  ArmPose turned;
  turned.upper = turn * arm.upper;
  turned.fore = turn * arm.fore;
  return turned;
}

// A resting arm kept hanging while the trunk leans `extra_lean` rad further forward (an arm
// fixed to the chest would swing back): turned forward by most of the lean.
ArmPose hanging(const ArmPose& rest, double extra_lean) {
  return turned_forward(rest, 0.8 * extra_lean);
}

// The arms a one- or two-handed action uses (left, right); no side is the right hand.
std::array<bool, 2> arms_of(Side side) {
  return {side == Side::kLeft || side == Side::kBoth, side != Side::kLeft};
}

bool seated(const Animator& animator) {
  return animator.posture() == Posture::kSeated;
}

// The fastest a wrist goes in an unhurried gesture, mm/s.
constexpr double kEasyWristSpeed = 3200;

// Out, held, back: a gesture that goes to a pose in `out` s, holds it and returns in `back` s.
struct Gesture {
  double out = 0.5, held = 1.0, back = 0.5;
  double duration() const { return out + held + back; }
  double at(double t) const { return hold(t, 0, out, out + held, duration()); }
  // Out and back made long enough for a straight arm of `arm` mm swinging `angle` rad to stay
  // under kEasyWristSpeed (an eased swing peaks at 1.875 times its mean speed): a wide swing
  // takes longer than the drawn time.
  void unhurried(double angle, double arm) {
    const double least = 1.875 * angle * arm / kEasyWristSpeed;
    out = std::max(out, least);
    back = std::max(back, least);
  }
};

// The angle (rad) between the rest direction of the arm of `side` (shoulder to wrist) and
// `world_direction`.
double swing_angle(const Animator& animator, int side, const Vec3& world_direction) {
  const Pose rest = animator.rest_pose(animator.position(), animator.heading());
  const BodyShape& body = animator.builder().body();
  const ArmPose& arm = rest.arms[static_cast<std::size_t>(side)];
  const Vec3 along =
      animator.builder().trunk(rest).chest *
      (arm.upper.normalized() * body.upper_arm + arm.fore.normalized() * body.forearm);
  return std::acos(std::clamp(along.normalized().dot(world_direction.normalized()), -1.0, 1.0));
}

// 0 -> 1 over [0, length] s at a constant rate, easing in and out over `ramp` s at the ends
// (the rate is continuous, so a stroke starts and stops at rest).
double ramped_progress(double t, double length, double ramp) {
  ramp = std::min(ramp, 0.5 * length);
  const double rate = 1.0 / (length - ramp);
  t = std::clamp(t, 0.0, length);
  if (t < ramp) return 0.5 * rate * t * t / ramp;
  if (t > length - ramp) return 1 - 0.5 * rate * (length - t) * (length - t) / ramp;
  return rate * (t - 0.5 * ramp);
}

// The foot raised onto its toes until the ankle is `rise` mm higher: pitched about the toe
// joint, which stays where it was.
void rise_on_toes(const BodyShape& body, FootPose& foot, int side, double rise) {
  if (rise <= 0) return;
  const double sign = kSideSign[static_cast<std::size_t>(side)];
  const Vec3 to_toe = (ball_offset(sign) + toe_offset(sign)) * body.foot_scale;  // foot frame
  const Vec3 toe = foot.ankle + rot_y(foot.yaw) * rot_x(-foot.pitch) * to_toe;
  // The ankle above the toe at pitch p: a cos(p) + b sin(p) = radius cos(p - atan2(b, a)).
  const double a = -to_toe.y(), b = -to_toe.z();
  const double radius = std::hypot(a, b);
  const double now = a * std::cos(foot.pitch) + b * std::sin(foot.pitch);
  foot.pitch = std::atan2(b, a) + std::acos(std::min(now + rise, 0.999 * radius) / radius);
  foot.ankle = toe - rot_y(foot.yaw) * rot_x(-foot.pitch) * to_toe;
}

// The root lowered where needed so that both legs reach their ankles (knees never locked).
void keep_legs_reaching(const SkeletonBuilder& builder, Pose& pose) {
  const double reach = 0.997 * builder.leg_length();
  for (int s = 0; s < 2; ++s) {
    const Vec3 hip = builder.hip(pose, s);
    const Vec3 ankle = pose.feet[static_cast<std::size_t>(s)].ankle;
    const double across = Vec3(hip.x() - ankle.x(), 0, hip.z() - ankle.z()).norm();
    if (across < reach)
      pose.root.y() =
          std::min(pose.root.y(), ankle.y() + std::sqrt(reach * reach - across * across));
  }
}

// Both heels raised by `rise` mm (standing only) and the root with them.
void on_toes(const Animator& animator, Pose& pose, double rise) {
  if (seated(animator) || rise <= 0) return;
  for (int s = 0; s < 2; ++s)
    rise_on_toes(animator.builder().body(), pose.feet[static_cast<std::size_t>(s)], s, rise);
  pose.root.y() += rise;
  keep_legs_reaching(animator.builder(), pose);
}

// The time in [from, to], to a millisecond, at which `inside` changes from what it is at `from`
// (judged on the one-frame motion of the pose `shape` makes at a time; it must change once).
template <typename Shape, typename Inside>
double crossing_time(const Animator& animator, const Shape& shape, double from, double to,
                     const Inside& inside) {
  Motion frame(1, 1.0 / animator.dt());
  const auto at = [&](double t) {
    Pose pose = animator.rest_pose(animator.position(), animator.heading());
    shape(pose, t);
    animator.builder().build(pose, frame, 0);
    return inside(frame);
  };
  const bool start = at(from);
  while (to - from > 1e-3) {
    const double middle = 0.5 * (from + to);
    (at(middle) == start ? from : to) = middle;
  }
  return 0.5 * (from + to);
}

// ---- point and reach ----

// Where an arm points, facing frame (x left, y up, z forward), for the arm of `side` (+1 left).
// A hand pointing across the body points a little more ahead, clear of the chest; seated, a hand
// pointing down passes outside the thighs.
Vec3 pointing_direction(Direction direction, double side, bool on_seat) {
  switch (direction) {
    case Direction::kForward: return {0, 0.05, 1};
    case Direction::kLeft: return side > 0 ? Vec3(1, 0, 0.15) : Vec3(1, 0.05, 0.35);
    case Direction::kRight: return side < 0 ? Vec3(-1, 0, 0.15) : Vec3(-1, 0.05, 0.35);
    case Direction::kUp: return {0.1 * side, 1, 0.2};
    case Direction::kDown: return on_seat ? Vec3(0.15 * side, -0.6, 0.8) : Vec3(0, -0.7, 0.7);
    default:
      throw std::invalid_argument("animate: no point " + std::string(direction_name(direction)));
  }
}

// The stated arm(s) raised straight towards the direction, held and lowered; a hand pointing
// across the body turns the chest 20-30 deg with it.
int point(Animator& animator, const Clause& clause, const std::string& label) {
  const std::array<bool, 2> arms = arms_of(clause.side);
  const Direction direction =
      clause.direction == Direction::kNone ? Direction::kForward : clause.direction;
  Gesture gesture{animator.nuisance(0.4, 0.6), animator.nuisance(0.8, 1.5),
                  animator.nuisance(0.4, 0.6)};
  const double yaw = animator.nuisance(-6, 6) * kDeg;
  const double pitch = animator.nuisance(-5, 5) * kDeg;
  const double across = direction == Direction::kLeft    ? 1.0
                        : direction == Direction::kRight ? -1.0
                                                         : 0.0;
  const bool crossing = (across > 0 && arms[1]) || (across < 0 && arms[0]);
  const double twist = crossing ? across * animator.nuisance(20, 30) * kDeg : 0.0;
  const Facing facing(animator.heading());
  std::array<Vec3, 2> aim;
  for (int s = 0; s < 2; ++s)
    aim[static_cast<std::size_t>(s)] = facing.world(
        rot_y(yaw) * rot_x(-pitch) *
        pointing_direction(direction, kSideSign[static_cast<std::size_t>(s)], seated(animator))
            .normalized());
  for (int s = 0; s < 2; ++s) {
    const auto i = static_cast<std::size_t>(s);
    if (!arms[i]) continue;
    // Across the body the arm swings through the front (see below): rest to ahead to the aim.
    const double angle = twist * kSideSign[i] < 0
                             ? swing_angle(animator, s, facing.forward) +
                                   std::acos(std::clamp(facing.forward.dot(aim[i]), -1.0, 1.0))
                             : swing_angle(animator, s, aim[i]);
    gesture.unhurried(angle, animator.builder().arm_length());
  }
  const SkeletonBuilder& builder = animator.builder();
  play(animator, gesture.duration(), label, [&](Pose& pose, double t) {
    const double u = gesture.at(t);
    pose.chest_twist += twist * u;
    for (std::size_t i = 0; i < 2; ++i) {
      if (!arms[i]) continue;
      const ArmPose target = straight_arm(builder, pose, aim[i]);
      // A hand pointing across the body goes there through the front, clear of the other arm.
      const bool across_body = twist * kSideSign[i] < 0;
      pose.arms[i] =
          across_body
              ? swing_through(pose.arms[i], straight_arm(builder, pose, facing.forward), target, u)
              : blend(pose.arms[i], target, u);
    }
  });
  return 0;
}

// How a reach moves the body at its fullest: the straight arm's direction (facing frame, for
// the left arm; x mirrored for the right), the trunk's extra lean and bend (rad), the root
// moved back and down (mm) and the heels raised (mm).
struct ReachShape {
  Vec3 direction = Vec3::UnitZ();
  double lean = 0, chest = 0;
  double back = 0, drop = 0, toes = 0;
};

ReachShape reach_shape(Animator& animator, Direction direction) {
  ReachShape shape;
  switch (direction) {
    case Direction::kForward:  // at shoulder height, leaning into it
      shape.direction = Vec3(-0.04, animator.nuisance(-0.04, 0.04), 1);
      shape.lean = animator.nuisance(14, 22) * kDeg;
      shape.back = 40;
      break;
    case Direction::kUp:  // overhead, on the toes
      shape.direction = Vec3(0.05, 1, animator.nuisance(0.05, 0.15));
      shape.toes = animator.nuisance(40, 60);
      break;
    case Direction::kDown:  // bent at the waist and a little at the knees, the hand low ahead
      shape.direction = Vec3(0, -0.9, animator.nuisance(0.4, 0.5));
      shape.lean = animator.nuisance(52, 60) * kDeg;
      shape.chest = animator.nuisance(8, 14) * kDeg;
      shape.back = 60;
      shape.drop = animator.nuisance(0.10, 0.15) * animator.standing_root_height();
      break;
    default:
      throw std::invalid_argument("animate: no reach " + std::string(direction_name(direction)));
  }
  if (seated(animator)) {  // on the seat; reaching down beside the legs
    shape.back = shape.drop = 0;
    if (direction == Direction::kDown) shape.direction = Vec3(0.35, -0.85, 0.4);
  }
  return shape;
}

// The hand of `side` resting on its hip (the elbow out), world.
Vec3 hand_on_hip(const Animator& animator, const Pose& pose, int side) {
  const Facing facing(pose.heading);
  const BodyShape& body = animator.builder().body();
  return animator.builder().hip(pose, side) +
         facing.left * (kSideSign[static_cast<std::size_t>(side)] * 0.04 * body.height) +
         facing.up * (0.04 * body.height);
}

// The stated arm(s) straight forward, up or down, held and back; the other arm hangs, or rests
// on the hip when bending down.
int reach(Animator& animator, const Clause& clause, const std::string& label) {
  const std::array<bool, 2> arms = arms_of(clause.side);
  Gesture gesture{animator.nuisance(0.5, 0.7), animator.nuisance(0.5, 1.0),
                  animator.nuisance(0.5, 0.7)};
  const Direction direction =
      clause.direction == Direction::kNone ? Direction::kForward : clause.direction;
  const ReachShape shape = reach_shape(animator, direction);
  const Facing facing(animator.heading());
  std::array<Vec3, 2> aim;
  for (int s = 0; s < 2; ++s) {
    const auto i = static_cast<std::size_t>(s);
    aim[i] = facing.world(
        Vec3(shape.direction.x() * kSideSign[i], shape.direction.y(), shape.direction.z()));
    if (arms[i])
      gesture.unhurried(swing_angle(animator, s, aim[i]), animator.builder().arm_length());
  }
  const SkeletonBuilder& builder = animator.builder();
  play(animator, gesture.duration(), label, [&](Pose& pose, double t) {
    const double u = gesture.at(t);
    pose.lean += shape.lean * u;
    pose.chest_bend += shape.chest * u;
    pose.root += facing.forward * (-shape.back * u) - facing.up * (shape.drop * u);
    on_toes(animator, pose, shape.toes * u);
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      if (arms[i]) {
        pose.arms[i] = blend(pose.arms[i], straight_arm(builder, pose, aim[i]), u);
      } else if (direction == Direction::kDown) {
        pose.arms[i] = toward(builder, pose, s, pose.arms[i], hand_on_hip(animator, pose, s),
                              facing.left * kSideSign[i] - facing.forward, u);
      } else {
        pose.arms[i] = blend(pose.arms[i], hanging(pose.arms[i], shape.lean + shape.chest), u);
      }
    }
  });
  return 0;
}

// ---- stretch ----

// What the checker (arm_checks.cpp) takes for arms stretched up (both wrists above the head
// point and within 0.3 m of each other) or out (both wrists within 0.2 arm of their shoulder's
// height and at least 0.8 arm out to their sides).
bool stretched(const Motion& frame, bool up, double heading, double arm) {
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 from_shoulder = frame.joint(0, kWrist[i]) - frame.joint(0, kShoulder[i]);
    const bool ok = up ? frame.joint(0, kWrist[i]).y() > frame.joint(0, kit::kBUN).y()
                       : std::abs(from_shoulder.y()) <= 0.2 * arm &&
                             from_shoulder.dot(left_of(heading)) * kSideSign[i] >= 0.8 * arm;
    if (!ok) return false;
  }
  return !up || (frame.joint(0, kit::kLW) - frame.joint(0, kit::kRW)).norm() < 300;
}

// `gesture.held` set so that the frames inside (`inside` true) last `seconds`: the gesture's
// shape crosses in once on the way out and out once on the way back.
template <typename Shape, typename Inside>
void fit_held_time(const Animator& animator, Gesture& gesture, const Shape& shape,
                   const Inside& inside, double seconds) {
  const double in = crossing_time(animator, shape, 0, gesture.out, inside);
  const double out =
      crossing_time(animator, shape, gesture.out + gesture.held, gesture.duration(), inside);
  const double ramps = (gesture.out - in) + (out - gesture.out - gesture.held);
  gesture.held = std::max(0.2, seconds - ramps);
}

// Both arms straight overhead with the wrists together, on the toes and the back arched, or
// straight out to the sides with the chest open; held for the stated time (the time the arms are
// up or out as the checker sees it), else 1-2 s.
int stretch(Animator& animator, const Clause& clause, const std::string& label) {
  const Direction direction =
      clause.direction == Direction::kNone ? Direction::kUp : clause.direction;
  if (direction != Direction::kUp && direction != Direction::kOut)
    throw std::invalid_argument("animate: no stretch " + std::string(direction_name(direction)));
  const bool up = direction == Direction::kUp;
  Gesture gesture{animator.nuisance(0.7, 1.0), animator.nuisance(1.0, 2.0),
                  animator.nuisance(0.7, 1.0)};
  const BodyShape& body = animator.builder().body();
  const double arm = animator.builder().arm_length();
  const double gap = animator.nuisance(60, 120);  // between the wrists overhead, mm
  const double inward =
      std::asin(std::clamp((body.shoulder_half_width - 0.5 * gap) / arm, 0.0, 0.5));
  const double arch = animator.nuisance(6, 9) * kDeg;
  const double toes = animator.nuisance(30, 50);
  const double level = animator.nuisance(-0.05, 0.05);
  const Pose rest = animator.rest_pose(animator.position(), animator.heading());
  // Up through the front (a straight swing to the wrists together would cross the arms).
  std::array<ArmPose, 2> targets, ahead;
  for (std::size_t i = 0; i < 2; ++i) {
    ahead[i].upper = ahead[i].fore = Vec3(0.15 * kSideSign[i], 0, 1).normalized();
    targets[i].upper = targets[i].fore =
        up ? Vec3(-kSideSign[i] * std::sin(inward), std::cos(inward), 0.06).normalized()
           : Vec3(kSideSign[i], level, 0).normalized();
    gesture.unhurried(
        std::acos(std::clamp(rest.arms[i].upper.normalized().dot(targets[i].upper), -1.0, 1.0)),
        arm);
  }
  const auto shape = [&](Pose& pose, double t) {
    const double u = gesture.at(t);
    for (std::size_t i = 0; i < 2; ++i)
      pose.arms[i] = up ? swing_through(pose.arms[i], ahead[i], targets[i], u)
                        : blend(pose.arms[i], targets[i], u);
    if (up) {
      pose.lean -= arch * u;
      pose.neck_bend -= 10 * kDeg * u;
      on_toes(animator, pose, toes * u);
    } else {
      pose.chest_bend -= 0.6 * arch * u;
    }
  };
  if (clause.duration_s > 0) {
    const double heading = animator.heading();
    fit_held_time(
        animator, gesture, shape,
        [&](const Motion& frame) { return stretched(frame, up, heading, arm); }, clause.duration_s);
  }
  play(animator, gesture.duration(), label, shape);
  return 0;
}

// ---- wipe ----

// Whether the checker (arm_checks.cpp) takes the wrist of `side` to be out on a surface: at
// least 0.3 arm ahead of its shoulder and not more than 0.5 arm above it.
bool out_on_surface(const Motion& frame, int side, double heading, double arm) {
  const auto i = static_cast<std::size_t>(side);
  const Vec3 from_shoulder = frame.joint(0, kWrist[i]) - frame.joint(0, kShoulder[i]);
  return from_shoulder.dot(forward_of(heading)) >= 0.3 * arm && from_shoulder.y() <= 0.5 * arm;
}

// A wipe: the hand out to a surface (a table at about half the body's height, leant over, or a
// window ahead at shoulder height), strokes on it, and back.
struct WipePlan {
  int arm = 1;
  bool circles = false;
  double lean = 0, drop = 0;  // at the surface: the trunk's extra lean (rad), the root lowered (mm)
  Vec3 centre = Vec3::Zero();                           // world, mm: the strokes' middle
  Vec3 inward = Vec3::UnitX(), second = Vec3::UnitZ();  // across (to the body's middle), along
  double size = 0;                                      // half the sweep, or the radius, mm
  int strokes = 0;                                      // back-and-forth cycles or circles
  Gesture gesture;                                      // out to the surface, wiping (held), back
  double ramp = 0.15;                                   // s, the strokes' start and stop

  // The wrist's target at `t` s: the strokes start and end at the same point.
  Vec3 hand(double t) const {
    const double phase = 2 * kPi * strokes * ramped_progress(t - gesture.out, gesture.held, ramp);
    if (!circles) return centre + inward * (size * std::sin(phase));
    return centre + size * (inward * std::cos(phase) + second * std::sin(phase));
  }

  void shape(const SkeletonBuilder& builder, Pose& pose, double t) const {
    const double u = gesture.at(t);
    const Facing facing(pose.heading);
    pose.lean += lean * u;
    pose.root.y() -= drop * u;
    const auto i = static_cast<std::size_t>(arm);
    const Vec3 pole = facing.left * (0.7 * kSideSign[i]) - facing.up;
    pose.arms[i] = toward(builder, pose, arm, pose.arms[i], hand(t), pole, u);
    pose.arms[1 - i] = blend(pose.arms[1 - i], hanging(pose.arms[1 - i], lean), u);
  }
};

// Where the strokes go: on a table (leaning 30-38 deg, the knees a little bent), the strokes
// starting 0.42-0.5 arm ahead of the shoulder and as low as the arm reaches with them (about
// half the body's height), or on a window 0.8 arm ahead at about shoulder height.
void place_wipe(Animator& animator, WipePlan& plan) {
  const SkeletonBuilder& builder = animator.builder();
  const double arm = builder.arm_length();
  const bool table = animator.nuisance_choice(2) == 0;
  if (table) {
    plan.lean = animator.nuisance(30, 38) * kDeg;
    plan.drop = animator.nuisance(60, 90);
  }
  Pose surface = animator.rest_pose(animator.position(), animator.heading());
  surface.lean += plan.lean;
  surface.root.y() -= plan.drop;
  const Vec3 shoulder = shoulder_of(builder, surface, plan.arm);
  const Facing facing(animator.heading());
  plan.inward = facing.left * -kSideSign[static_cast<std::size_t>(plan.arm)];
  const double across = 0.1;  // the start inside the shoulder, arm lengths
  const double size = plan.size / arm;
  if (table) {
    const double ahead = animator.nuisance(0.42, 0.5);
    // The strokes' farthest reach ahead and to the side, arm lengths.
    const double forward = ahead + (plan.circles ? size : 0.0);
    const double side = plan.circles ? std::max(across, 2 * size - across) : across + size;
    const double below = std::sqrt(std::max(0.09, 0.96 * 0.96 - forward * forward - side * side));
    plan.centre =
        shoulder + arm * (facing.forward * ahead - facing.up * below + plan.inward * across);
    plan.second = facing.forward;
  } else {
    plan.centre = shoulder + arm * (facing.forward * 0.8 + plan.inward * across +
                                    facing.up * animator.nuisance(-0.05, 0.1));
    plan.second = facing.up;
  }
  // Circles start from that point, inside their centre.
  if (plan.circles) plan.centre -= plan.inward * plan.size;
}

// Wiping with the stated hand, back and forth (side to side, 150-250 mm) or in circles (80-150
// mm radius) on the surface, 0.7-1.0 s a stroke; the stated time is the time the hand is out on
// the surface as the checker sees it.
int wipe(Animator& animator, const Clause& clause, const std::string& label) {
  if (clause.side == Side::kBoth) throw std::invalid_argument("animate: a wipe is one-handed");
  if (clause.manner != Manner::kNone && clause.manner != Manner::kBackAndForth &&
      clause.manner != Manner::kCircles)
    throw std::invalid_argument("animate: no wipe " + std::string(manner_name(clause.manner)));
  WipePlan plan;
  plan.arm = clause.side == Side::kLeft ? 0 : 1;
  plan.circles = clause.manner == Manner::kCircles;
  plan.size = plan.circles ? animator.nuisance(80, 150) : animator.nuisance(75, 125);
  plan.gesture = {animator.nuisance(0.45, 0.55), 1.0, animator.nuisance(0.45, 0.55)};
  const double cycle = animator.nuisance(0.7, 1.0);
  place_wipe(animator, plan);
  plan.strokes = clause.count;
  if (clause.duration_s > 0) {
    const double arm = animator.builder().arm_length();
    const double heading = animator.heading();
    fit_held_time(
        animator, plan.gesture,
        [&](Pose& pose, double t) { plan.shape(animator.builder(), pose, t); },
        [&](const Motion& frame) { return out_on_surface(frame, plan.arm, heading, arm); },
        clause.duration_s);
    if (plan.strokes == 0)
      plan.strokes = std::max(1, static_cast<int>(std::lround(plan.gesture.held / cycle)));
  } else {
    if (plan.strokes == 0) plan.strokes = uniform_int(animator.rng(), 3, 6);
    plan.gesture.held = plan.strokes * cycle;
  }
  play(animator, plan.gesture.duration(), label,
       [&](Pose& pose, double t) { plan.shape(animator.builder(), pose, t); });
  return plan.strokes;
}

// ---- throw ----

// An arm pose of the throwing arm, chest frame, for the left arm (x mirrored for the right).
ArmPose throw_key(const Vec3& upper, const Vec3& fore, double side) {
  ArmPose arm;
  arm.upper = Vec3(side * upper.x(), upper.y(), upper.z()).normalized();
  arm.fore = Vec3(side * fore.x(), fore.y(), fore.z()).normalized();
  return arm;
}

// A throw: wind up (`windup` s, then a pause), swing through the release (`whip` s, the release
// at its middle, the fastest), follow through and recover to rest. Keyframes of the throwing
// arm, the trunk's twist (+ = left) and lean and the root's shift forward (mm) at the wind-up
// and the follow-through.
struct ThrowPlan {
  int arm = 1;
  bool overarm = true;
  double windup = 0.6, pause = 0.1, whip = 0.36, recover = 0.7;
  ArmPose cocked, release, follow;
  double twist_cocked = 0, twist_follow = 0, lean_cocked = 0, lean_follow = 0;
  double root_cocked = 0, root_follow = 0, other_raise = 0;

  double duration() const { return windup + pause + whip + recover; }

  // The phase at `t`: 0 -> 1 winding up, 1 -> 2 swinging, 2 -> 3 recovering.
  double phase(double t) const {
    if (t < windup) return ease(t / windup);
    if (t < windup + pause) return 1;
    if (t < windup + pause + whip) {
      // A whip: smoothstep, whose peak speed is 1.5 times its mean (not 1.875 as ease's).
      const double u = (t - windup - pause) / whip;
      return 1 + u * u * (3 - 2 * u);
    }
    return 2 + ease((t - windup - pause - whip) / recover);
  }

  // A keyed value: rest (0) -> cocked -> follow-through -> rest (0).
  static double keyed(double phase, double cocked, double follow) {
    if (phase <= 1) return cocked * phase;
    if (phase <= 2) return cocked + (follow - cocked) * (phase - 1);
    return follow * (3 - phase);
  }

  void shape(const SkeletonBuilder& builder, Pose& pose, double t) const {
    const double p = phase(t);
    const auto i = static_cast<std::size_t>(arm);
    const ArmPose rest = pose.arms[i];
    pose.chest_twist += keyed(p, twist_cocked, twist_follow);
    pose.lean += keyed(p, lean_cocked, lean_follow);
    pose.root += forward_of(pose.heading) * keyed(p, root_cocked, root_follow);
    keep_legs_reaching(builder, pose);
    pose.arms[i] = p <= 1   ? blend(rest, cocked, p)
                   : p <= 2 ? swing_through(cocked, release, follow, p - 1)
                            : blend(follow, rest, p - 2);
    // The other arm rises ahead to aim while winding up and pulls down through the throw.
    pose.arms[1 - i] = turned_forward(pose.arms[1 - i], keyed(p, other_raise, -0.3 * other_raise));
  }
};

ThrowPlan throw_plan(Animator& animator, const Clause& clause) {
  ThrowPlan plan;
  plan.arm = clause.side == Side::kLeft ? 0 : 1;
  plan.overarm = clause.manner != Manner::kUnderarm;
  const double side = kSideSign[static_cast<std::size_t>(plan.arm)];
  plan.windup = plan.overarm ? animator.nuisance(0.5, 0.7) : animator.nuisance(0.45, 0.55);
  plan.pause = animator.nuisance(0.05, 0.12);
  plan.whip = plan.overarm ? animator.nuisance(0.38, 0.46) : animator.nuisance(0.4, 0.5);
  plan.recover = plan.overarm ? animator.nuisance(0.6, 0.8) : animator.nuisance(0.5, 0.6);
  plan.root_follow = animator.nuisance(80, 120);
  plan.other_raise = animator.nuisance(35, 55) * kDeg;
  if (plan.overarm) {  // the hand back and up behind the shoulder, whipped over it
    plan.cocked = throw_key({0.8, 0.25, -0.3}, {0, 0.85, -0.5}, side);
    plan.release = throw_key({0.25, 0.55, 0.8}, {0, 0.35, 0.94}, side);
    plan.follow = throw_key({-0.2, -0.3, 0.93}, {-0.2, -0.45, 0.87}, side);
    plan.twist_cocked = side * animator.nuisance(17, 23) * kDeg;
    plan.lean_cocked = -4 * kDeg;
    plan.lean_follow = animator.nuisance(12, 18) * kDeg;
    plan.root_cocked = -30;
  } else {  // the arm straight, swung back low behind the hip and forward through the bottom
    plan.cocked = throw_key({0.12, -0.72, -0.68}, {0.12, -0.72, -0.68}, side);
    plan.release = throw_key({0.1, -0.9, 0.42}, {0.1, -0.9, 0.42}, side);
    plan.follow = throw_key({0.05, 0.05, 1}, {0.05, 0.05, 1}, side);
    plan.twist_cocked = side * animator.nuisance(8, 14) * kDeg;
    plan.lean_cocked = animator.nuisance(3, 6) * kDeg;
    plan.lean_follow = 2 * kDeg;
    plan.root_cocked = -20;
  }
  plan.twist_follow = -0.7 * plan.twist_cocked;
  return plan;
}

int throw_ball(Animator& animator, const Clause& clause, const std::string& label) {
  if (clause.side == Side::kBoth) throw std::invalid_argument("animate: a throw is one-handed");
  if (clause.manner != Manner::kNone && clause.manner != Manner::kOverarm &&
      clause.manner != Manner::kUnderarm)
    throw std::invalid_argument("animate: no throw " + std::string(manner_name(clause.manner)));
  const ThrowPlan plan = throw_plan(animator, clause);
  play(animator, plan.duration(), label,
       [&](Pose& pose, double t) { plan.shape(animator.builder(), pose, t); });
  return 0;
}

// ---- punch and clap ----

// The elbow's pole of an arm bent in front of the body: down and a little out, world.
Vec3 elbow_down(const TrunkFrames& trunk, double side) {
  return trunk.chest * Vec3(0.6 * side, -1, -0.2);
}

// Punches from a guard (both fists up by the chin), each arm straight out ahead at shoulder
// height and back; both sides alternate, the lead drawn.
struct PunchPlan {
  std::array<bool, 2> arms = {false, true};
  int lead = 1, count = 1;
  double up = 0.4, down = 0.4, interval = 0.6, extend = 0.15, impact = 0.04, retract = 0.2;
  double twist = 0;                               // rad, the chest turning away from a punching arm
  Vec3 guard = Vec3::Zero(), hit = Vec3::Zero();  // wrist from the shoulder, chest frame, left arm

  double first() const { return up + 0.1; }
  double duration() const {
    return first() + (count - 1) * interval + extend + impact + retract + 0.15 + down;
  }
  int puncher(int k) const { return arms[0] && arms[1] ? (lead + k) % 2 : (arms[0] ? 0 : 1); }
  // How far the arm of `side` is out, 0 (guard) -> 1 (hit), at `t`.
  double extension(int side, double t) const {
    double out = 0;
    for (int k = 0; k < count; ++k) {
      if (puncher(k) != side) continue;
      const double start = first() + k * interval;
      out += hold(t, start, start + extend, start + extend + impact,
                  start + extend + impact + retract);
    }
    return out;
  }

  void shape(const SkeletonBuilder& builder, Pose& pose, double t) const {
    const double u = hold(t, 0, up, duration() - down, duration());
    for (int s = 0; s < 2; ++s)
      pose.chest_twist -= kSideSign[static_cast<std::size_t>(s)] * twist * extension(s, t);
    const TrunkFrames trunk = builder.trunk(pose);
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      const Vec3 local = guard + (hit - guard) * extension(s, t);
      const Vec3 wrist = builder.shoulder(trunk, s) +
                         trunk.chest * Vec3(kSideSign[i] * local.x(), local.y(), local.z());
      pose.arms[i] =
          toward(builder, pose, s, pose.arms[i], wrist, elbow_down(trunk, kSideSign[i]), u);
    }
  }
};

int punch(Animator& animator, const Clause& clause, const std::string& label) {
  PunchPlan plan;
  plan.arms = arms_of(clause.side);
  plan.lead = animator.nuisance_choice(2);
  plan.count = clause.count > 0 ? clause.count : uniform_int(animator.rng(), 2, 5);
  plan.up = animator.nuisance(0.35, 0.45);
  plan.down = animator.nuisance(0.35, 0.45);
  plan.interval = animator.nuisance(0.5, 0.7);
  plan.extend = animator.nuisance(0.12, 0.18);
  plan.twist = animator.nuisance(6, 12) * kDeg;
  const BodyShape& body = animator.builder().body();
  const double arm = animator.builder().arm_length();
  plan.guard = Vec3(-animator.nuisance(0.3, 0.4) * body.shoulder_half_width,
                    animator.nuisance(0.04, 0.1) * arm, animator.nuisance(0.4, 0.46) * arm);
  plan.hit = Vec3(-0.12, animator.nuisance(-0.04, 0.02), 1).normalized() * (0.995 * arm);
  play(animator, plan.duration(), label,
       [&](Pose& pose, double t) { plan.shape(animator.builder(), pose, t); });
  return plan.count;
}

// Both hands up in front of the chest, clapping 2-3 times a second (the wrists 0.45-0.55 m
// apart, 60 mm at a clap), and down.
int clap(Animator& animator, const Clause& clause, const std::string& label) {
  const int count = clause.count > 0 ? clause.count : uniform_int(animator.rng(), 2, 5);
  const double up = animator.nuisance(0.35, 0.45);
  const double down = animator.nuisance(0.35, 0.45);
  const double rate = animator.nuisance(2, 3);  // claps a second
  const double open = animator.nuisance(450, 550);
  const double closed = 60;
  const BodyShape& body = animator.builder().body();
  const double arm = animator.builder().arm_length();
  const Vec3 centre(0, body.shoulder_height - animator.nuisance(0.3, 0.4) * arm,
                    animator.nuisance(0.45, 0.55) * arm);  // from BT, chest frame
  const double clapping = count / rate;
  const double duration = up + clapping + down;
  const SkeletonBuilder& builder = animator.builder();
  play(animator, duration, label, [&](Pose& pose, double t) {
    const double u = hold(t, 0, up, up + clapping, duration);
    const double tau = std::clamp(t - up, 0.0, clapping);
    const double gap = closed + (open - closed) * 0.5 * (1 + std::cos(2 * kPi * rate * tau));
    const TrunkFrames trunk = builder.trunk(pose);
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      const Vec3 wrist = trunk.bt + trunk.chest * (centre + Vec3(kSideSign[i] * 0.5 * gap, 0, 0));
      pose.arms[i] =
          toward(builder, pose, s, pose.arms[i], wrist, elbow_down(trunk, kSideSign[i]), u);
    }
  });
  return count;
}

// ---- the head ----

// The head pitching forward 18-26 deg and back up in 0.5-0.65 s, then upright for 0.15-0.3 s
// before the next: a deliberate nod, 1.05-1.55 a second. Each nod takes six frames at least at
// the corpus's 12.5 Hz, and the head rests upright between nods (without the rest the decoder
// did not bring it back up and counted nods came out as fewer); it is more than 15 deg down for
// 0.3 s at most, under the checker's 0.4 s of looking down.
int nod(Animator& animator, const Clause& clause, const std::string& label) {
  const int count = clause.count > 0 ? clause.count : uniform_int(animator.rng(), 2, 4);
  const double nod_s = animator.nuisance(0.5, 0.65);
  const double rest_s = animator.nuisance(0.15, 0.3);
  const double depth = animator.nuisance(18, 26) * kDeg;
  const double period = nod_s + rest_s;
  play(animator, count * nod_s + (count - 1) * rest_s, label, [&](Pose& pose, double t) {
    const double phase = std::fmod(t, period) / nod_s;  // past 1: resting upright
    if (phase < 1) pose.neck_bend += depth * 0.5 * (1 - std::cos(2 * kPi * phase));
  });
  return count;
}

// Looking up or down (the head back 25-35 deg or forward 30-40 deg), or left or right (the
// shoulders and head turned 25-35 deg over the hips), held and back.
int look(Animator& animator, const Clause& clause, const std::string& label) {
  const Direction direction =
      clause.direction == Direction::kNone ? Direction::kLeft : clause.direction;
  const Gesture gesture{animator.nuisance(0.4, 0.6), animator.nuisance(0.8, 1.5),
                        animator.nuisance(0.4, 0.6)};
  double neck = 0, twist = 0;
  switch (direction) {
    case Direction::kUp: neck = -animator.nuisance(25, 35) * kDeg; break;
    case Direction::kDown: neck = animator.nuisance(30, 40) * kDeg; break;
    case Direction::kLeft: twist = animator.nuisance(25, 35) * kDeg; break;
    case Direction::kRight: twist = -animator.nuisance(25, 35) * kDeg; break;
    default:
      throw std::invalid_argument("animate: no look " + std::string(direction_name(direction)));
  }
  play(animator, gesture.duration(), label, [&](Pose& pose, double t) {
    const double u = gesture.at(t);
    pose.neck_bend += neck * u;
    pose.chest_twist += twist * u;
  });
  return 0;
}

}  // namespace

int perform_arm_action(Animator& animator, const Clause& clause, const std::string& label) {
  switch (clause.action) {
    case Action::kPoint: return point(animator, clause, label);
    case Action::kReach: return reach(animator, clause, label);
    case Action::kWipe: return wipe(animator, clause, label);
    case Action::kThrow: return throw_ball(animator, clause, label);
    case Action::kPunch: return punch(animator, clause, label);
    case Action::kClap: return clap(animator, clause, label);
    case Action::kStretch: return stretch(animator, clause, label);
    case Action::kNod: return nod(animator, clause, label);
    case Action::kLook: return look(animator, clause, label);
    default:
      throw std::invalid_argument("animate: " + std::string(action_name(clause.action)) +
                                  " is not an arm or head action");
  }
}

}  // namespace jl2p::animation
