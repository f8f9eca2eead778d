// The procedural animation's toolkit, shared by the files that animate actions (procedural.cpp:
// locomotion, jumps and the whole-body actions; arm_actions.cpp; body_actions.cpp): easing
// curves, the pose (joint angles and unit directions around a standing body), the skeleton
// builder that turns a pose into the 21 KIT joints with rigid bones (and solves two-bone limbs
// for a target), and the animator, a timeline of poses at the frame rate that rests standing,
// or seated after a sit. Internal to jl2p_corpus.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "jl2p/corpus/procedural.hpp"
#include "jl2p/data/clause_defaults.hpp"

namespace jl2p::animation {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

inline double uniform(std::mt19937_64& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}
inline int uniform_int(std::mt19937_64& rng, int low, int high) {
  return std::uniform_int_distribution<int>(low, high)(rng);
}
inline bool coin(std::mt19937_64& rng) {
  return std::bernoulli_distribution(0.5)(rng);
}

inline Mat3 rot_x(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
}
inline Mat3 rot_y(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix();
}
inline Mat3 rot_z(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}

// 0 -> 0, 1 -> 1 with zero velocity and acceleration at both ends (minimum jerk).
inline double ease(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10 + u * (-15 + 6 * u));
}
// 0 at the ends, 1 in the middle, smooth.
inline double bump(double u) {
  return u <= 0 || u >= 1 ? 0.0 : std::sin(kPi * u);
}
// Ramps 0 -> 1 over [a, b], holds 1, ramps back over [c, d].
inline double hold(double t, double a, double b, double c, double d) {
  if (t <= a || t >= d) return 0;
  if (t < b) return ease((t - a) / (b - a));
  if (t <= c) return 1;
  return 1 - ease((t - c) / (d - c));
}

// A foot's ankle stepped from `from` to `to` by the share `u` (0..1, eased by the caller):
// lifted up to `height` mm (bump), moving along only in the middle half of the lift
// (stepped_share), so that it leaves the floor and lands without sliding.
inline double stepped_share(double u) {
  return ease((u - 0.25) / 0.5);
}
inline Vec3 stepped(const Vec3& from, const Vec3& to, double u, double height) {
  return from + (to - from) * stepped_share(u) + Vec3(0, height * bump(u), 0);
}

// Heading (rad from +Z towards +X) of a horizontal direction.
inline Vec3 forward_of(double heading) {
  return {std::sin(heading), 0, std::cos(heading)};
}
// The body's left when facing `heading` (+X when facing +Z).
inline Vec3 left_of(double heading) {
  return {std::cos(heading), 0, -std::sin(heading)};
}

// ---- the pose and the skeleton builder ----

struct ArmPose {
  Vec3 upper = Vec3(0, -1, 0);  // unit directions in the chest frame (x left, y up, z forward)
  Vec3 fore = Vec3(0, -1, 0);
};

// Sagittal/frontal arm: pitch forward, abduction outward, elbow flexion forward; side +1 left.
inline ArmPose arm_from_angles(double pitch, double abduction, double flexion, double side) {
  ArmPose arm;
  arm.upper = rot_x(-pitch) * rot_z(side * abduction) * Vec3(0, -1, 0);
  arm.fore = rot_x(-pitch - flexion) * rot_z(side * abduction) * Vec3(0, -1, 0);
  return arm;
}

// `a` turned towards `b` by the share `u` of the angle between them (unit vectors).
inline Vec3 slerp(const Vec3& a, const Vec3& b, double u) {
  const double angle = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  if (angle < 1e-9) return b;
  Vec3 axis = a.cross(b);
  if (axis.norm() < 1e-9)
    axis = a.cross(Vec3::UnitX()).norm() > 1e-6 ? a.cross(Vec3::UnitX()) : a.cross(Vec3::UnitZ());
  return Eigen::AngleAxisd(angle * u, axis.normalized()) * a;
}

