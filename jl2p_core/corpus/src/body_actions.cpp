#include "body_actions.hpp"

#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "jl2p/data/clause_defaults.hpp"

namespace jl2p::animation {
namespace {

// 0 at the ends, 1 in the middle, with zero slope at both ends.
double swell(double u) {
  const double b = bump(u);
  return b * b;
}

// A value eased from key to key, (time s, value) in time order; held before the first key and
// after the last.
using Keys = std::vector<std::pair<double, double>>;
double keyed(const Keys& keys, double t) {
  if (t <= keys.front().first) return keys.front().second;
  for (std::size_t k = 1; k < keys.size(); ++k) {
    if (t < keys[k].first) {
      const auto& [t0, v0] = keys[k - 1];
      const auto& [t1, v1] = keys[k];
      return v0 + (v1 - v0) * ease((t - t0) / (t1 - t0));
    }
  }
  return keys.back().second;
}

// ---- stooping and reaching with the hands ----

// How far the trunk goes down to reach: the root lowered (a share of the standing root height)
// and moved back (mm), the trunk leaning at the waist and the chest bending further, the head
// bowed (rad), the knees turned out (a share of a sideways knee pole).
struct Stoop {
  double drop = 0, back = 0, lean = 0, chest = 0, neck = 0, knees_out = 0;
};

Stoop between(const Stoop& a, const Stoop& b, double s) {
  const auto mix = [s](double x, double y) { return x + (y - x) * s; };
  return {mix(a.drop, b.drop),   mix(a.back, b.back), mix(a.lean, b.lean),
          mix(a.chest, b.chest), mix(a.neck, b.neck), mix(a.knees_out, b.knees_out)};
}

// A standing `pose` stooped by `weight` (0 upright, 1 fully); the feet stay.
void stoop_pose(Pose& pose, const Stoop& stoop, double weight, double standing_root) {
  pose.root.y() -= stoop.drop * standing_root * weight;
  pose.root -= forward_of(pose.heading) * (stoop.back * weight);
  pose.lean += stoop.lean * weight;
  pose.chest_bend += stoop.chest * weight;
  pose.neck_bend += stoop.neck * weight;
  for (int s = 0; s < 2; ++s) {
    const auto i = static_cast<std::size_t>(s);
    pose.knee_pole[i] = forward_of(pose.feet[i].yaw) +
                        left_of(pose.heading) * (kSideSign[i] * stoop.knees_out * weight);
  }
}

// Where the used hands' wrists go (world, mm).
struct Grip {
  std::array<bool, 2> used = {false, false};
  std::array<Vec3, 2> at = {Vec3::Zero(), Vec3::Zero()};
};

// The wrists of `hands` `half_width` mm to either side of `centre`, for a body facing `heading`.
Grip grip_at(const std::array<bool, 2>& hands, const Vec3& centre, double half_width,
             double heading) {
  Grip grip;
  grip.used = hands;
  for (std::size_t i = 0; i < 2; ++i)
    grip.at[i] = centre + left_of(heading) * (kSideSign[i] * half_width);
  return grip;
}

// The least stoop from `least` towards `most` (in 20 steps) at which every used wrist of
// `grip` is within 0.95 of the arm's length of its shoulder; `most` if none is.
Stoop fitted_stoop(const Animator& animator, const Grip& grip, const Stoop& least,
                   const Stoop& most) {
  const SkeletonBuilder& builder = animator.builder();
  const double reach = 0.95 * builder.arm_length();
  for (int k = 0; k <= 20; ++k) {
    const Stoop stoop = between(least, most, k / 20.0);
    Pose pose = animator.standing_pose(animator.position(), animator.heading());
    stoop_pose(pose, stoop, 1.0, animator.standing_root_height());
    const TrunkFrames trunk = builder.trunk(pose);
    bool reached = true;
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      if (grip.used[i] && (grip.at[i] - builder.shoulder(trunk, s)).norm() > reach) reached = false;
    }
    if (reached) return stoop;
  }
  return most;
}

// What the hands do from `time` on: rest, or hold the used wrists at `grip` with the elbows
// bent towards `elbow` (outward, up, forward in the body's frame).
struct HandKey {
  double time = 0;
  std::optional<Grip> grip;
  Vec3 elbow = Vec3(0.5, 0, -1);
};

ArmPose blended(const ArmPose& a, const ArmPose& b, double w) {
  ArmPose arm;
  arm.upper = ((1 - w) * a.upper + w * b.upper).normalized();
  arm.fore = ((1 - w) * a.fore + w * b.fore).normalized();
  return arm;
}

// The arm of `side` at `t` s between `keys` (time order, the first at 0), `pose.arms` being
// its rest: from grip to grip the wrist moves straight (what it holds goes along), to or from
// rest the arm's directions blend.
ArmPose keyed_arm(const SkeletonBuilder& builder, const Pose& pose, int side,
                  const std::vector<HandKey>& keys, double t) {
  const auto i = static_cast<std::size_t>(side);
  const auto gripping = [i](const HandKey& key) { return key.grip && key.grip->used[i]; };
  const auto pole = [&pose, side](const Vec3& elbow) -> Vec3 {
    return left_of(pose.heading) * (kSideSign[static_cast<std::size_t>(side)] * elbow.x()) +
           Vec3(0, elbow.y(), 0) + forward_of(pose.heading) * elbow.z();
  };
  const auto arm_at = [&](const HandKey& key) -> ArmPose {
    return gripping(key) ? builder.arm_reaching(pose, side, key.grip->at[i], pole(key.elbow))
                         : pose.arms[i];
  };
  std::size_t k = 1;
  while (k < keys.size() && t >= keys[k].time) ++k;
  if (k == keys.size()) return arm_at(keys.back());
  const HandKey& from = keys[k - 1];
  const HandKey& to = keys[k];
  const double u = ease((t - from.time) / (to.time - from.time));
  if (!gripping(from) || !gripping(to)) return blended(arm_at(from), arm_at(to), u);
  const Vec3 wrist = from.grip->at[i] + (to.grip->at[i] - from.grip->at[i]) * u;
  return builder.arm_reaching(pose, side, wrist, pole(from.elbow + (to.elbow - from.elbow) * u));
}

// Plays a reach: the body stooped by `stoop` times the `stooped` weight, the hands following
// `hands`; an arm at rest hangs beside the body (an arm's pitch is relative to the chest: it
// pitches forward against 60% of the trunk's bend).
void play_reach(Animator& animator, double duration, const std::string& label, const Stoop& stoop,
                const Keys& stooped, const std::vector<HandKey>& hands) {
  const SkeletonBuilder& builder = animator.builder();
  const double standing_root = animator.standing_root_height();
  play(animator, duration, label, [&](Pose& pose, double t) {
    const double weight = keyed(stooped, t);
    stoop_pose(pose, stoop, weight, standing_root);
    for (int s = 0; s < 2; ++s) {
      pose.arms[static_cast<std::size_t>(s)] =
          arm_from_angles(2 * kDeg + 0.6 * (stoop.lean + stoop.chest) * weight, 7 * kDeg, 12 * kDeg,
                          kSideSign[static_cast<std::size_t>(s)]);
    }
    for (int s = 0; s < 2; ++s)
      pose.arms[static_cast<std::size_t>(s)] = keyed_arm(builder, pose, s, hands, t);
  });
}

// Where a reach for an object goes: a spot (world, mm) on the floor in front of the feet or on
// a table ahead, and the stoops between which the one that reaches it is fitted.
struct ReachPlan {
  Vec3 spot;
  Stoop least, most;
};

ReachPlan reach_for(Animator& animator, Manner from) {
  const double h = animator.builder().body().height;
  const Vec3 ahead = forward_of(animator.heading());
  ReachPlan plan;
  if (from == Manner::kTable) {
    // A table 0.42-0.48 of the body's height, its edge a step ahead: lean over it, knees soft.
    const double distance = animator.nuisance(0.25, 0.29) * h;
    plan.spot =
        animator.position() + ahead * distance + Vec3(0, animator.nuisance(0.42, 0.48) * h, 0);
    plan.least = {.drop = 0.02,
                  .back = animator.nuisance(40, 60),
                  .lean = animator.nuisance(25, 32) * kDeg,
                  .chest = 8 * kDeg,
                  .neck = 10 * kDeg};
    plan.most = {
        .drop = 0.06, .back = 70, .lean = 50 * kDeg, .chest = 14 * kDeg, .neck = 15 * kDeg};
  } else {
    // On the floor in front of the toes: squat and lean, knees out.
    const double distance = animator.nuisance(0.15, 0.19) * h;
    plan.spot =
        animator.position() + ahead * distance + Vec3(0, animator.nuisance(0.09, 0.11) * h, 0);
    plan.least = {.drop = animator.nuisance(0.38, 0.44),
                  .back = 100,
                  .lean = animator.nuisance(42, 50) * kDeg,
                  .chest = 20 * kDeg,
                  .neck = 15 * kDeg,
                  .knees_out = 0.3};
    plan.most = {.drop = 0.52,
                 .back = 110,
                 .lean = 55 * kDeg,
                 .chest = 30 * kDeg,
                 .neck = 20 * kDeg,
                 .knees_out = 0.4};
  }
  return plan;
}

// Where the elbows bend (outward, up, forward in the body's frame): reaching down, out and
// back; holding something in front, down and out.
const Vec3 kReachingElbow(0.5, 0, -1);
const Vec3 kCarryingElbow(0.5, -1, -0.3);

// Picking up from the floor or a table with one hand or both (unstated): stoop and reach,
// grasp, straighten with the hand(s) at the waist in front, then back to rest (2.5-3.5 s).
void pick_up(Animator& animator, Manner from, const std::string& label) {
  const double h = animator.builder().body().height;
  const int hands_choice = animator.nuisance_choice(3);  // the right hand, the left, both
  const std::array<bool, 2> hands = {hands_choice != 0, hands_choice != 1};
  const ReachPlan reach = reach_for(animator, from);
  const double heading = animator.heading();
  const Grip grasp = grip_at(hands, reach.spot, 0.06 * h, heading);
  const Stoop stoop = fitted_stoop(animator, grasp, reach.least, reach.most);
  const Vec3 waist = animator.position() + forward_of(heading) * (0.2 * h) +
                     Vec3(0, animator.nuisance(0.58, 0.64) * h, 0);
  const Grip carry = grip_at(hands, waist, 0.07 * h, heading);
  const double reached = animator.nuisance(0.9, 1.1);
  const double grasped = reached + animator.nuisance(0.25, 0.35);
  const double straight = grasped + animator.nuisance(0.9, 1.1);
  const double carried = straight + animator.nuisance(0.2, 0.4);
  const double duration = carried + animator.nuisance(0.4, 0.6);
  const Keys stooped = {{0, 0}, {reached, 1}, {grasped, 1}, {straight, 0}};
  const std::vector<HandKey> keys = {
      {0, {}, kReachingElbow},          {reached, grasp, kReachingElbow},
      {grasped, grasp, kReachingElbow}, {straight, carry, kCarryingElbow},
      {carried, carry, kCarryingElbow}, {duration, {}, kCarryingElbow}};
  play_reach(animator, duration, label, stoop, stooped, keys);
}

// Lifting with both hands (0.25-0.35 m apart) from the floor or a table: stoop and grasp,
// lift to chest height in front (0.76-0.84 of the body's height) as the body straightens,
// hold, lower it back where it was, release, straighten.
void lift(Animator& animator, Manner from, const std::string& label) {
  const double h = animator.builder().body().height;
  const double heading = animator.heading();
  const double half_width = animator.nuisance(125, 175);
  const ReachPlan reach = reach_for(animator, from);
  const Grip grasp = grip_at({true, true}, reach.spot, half_width, heading);
  const Stoop stoop = fitted_stoop(animator, grasp, reach.least, reach.most);
  const Vec3 chest = animator.position() + forward_of(heading) * (0.22 * h) +
                     Vec3(0, animator.nuisance(0.76, 0.84) * h, 0);
  const Grip up = grip_at({true, true}, chest, half_width, heading);
  std::vector<double> at = {0, animator.nuisance(0.9, 1.1)};  // reached
  for (const double step : {0.3, animator.nuisance(0.8, 1.0), animator.nuisance(0.5, 1.0),
                            animator.nuisance(0.8, 1.0), 0.2, animator.nuisance(0.9, 1.1)})
    at.push_back(at.back() + step);  // grasped, lifted, held, lowered, released, straight
  const Keys stooped = {{at[0], 0}, {at[1], 1}, {at[2], 1}, {at[3], 0},
                        {at[4], 0}, {at[5], 1}, {at[6], 1}, {at[7], 0}};
  const std::vector<HandKey> keys = {{at[0], {}, kReachingElbow},    {at[1], grasp, kReachingElbow},
                                     {at[2], grasp, kReachingElbow}, {at[3], up, kCarryingElbow},
                                     {at[4], up, kCarryingElbow},    {at[5], grasp, kReachingElbow},
                                     {at[6], grasp, kReachingElbow}, {at[7], {}, kReachingElbow}};
  play_reach(animator, at[7], label, stoop, stooped, keys);
}

// ---- bending, sitting, standing up ----

// Bending forward at the waist, knees straight, arms hanging towards the shins (15 deg back
// from vertical): down and up 0.8-1.2 s each, bent for the stated time (measured from the
// middle of going down to the middle of coming up), else 0.5-1.5 s.
void bend(Animator& animator, const Clause& clause, const std::string& label) {
  const double down = animator.nuisance(0.8, 1.2);
  const double held = held_time(clause, down, animator.nuisance(0.5, 1.5));
  const double duration = 2 * down + held;
  Stoop stoop;
  stoop.lean = animator.nuisance(68, 78) * kDeg;
  stoop.chest = animator.nuisance(10, 18) * kDeg;
  stoop.neck = animator.nuisance(10, 20) * kDeg;
  stoop.back = animator.nuisance(60, 90);     // the hips go back over the heels
  stoop.drop = animator.nuisance(0.0, 0.02);  // knees all but straight
  const double standing_root = animator.standing_root_height();
  play(animator, duration, label, [&](Pose& pose, double t) {
    const double d = hold(t, 0, down, down + held, duration);
    stoop_pose(pose, stoop, d, standing_root);
    for (int s = 0; s < 2; ++s) {
      pose.arms[static_cast<std::size_t>(s)] =
          arm_from_angles(2 * kDeg + (stoop.lean + stoop.chest - 15 * kDeg) * d, 7 * kDeg,
                          12 * kDeg, kSideSign[static_cast<std::size_t>(s)]);
    }
  });
}

Seat drawn_seat(Animator& animator) {
  Seat seat;
  seat.shin_tilt = animator.nuisance(0, 10) * kDeg;
  seat.thigh_slope = animator.nuisance(-3, 5) * kDeg;
  seat.lean = animator.nuisance(0, 6) * kDeg;
  return seat;
}

// From `from` to `to` (rest poses with the same feet) at progress `u` (0..1, eased by the
// caller): the root along the straight line, the lean and the arms blended.
Pose between_rests(const Pose& from, const Pose& to, double u) {
  Pose pose = from;
  pose.root = from.root + (to.root - from.root) * u;
  pose.lean = from.lean + (to.lean - from.lean) * u;
  for (std::size_t i = 0; i < 2; ++i) pose.arms[i] = blended(from.arms[i], to.arms[i], u);
  return pose;
}

// Sitting down on a seat behind: the root goes back and down onto it in 1.0-1.4 s, the trunk
// leaning forward 25 deg on the way, the feet staying; seated for the stated time (measured
// from the middle of going down), else 1-2 s. The animator is then seated.
void sit(Animator& animator, const Clause& clause, const std::string& label) {
  if (animator.posture() == Posture::kSeated)
    throw std::invalid_argument("animate: a sit while seated");
  const Seat seat = drawn_seat(animator);
  double down = animator.nuisance(1.0, 1.4);
  if (clause.duration_s > 0) down = std::min(down, std::max(0.6, 2 * (clause.duration_s - 0.2)));
  // The root is below half its drop from down / 2 to the clause's last frame.
  const double seated = clause.duration_s > 0
                            ? std::max(0.2, clause.duration_s - down / 2 - 0.5 * animator.dt())
                            : animator.nuisance(1.0, 2.0);
  const Pose standing = animator.standing_pose(animator.position(), animator.heading());
  const Pose on_seat = animator.seated_pose(animator.position(), animator.heading(), seat);
  const double lean = animator.nuisance(22, 28) * kDeg;
  play(animator, down + seated, label, [&](Pose& pose, double t) {
    pose = between_rests(standing, on_seat, ease(t / down));
    pose.lean += lean * swell(t / down);
  });
  animator.sit_on(seat);
}

// From lying face down onto one knee: the hips pushed back and up over the knees in 0.9-1.2 s
// (lying_pose), then the trunk up, the hands off the floor and the front foot stepped forward
// in 0.7-1.0 s (to kneeling_pose). The animator is then kneeling.
void get_onto_a_knee(Animator& animator, const std::string& label) {
  const Vec3 position = animator.position();
  const double heading = animator.heading();
  const int knee_down = animator.knee_down();
  const double push = animator.nuisance(0.9, 1.2);
  const double rise = animator.nuisance(0.7, 1.0);
  const Pose all_fours = animator.lying_pose(position, heading, knee_down, 1.0);
  const Pose kneeling = animator.kneeling_pose(position, heading, knee_down, 1.0);
  const auto front = static_cast<std::size_t>(1 - knee_down);
  const double step_height = 0.45 * animator.builder().body().shin;  // the toes clear the floor
  play(animator, push + rise, label, [&](Pose& pose, double t) {
    if (t <= push) {
      pose = animator.lying_pose(position, heading, knee_down, ease(t / push));
      return;
    }
    const double u = ease((t - push) / rise);
    pose = kneeling;
    pose.root = all_fours.root + (kneeling.root - all_fours.root) * u;
    pose.pelvis_tilt = all_fours.pelvis_tilt * (1 - u);
    pose.lean = kneeling.lean * u;
    pose.neck_bend = all_fours.neck_bend * (1 - u);
    for (std::size_t i = 0; i < 2; ++i)
      pose.arms[i] = blend(all_fours.arms[i], kneeling.arms[i], u);
    FootPose& foot = pose.feet[front];
    foot.ankle = stepped(all_fours.feet[front].ankle, kneeling.feet[front].ankle, u, step_height);
    foot.pitch = all_fours.feet[front].pitch * (1 - stepped_share(u));
    pose.knee_pole[front] = all_fours.knee_pole[front] * (1 - u) + kneeling.knee_pole[front] * u;
  });
  animator.kneel_on(knee_down);
}

// Standing up from the seat: lean forward 30 deg, then rise onto the feet in 1.0-1.4 s. From
// the knees: the kneel reversed in 1.1-1.5 s, the trunk leaning 15-20 deg more on the way up.
// From the floor: onto a knee (get_onto_a_knee), then as from the knees. The animator is then
// standing.
void stand_up(Animator& animator, const std::string& label) {
  if (animator.posture() == Posture::kStanding)
    throw std::invalid_argument("animate: a stand up while standing");
  if (animator.posture() == Posture::kLying) get_onto_a_knee(animator, label);
  const Vec3 position = animator.position();
  const double heading = animator.heading();
  if (animator.posture() == Posture::kKneeling) {
    const double rise = animator.nuisance(1.1, 1.5);
    const double lean = animator.nuisance(15, 20) * kDeg;
    const int knee_down = animator.knee_down();
    play(animator, rise, label, [&](Pose& pose, double t) {
      const double u = t / rise;
      pose = animator.kneeling_pose(position, heading, knee_down, 1 - ease((u - 0.1) / 0.9));
      pose.lean += lean * swell(u);
    });
    animator.stand();
    return;
  }
  const double rise = animator.nuisance(1.0, 1.4);
  const double lean = animator.nuisance(27, 33) * kDeg;
  const Pose on_seat = animator.rest_pose(position, heading);
  const Pose standing = animator.standing_pose(position, heading);
  play(animator, rise, label, [&](Pose& pose, double t) {
    const double u = t / rise;
    pose = between_rests(on_seat, standing, ease((u - 0.15) / 0.85));  // the lean leads
    pose.lean += lean * swell(u);
  });
  animator.stand();
}

}  // namespace