// Both segments of an arm turned from `from` towards `to` (slerp).
inline ArmPose blend(const ArmPose& from, const ArmPose& to, double u) {
  ArmPose arm;
  arm.upper = slerp(from.upper.normalized(), to.upper.normalized(), u);
  arm.fore = slerp(from.fore.normalized(), to.fore.normalized(), u);
  return arm;
}

struct FootPose {
  Vec3 ankle;        // world, mm
  double yaw = 0;    // toe heading
  double pitch = 0;  // rad, + = toes up
};

struct Pose {
  Vec3 root = Vec3::Zero();
  double heading = 0;
  double pelvis_roll = 0;        // rad, + = left hip up
  double pelvis_tilt = 0;        // rad, + = the pelvis, and the trunk on it, pitched forward
  double lean = 0;               // forward bend at BP (rad)
  double chest_bend = 0;         // further bend at BT (rad)
  double chest_twist = 0;        // the chest turned about the spine at BT (rad, + = left)
  double neck_bend = 0;          // at BLN (rad)
  std::array<FootPose, 2> feet;  // 0 left, 1 right
  std::array<ArmPose, 2> arms;
  std::array<Vec3, 2> knee_pole = {Vec3::Zero(), Vec3::Zero()};  // zero: the foot's forward
};

constexpr std::array<int, 2> kHip = {kit::kLH, kit::kRH};
constexpr std::array<int, 2> kKnee = {kit::kLK, kit::kRK};
constexpr std::array<int, 2> kAnkle = {kit::kLA, kit::kRA};
constexpr std::array<int, 2> kBall = {kit::kLMrot, kit::kRMrot};
constexpr std::array<int, 2> kToe = {kit::kLF, kit::kRF};
constexpr std::array<int, 2> kShoulder = {kit::kLS, kit::kRS};
constexpr std::array<int, 2> kElbow = {kit::kLE, kit::kRE};
constexpr std::array<int, 2> kWrist = {kit::kLW, kit::kRW};
constexpr std::array<double, 2> kSideSign = {1.0, -1.0};  // left on +X

// MMM foot offsets (1 m body, ankle frame: x left, y up, z forward).
inline Vec3 ball_offset(double side) {
  return {-0.6 * side, -18.7, 23.8};
}
inline Vec3 toe_offset(double side) {
  return {-8.8 * side, -14.4, 53.7};
}

// The trunk's frames and joints of a pose (world, mm).
struct TrunkFrames {
  Mat3 pelvis, spine, chest;  // rotations: the pelvis, above BP, above BT
  Vec3 bp, bt, bln;
};

// A two-bone chain solved for its end: the end as near `target` as the bones reach, the middle
// joint bent towards `pole` (towards `fallback` when the pole lies along the chain).
struct Limb {
  Vec3 middle, end;
};
inline Limb two_bone(const Vec3& base, const Vec3& target, double first, double second,
                     const Vec3& pole, const Vec3& fallback) {
  const Vec3 to_target = target - base;
  const double reach =
      std::clamp(to_target.norm(), std::abs(first - second) + 1.0, first + second - 1e-6);
  const Vec3 along = to_target.norm() > 1e-9 ? Vec3(to_target.normalized()) : Vec3(0, -1, 0);
  Vec3 bend = pole - pole.dot(along) * along;
  if (bend.norm() < 1e-9) bend = fallback - fallback.dot(along) * along;
  bend.normalize();
  const double cos_base = std::clamp(
      (first * first + reach * reach - second * second) / (2 * first * reach), -1.0, 1.0);
  Limb limb;
  limb.end = base + along * reach;
  limb.middle = base + first * (cos_base * along + std::sqrt(1 - cos_base * cos_base) * bend);
  return limb;
}

class SkeletonBuilder {
 public:
  explicit SkeletonBuilder(const BodyShape& body) : body_(body) {}

  // Lowest height of a foot's joints (ankle, ball, toe) for this foot pose, mm.
  double foot_lowest(const FootPose& foot, int side) const {
    const Mat3 r = rot_y(foot.yaw) * rot_x(-foot.pitch);
    const Vec3 ball = foot.ankle + r * (ball_offset(kSideSign[static_cast<std::size_t>(side)]) *
                                        body_.foot_scale);
    const Vec3 toe =
        ball + r * (toe_offset(kSideSign[static_cast<std::size_t>(side)]) * body_.foot_scale);
    return std::min({foot.ankle.y(), ball.y(), toe.y()});
  }