int perform_trunk_action(Animator& animator, const Clause& clause, const std::string& label) {
  const Clause full = completed_clause(clause);
  switch (clause.action) {
    case Action::kPickUp: pick_up(animator, full.manner, label); break;
    case Action::kLift: lift(animator, full.manner, label); break;
    case Action::kBend: bend(animator, clause, label); break;
    case Action::kSit: sit(animator, clause, label); break;
    case Action::kStandUp: stand_up(animator, label); break;
    default:
      throw std::invalid_argument("animate: " + std::string(action_name(clause.action)) +
                                  " is not a trunk action");
  }
  return 0;
}

void start_low(Animator& animator, Posture posture) {
  if (posture == Posture::kKneeling) {
    animator.kneel_on(animator.nuisance_choice(2));
    return;  // the feet stay where they are, the root over them
  }
  if (posture == Posture::kLying) {
    animator.lie_down(animator.nuisance_choice(2));
  } else {
    animator.sit_on(drawn_seat(animator));
  }
  // The root where the body is (the motion starts with the root at the origin): the feet ahead
  // of a seat, behind a body lying face down.
  Vec3 feet_to_root =
      animator.rest_pose(animator.position(), animator.heading()).root - animator.position();
  feet_to_root.y() = 0;
  animator.finish_at(animator.position() - feet_to_root, animator.heading());
}

}  // namespace jl2p::animation