  double leg_length() const { return body_.thigh + body_.shin; }
  double arm_length() const { return body_.upper_arm + body_.forearm; }
  Vec3 hip(const Pose& pose, int side) const {
    return pose.root +
           rot_y(pose.heading) * rot_z(-pose.pelvis_roll) *
               Vec3(kSideSign[static_cast<std::size_t>(side)] * body_.hip_half_width, 0, 0);
  }

  TrunkFrames trunk(const Pose& pose) const {
    TrunkFrames t;
    // Untilted, exactly the product of before the tilt existed.
    t.pelvis = pose.pelvis_tilt != 0
                   ? Mat3(rot_y(pose.heading) * rot_z(-pose.pelvis_roll) * rot_x(pose.pelvis_tilt))
                   : Mat3(rot_y(pose.heading) * rot_z(-pose.pelvis_roll));
    t.spine = t.pelvis * rot_x(pose.lean);
    // Untwisted, exactly the product of before the twist existed (no -0 turned +0).
    t.chest = pose.chest_twist != 0
                  ? Mat3(t.spine * rot_y(pose.chest_twist) * rot_x(pose.chest_bend))
                  : Mat3(t.spine * rot_x(pose.chest_bend));
    t.bp = pose.root + t.pelvis * Vec3(0, body_.pelvis_to_waist, 0);
    t.bt = t.bp + t.spine * Vec3(0, body_.waist_to_chest, 0);
    t.bln = t.bt + t.chest * Vec3(0, body_.chest_to_neck, 0);
    return t;
  }
  Vec3 shoulder(const TrunkFrames& trunk, int side) const {
    return trunk.bt +
           trunk.chest * Vec3(kSideSign[static_cast<std::size_t>(side)] * body_.shoulder_half_width,
                              body_.shoulder_height, 0);
  }

  // The arm of `side` reaching for `wrist` (world, mm) with the elbow bent towards `pole` (a
  // world direction); a target out of reach is pointed at with the arm straight.
  ArmPose arm_reaching(const Pose& pose, int side, const Vec3& wrist, const Vec3& pole) const {
    const TrunkFrames t = trunk(pose);
    const Vec3 base = shoulder(t, side);
    const Limb limb = two_bone(base, wrist, body_.upper_arm, body_.forearm, pole, Vec3(0, -1, 0));
    ArmPose arm;
    arm.upper = t.chest.transpose() * (limb.middle - base).normalized();
    arm.fore = t.chest.transpose() * (limb.end - limb.middle).normalized();
    return arm;
  }

  void build(const Pose& input, Motion& motion, int frame) const {
    Pose pose = input;
    const TrunkFrames t = trunk(pose);
    const Mat3 neck = t.chest * rot_x(pose.neck_bend);
    auto set = [&](int joint, const Vec3& p) { motion.set_joint(frame, joint, p); };
    set(kit::kRoot, pose.root);
    set(kit::kBP, t.bp);
    set(kit::kBT, t.bt);
    set(kit::kBLN, t.bln);
    set(kit::kBUN, t.bln + neck * Vec3(0, body_.neck_to_head, 0));
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      const Vec3 shoulder_joint = shoulder(t, s);
      const Vec3 elbow =
          shoulder_joint + t.chest * pose.arms[i].upper.normalized() * body_.upper_arm;
      set(kShoulder[i], shoulder_joint);
      set(kElbow[i], elbow);
      set(kWrist[i], elbow + t.chest * pose.arms[i].fore.normalized() * body_.forearm);

      // Leg: two-bone IK from the hip to the ankle, the knee towards the pole.
      FootPose& foot = pose.feet[i];
      const double clearance = foot_lowest(foot, s);
      if (clearance < 0) foot.ankle.y() -= clearance;  // never below the floor
      const Vec3 hip = pose.root + t.pelvis * Vec3(kSideSign[i] * body_.hip_half_width, 0, 0);
      const Vec3 pole = input.knee_pole[i].isZero() ? forward_of(foot.yaw) : input.knee_pole[i];
      const Limb leg =
          two_bone(hip, foot.ankle, body_.thigh, body_.shin, pole, forward_of(pose.heading));
      const Mat3 foot_rotation = rot_y(foot.yaw) * rot_x(-foot.pitch);
      const Vec3 ball = leg.end + foot_rotation * (ball_offset(kSideSign[i]) * body_.foot_scale);
      set(kHip[i], hip);
      set(kKnee[i], leg.middle);
      set(kAnkle[i], leg.end);
      set(kBall[i], ball);
      set(kToe[i], ball + foot_rotation * (toe_offset(kSideSign[i]) * body_.foot_scale));
    }
  }

  const BodyShape& body() const { return body_; }

 private:
  const BodyShape& body_;
};

// ---- the animator: a timeline of poses at the frame rate ----

// How the body rests between clauses is a jl2p::Posture (clause_defaults.hpp): standing, seated
// (after a sit, until a stand up), kneeling (after a kneel, until the stand up after it) or
// lying (before a first stand up from=floor).

// How a kneel's feet go between standing and kneeling: stepped, lifted over the floor
// (stepped()), or glided along it as a lone kneel of the corpus before issue 30's stand ups,
// which the shipped JL2P and sequence models were trained on, still is (docs/data.md).
enum class FeetPath { kStepped, kGlided };

// How a seated body sits on its seat (drawn when it sits down); angles in rad.
struct Seat {
  double shin_tilt = 0;    // the knee ahead of the ankle (0: shins vertical)
  double thigh_slope = 0;  // the hip below the knee (0: thighs horizontal); knee flexion is
                           // 90 deg + shin_tilt + thigh_slope
  double lean = 0;         // the trunk's forward lean at BP
};

class Animator {
 public:
  Animator(const BodyShape& body, double fps, std::mt19937_64& rng, Variation variation)
      : builder_(body), fps_(fps), rng_(rng), variation_(variation) {
    standing_root_height_ = body.thigh + body.shin + body.ankle_height;
    stance_half_width_ = body.hip_half_width * nuisance(1.0, 1.25);
  }

  const SkeletonBuilder& builder() const { return builder_; }
  double dt() const { return 1.0 / fps_; }
  std::mt19937_64& rng() { return rng_; }

  // A detail of the motion no sentence states (a duration, a phase, a style amount): drawn
  // uniformly from [low, high], or the middle of the range in canonical variation.
  double nuisance(double low, double high) {
    return variation_ == Variation::kCanonical ? 0.5 * (low + high) : uniform(rng_, low, high);
  }
  // One of `options` unstated choices (which foot leads, which knee goes down): 0 in
  // canonical variation.
  int nuisance_choice(int options) {
    return variation_ == Variation::kCanonical ? 0 : uniform_int(rng_, 0, options - 1);
  }
  // An unstated yes/no (up through the side or the front): no in canonical variation.
  bool nuisance_coin() { return variation_ == Variation::kVaried && coin(rng_); }

  // Where the body stands now (after the last clause).
  Vec3 position() const { return position_; }
  double heading() const { return heading_; }
  double standing_root_height() const { return standing_root_height_; }
  double stance_half_width() const { return stance_half_width_; }

  // How the body rests now. Every clause starts and ends in its rest pose (rest_pose), and
  // the idles hold it; the feet stay at position() either way.
  Posture posture() const { return posture_; }
  void sit_on(const Seat& seat) {
    posture_ = Posture::kSeated;
    seat_ = seat;
  }
  // On the knees, the leg `knee_down` (0 left, 1 right) kneeling (kneeling_pose).
  void kneel_on(int knee_down) {
    posture_ = Posture::kKneeling;
    knee_down_ = knee_down;
  }
  // Lying face down, to rise onto the knee `knee_down` (lying_pose).
  void lie_down(int knee_down) {
    posture_ = Posture::kLying;
    knee_down_ = knee_down;
  }
  void stand() { posture_ = Posture::kStanding; }
  const Seat& seat() const { return seat_; }
  int knee_down() const { return knee_down_; }

  // The rest pose of the posture at `position`/`heading`: standing_pose, seated_pose on the
  // seat sat on, or kneeling_pose on the knee knelt on.
  Pose rest_pose(const Vec3& position, double heading) const {
    switch (posture_) {
      case Posture::kSeated: return seated_pose(position, heading, seat_);
      case Posture::kKneeling: return kneeling_pose(position, heading, knee_down_, 1.0);
      case Posture::kLying: return lying_pose(position, heading, knee_down_, 0.0);
      case Posture::kStanding: break;
    }
    return standing_pose(position, heading);
  }

  // The standing pose at `position`/`heading` lowered onto one knee by the share `depth` (0:
  // standing, 1: kneeling): the root down to the kneeling height (the knee joint 0.05 thigh +
  // 25 mm over the floor, the root a thigh above it), the trunk leaning 8 deg more; the leg
  // `knee_down`'s foot steps back behind its knee, onto its toes (40 deg), while the other foot
  // has stepped 0.42 thigh forward; `feet` says how the feet get there.
  Pose kneeling_pose(const Vec3& position, double heading, int knee_down, double depth,
                     FeetPath feet = FeetPath::kStepped) const {
    Pose pose = standing_pose(position, heading);
    const BodyShape& body = builder_.body();
    const Vec3 facing = forward_of(heading);
    const double knee_height = 0.05 * body.thigh + 25;
    const double kneel_root = knee_height + body.thigh * 0.97;
    pose.root.y() += (kneel_root - pose.root.y()) * depth;
    pose.lean += 8 * kDeg * depth;
    FootPose& back = pose.feet[static_cast<std::size_t>(knee_down)];
    const Vec3 knee_spot = Vec3(back.ankle.x(), 0, back.ankle.z()) + facing * (0.24 * body.thigh);
    const Vec3 kneeling_ankle = knee_spot - facing * (body.shin * 0.99) + Vec3(0, knee_height, 0);
    pose.knee_pole[static_cast<std::size_t>(knee_down)] = facing - Vec3(0, 0.3 * depth, 0);
    FootPose& front = pose.feet[static_cast<std::size_t>(1 - knee_down)];
    const Vec3 front_ahead = front.ankle + facing * (0.42 * body.thigh);
    if (feet == FeetPath::kGlided) {
      back.ankle += (kneeling_ankle - back.ankle) * depth;
      back.pitch = -40 * kDeg * depth;
      front.ankle += facing * (0.42 * body.thigh * depth);
      return pose;
    }
    // One foot off the floor at a time: the front foot steps forward over the first 35% of the
    // way down (lifted up to 0.2 shin), the back foot back over the next 35% (lifted up to 0.45
    // shin: its toes clear the floor), then the knee goes down with it planted on its toes.
    const double front_step = ease(depth / 0.35);
    const double back_step = ease((depth - 0.35) / 0.35);
    front.ankle = stepped(front.ankle, front_ahead, front_step, 0.2 * body.shin);
    back.ankle = stepped(back.ankle, kneeling_ankle, back_step, 0.45 * body.shin);
    back.pitch = -40 * kDeg * stepped_share(back_step);
    return pose;
  }

  // Seated on `seat` with the feet where standing_pose puts them: the root behind them on the
  // seat (at knee height, about 0.28 of the body's height), the trunk upright, the hands
  // resting on the thighs.
  Pose seated_pose(const Vec3& position, double heading, const Seat& seat) const {
    Pose pose = standing_pose(position, heading);
    const BodyShape& body = builder_.body();
    const Vec3 facing = forward_of(heading);
    const Vec3 up(0, 1, 0);
    const Vec3 knee_over_ankle = facing * (body.shin * std::sin(seat.shin_tilt)) +
                                 up * (body.shin * std::cos(seat.shin_tilt));
    const Vec3 hip_from_knee = -facing * (body.thigh * std::cos(seat.thigh_slope)) -
                               up * (body.thigh * std::sin(seat.thigh_slope));
    pose.root =
        Vec3(position.x(), body.ankle_height, position.z()) + knee_over_ankle + hip_from_knee;
    pose.lean = seat.lean;
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      const Vec3 hip = builder_.hip(pose, s);
      const Vec3 knee = pose.feet[i].ankle + knee_over_ankle;
      // The wrist just above the thigh's top, a little past its middle.
      const Vec3 on_thigh = hip + 0.55 * (knee - hip) + up * (0.055 * body.height) +
                            left_of(heading) * (kSideSign[i] * 0.015 * body.height);
      pose.arms[i] = builder_.arm_reaching(pose, s, on_thigh,
                                           left_of(heading) * (0.6 * kSideSign[i]) - facing);
    }
    return pose;
  }

  // On the floor, getting up onto the knees of kneeling_pose(position, heading, knee_down, 1)
  // by the share `rise`: 0 lying face down (the root 0.065 of the height over the floor, the
  // trunk level, the hands planted under the chest, the legs straight behind on the toes), 1 on
  // all fours (the thighs upright over the knees, the trunk 12 deg over level, the arms slanting
  // forward to the same hands). The hips turn about the knees, the feet and the hands stay where
  // they are: nothing slides.
  Pose lying_pose(const Vec3& position, double heading, int knee_down, double rise) const {
    Pose pose = kneeling_pose(position, heading, knee_down, 1.0);
    const BodyShape& body = builder_.body();
    const Vec3 facing = forward_of(heading);
    const Vec3 up(0, 1, 0);
    const double knee_height = 0.05 * body.thigh + 25;
    // Both legs as the kneeling one: the knee on the floor 0.24 thigh ahead of where its foot
    // stands, the ankle a shin behind it, the toes down.
    const auto back = static_cast<std::size_t>(knee_down);
    const auto front = static_cast<std::size_t>(1 - knee_down);
    const Vec3 stood_front = standing_pose(position, heading).feet[front].ankle;
    pose.feet[front].ankle = Vec3(stood_front.x(), knee_height, stood_front.z()) +
                             facing * (0.24 * body.thigh - 0.99 * body.shin);
    pose.feet[front].pitch = pose.feet[back].pitch;
    pose.knee_pole[front] = pose.knee_pole[back];
    // The hips about the knees: from lying (the legs 0.985 straight) to over them.
    const Vec3 knees = Vec3(position.x(), knee_height, position.z()) + facing * (0.24 * body.thigh);
    const double lying_rise = 0.065 * body.height - knee_height;
    const double lying_ahead =
        std::sqrt(std::pow(0.985 * (body.thigh + body.shin), 2) - lying_rise * lying_rise) -
        0.99 * body.shin;
    const double radius = std::hypot(lying_ahead, lying_rise) +
                          (0.97 * body.thigh - std::hypot(lying_ahead, lying_rise)) * rise;
    const double from = std::atan2(lying_rise, lying_ahead);
    const double angle = from + (kPi / 2 - from) * rise;
    pose.root = knees + facing * (radius * std::cos(angle)) + up * (radius * std::sin(angle));
    pose.lean = 0;
    pose.pelvis_tilt = (90 - 12 * rise) * kDeg;
    pose.neck_bend = -(45 - 15 * rise) * kDeg;
    // The hands on the floor ahead of the shoulders of all fours, halfway to under those of
    // lying, as far as the arm of all fours reaches them (0.97 of its length).
    Pose all_fours = pose;
    all_fours.root = knees + up * (0.97 * body.thigh);
    all_fours.pelvis_tilt = 78 * kDeg;
    Pose lying = pose;
    lying.root = knees + facing * lying_ahead + up * lying_rise;
    lying.pelvis_tilt = 90 * kDeg;
    const TrunkFrames four_trunk = builder_.trunk(all_fours);
    const TrunkFrames lying_trunk = builder_.trunk(lying);
    const double hand_height = 0.025 * body.height;
    for (int s = 0; s < 2; ++s) {
      const Vec3 over = builder_.shoulder(four_trunk, s);
      const double drop = over.y() - hand_height;
      const double reach = 0.97 * (body.upper_arm + body.forearm);
      const double ahead = std::min(0.5 * facing.dot(builder_.shoulder(lying_trunk, s) - over),
                                    std::sqrt(std::max(0.0, reach * reach - drop * drop)));
      const Vec3 hand = Vec3(over.x(), hand_height, over.z()) + facing * ahead;
      pose.arms[static_cast<std::size_t>(s)] = builder_.arm_reaching(
          pose, s, hand,
          -facing + left_of(heading) * (0.5 * kSideSign[static_cast<std::size_t>(s)]));
    }
    return pose;
  }

  // A neutral standing pose at `position`/`heading` with feet side by side.
  Pose standing_pose(const Vec3& position, double heading) const {
    Pose pose;
    pose.heading = heading;
    pose.root = Vec3(position.x(), standing_root_height_ - 8.0, position.z());
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      pose.feet[i].ankle = position + left_of(heading) * (kSideSign[i] * stance_half_width_) +
                           Vec3(0, builder_.body().ankle_height, 0);
      pose.feet[i].yaw = heading + kSideSign[i] * 5 * kDeg;  // toes slightly out
      pose.arms[i] = arm_from_angles(2 * kDeg, 7 * kDeg, 12 * kDeg, kSideSign[i]);
    }
    pose.lean = 3 * kDeg;
    return pose;
  }

  void push(const Pose& pose, const std::string& label) {
    poses_.push_back(pose);
    labels_.push_back(label);
  }

  // Resting (standing or seated) for `seconds` with a little postural sway.
  void idle(double seconds, const std::string& label) {
    const int frames = std::max(1, static_cast<int>(std::lround(seconds * fps_)));
    const double phase = nuisance(0, 2 * kPi);
    for (int f = 0; f < frames; ++f) {
      Pose pose = rest_pose(position_, heading_);
      const double t = f / fps_;
      pose.root += left_of(heading_) * (6.0 * std::sin(2 * kPi * 0.3 * t + phase));
      pose.root.y() += 2.0 * std::sin(2 * kPi * 0.25 * t + phase);
      push(pose, label);
    }
  }

  void finish_at(const Vec3& position, double heading) {
    position_ = Vec3(position.x(), 0, position.z());
    heading_ = heading;
  }

  int frame_count() const { return static_cast<int>(poses_.size()); }

  Motion build() const {
    Motion motion(frame_count(), fps_);
    for (int f = 0; f < frame_count(); ++f)
      builder_.build(poses_[static_cast<std::size_t>(f)], motion, f);
    motion.labels() = labels_;
    return motion;
  }

 private:
  SkeletonBuilder builder_;
  double fps_;
  std::mt19937_64& rng_;
  Variation variation_;
  double standing_root_height_ = 0;
  double stance_half_width_ = 0;
  Vec3 position_ = Vec3::Zero();
  double heading_ = 0;
  Posture posture_ = Posture::kStanding;
  Seat seat_;
  int knee_down_ = 0;
  std::vector<Pose> poses_;
  std::vector<std::string> labels_;
};

// Plays `duration` seconds of poses made by `shape(pose, t)` from the rest pose (standing, or
// seated after a sit).
template <typename Shape>
inline void play(Animator& animator, double duration, const std::string& label, Shape shape) {
  const int frames = std::max(2, static_cast<int>(std::ceil(duration * 1.0 / animator.dt())) + 1);
  for (int f = 0; f < frames; ++f) {
    Pose pose = animator.rest_pose(animator.position(), animator.heading());
    shape(pose, std::min(f * animator.dt(), duration));
    animator.push(pose, label);
  }
}

// How long a held pose (squat, kneel, bow) stays down: the stated time, measured from the
// middle of going down to the middle of coming up, else `usual` seconds.
inline double held_time(const Clause& clause, double down, double usual) {
  return clause.duration_s > 0 ? std::max(0.2, clause.duration_s - down) : usual;
}

}  // namespace jl2p::animation
