// The measures and checks of pick up, lift, bend, sit and stand up (checks.hpp).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "checks.hpp"

namespace jl2p::checks {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr std::array<int, 2> kWristJoints = {kit::kLW, kit::kRW};

// The head point (BUN) stands at this share of the body's height (Winter's proportions, as
// the corpus builds bodies: the root at 0.53, the trunk and neck 0.365 above it).
constexpr double kHeadPointShare = 0.895;
// Wrists this close (mm) hold one object between them.
constexpr double kTogetherMm = 500;

double stature_mm(const BodyEstimate& body) {
  return body.height_mm / kHeadPointShare;
}

// The torso's tilt from vertical at `frame`, deg.
double torso_tilt_deg(const Motion& motion, int frame) {
  const Vec3 spine = motion.joint(frame, kit::kBLN) - motion.joint(frame, kit::kBP);
  return std::acos(std::clamp(spine.normalized().y(), -1.0, 1.0)) * 180 / std::numbers::pi;
}

// A wrist's height and how far ahead of the hips it is at one frame, shares of the height.
struct WristPlace {
  double height = 0, ahead = 0;
};
WristPlace wrist_place(const Motion& motion, int frame, int side, double heading, double stature) {
  const Vec3 wrist = motion.joint(frame, kWristJoints[static_cast<std::size_t>(side)]);
  const Vec3 hips = 0.5 * (motion.joint(frame, kit::kLH) + motion.joint(frame, kit::kRH));
  const Vec3 facing(std::sin(heading), 0, std::cos(heading));
  return {wrist.y() / stature, (wrist - hips).dot(facing) / stature};
}

// The highest height (share of `stature`) of wrist `side` over (after, end).
double highest_after(const Motion& motion, int after, int end, int side, double stature) {
  double highest = 0;
  for (int f = after + 1; f < end; ++f)
    highest = std::max(highest,
                       motion.joint(f, kWristJoints[static_cast<std::size_t>(side)]).y() / stature);
  return highest;
}

// The hands one at a time: the lowest and the highest any got (and the root at the lowest),
// the furthest one reached ahead at table height and how high it came after.
void measure_hand_reach(const Motion& motion, int begin, int end, double stature,
                        double standing_root, const std::vector<double>& heading,
                        TrunkMeasurements& t) {
  int lowest_frame = begin, reach_frame = -1, reach_side = 0;
  t.lowest_wrist = 1e300;
  for (int f = begin; f < end; ++f) {
    for (int s = 0; s < 2; ++s) {
      const WristPlace place =
          wrist_place(motion, f, s, heading[static_cast<std::size_t>(f)], stature);
      t.highest_wrist = std::max(t.highest_wrist, place.height);
      if (place.height < t.lowest_wrist) {
        t.lowest_wrist = place.height;
        lowest_frame = f;
      }
      if (place.height >= 0.35 && place.height <= 0.55 && place.ahead > t.table_reach) {
        t.table_reach = place.ahead;
        reach_frame = f;
        reach_side = s;
      }
    }
  }
  t.lowest_wrist_root = motion.joint(lowest_frame, kit::kRoot).y() / standing_root;
  if (reach_frame >= 0)
    t.table_reach_after = highest_after(motion, reach_frame, end, reach_side, stature);
}

// Both hands together ahead: the rise of most gain within one stretch of frames together.
void measure_lift(const Motion& motion, int begin, int end, double stature,
                  const std::vector<double>& heading, TrunkMeasurements& t) {
  double stretch_low = 1e300;   // the lowest pair so far in this stretch together
  double stretch_low_tilt = 0;  // the torso's tilt then, deg
  double best_gain = -1e300;
  for (int f = begin; f < end; ++f) {
    if ((motion.joint(f, kit::kLW) - motion.joint(f, kit::kRW)).norm() >= kTogetherMm) {
      stretch_low = 1e300;
      continue;
    }
    const double h = heading[static_cast<std::size_t>(f)];
    const WristPlace left = wrist_place(motion, f, 0, h, stature);
    const WristPlace right = wrist_place(motion, f, 1, h, stature);
    if (0.5 * (left.ahead + right.ahead) < 0.15) continue;
    if (std::max(left.height, right.height) < stretch_low) {
      stretch_low = std::max(left.height, right.height);
      stretch_low_tilt = torso_tilt_deg(motion, f);
    }
    const double high = std::min(left.height, right.height);
    if (high - stretch_low > best_gain) {
      best_gain = high - stretch_low;
      t.lift_low = stretch_low;
      t.lift_high = high;
      t.lift_low_tilt_deg = stretch_low_tilt;
    }
  }
}

// Where a pick-up or a lift took its object from: as stated, else the floor if a wrist got
// below a quarter of the height.
Manner source(Manner stated, double low) {
  if (stated == Manner::kFloor || stated == Manner::kTable) return stated;
  return low < 0.25 ? Manner::kFloor : Manner::kTable;
}

// From the floor: a wrist near the floor with the pelvis down, then up standing; from a
// table: a wrist ahead at table height, the pelvis up, then the hand carried up to the waist.
// Either way no hand goes up high (that is a lift; the spec's "never both hands above the
// shoulders" follows).
void check_pick_up(const MotionMeasurements& m, Manner stated, Verdict& verdict) {
  const TrunkMeasurements& t = m.trunk;
  // From standing (not getting up from the floor, whose hands push off it).
  verdict.require(t.start_root >= 0.8, "started with the root at " + number(t.start_root) +
                                           " of standing (not standing, >= 0.8)");
  verdict.require(t.highest_wrist < 0.72, "a hand went up to " + number(t.highest_wrist) +
                                              " of the height (a lift, < 0.72)");
  if (source(stated, t.lowest_wrist) == Manner::kFloor) {
    verdict.require(t.lowest_wrist < 0.15, "the lowest wrist was at " + number(t.lowest_wrist) +
                                               " of the height, not at the floor (< 0.15)");
    verdict.require(t.lowest_wrist_root <= 0.8,
                    "the root was at " + number(t.lowest_wrist_root) +
                        " of standing with the hand down (not crouched, <= 0.8)");
    verdict.require(t.end_root >= 0.9, "ended with the root at " + number(t.end_root) +
                                           " of standing (not back up, >= 0.9)");
  } else {
    verdict.require(t.table_reach >= 0.25, "no wrist reached ahead at table height (furthest " +
                                               number(t.table_reach) + " of the height, >= 0.25)");
    verdict.require(m.root_drop <= 0.1,
                    "the root dropped " + number(m.root_drop) + " of standing (<= 0.1)");
    verdict.require(
        t.table_reach_after >= 0.55,
        "the hand came up only to " + number(t.table_reach_after) + " of the height (>= 0.55)");
  }
}

// Both hands together, bent over to take it from the floor or a table, rise to chest height
// in front.
// (A body that shows no trunk, `shown`, is not asked to bend.)
void check_lift(const MotionMeasurements& m, Manner stated, const ShownParts& shown,
                Verdict& verdict) {
  const TrunkMeasurements& t = m.trunk;
  verdict.require(t.lift_high > 0, "the hands were never together in front");
  if (source(stated, t.lift_low) == Manner::kFloor) {
    verdict.require(t.lift_low < 0.2, "the hands took it from " + number(t.lift_low) +
                                          " of the height, not the floor (< 0.2)");
  } else {
    verdict.require(
        t.lift_low >= 0.3 && t.lift_low < 0.55,
        "the hands took it from " + number(t.lift_low) + " of the height, not a table (0.3-0.55)");
  }
  if (shown.trunk)
    verdict.require(t.lift_low_tilt_deg >= 20, "the torso was tilted only " +
                                                   number(t.lift_low_tilt_deg) +
                                                   " deg when the hands took it (>= 20)");
  verdict.require(t.lift_high >= 0.72, "the hands rose together only to " + number(t.lift_high) +
                                           " of the height (>= 0.72)");
}

}  // namespace

void measure_trunk(const Motion& motion, int begin, int end, const BodyEstimate& body,
                   const std::vector<double>& heading, MotionMeasurements& m) {
  TrunkMeasurements& t = m.trunk;
  const double stature = stature_mm(body);
  measure_hand_reach(motion, begin, end, stature, body.standing_root_mm, heading, t);
  measure_lift(motion, begin, end, stature, heading, t);
  const int first_tenth = begin + std::max(1, (end - begin) / 10);
  for (int f = begin; f < first_tenth; ++f)
    t.start_root = std::max(t.start_root, motion.joint(f, kit::kRoot).y() / body.standing_root_mm);
  t.end_root = motion.joint(end - 1, kit::kRoot).y() / body.standing_root_mm;
  t.end_tilt_deg = torso_tilt_deg(motion, end - 1);
}

void check_trunk_action(const MotionMeasurements& m, const Clause& clause, const ShownParts& shown,
                        Verdict& verdict) {
  const TrunkMeasurements& t = m.trunk;
  const int steps = m.lifts[0] + m.lifts[1];
  switch (clause.action) {
    case Action::kPickUp: check_pick_up(m, clause.manner, verdict); break;
    case Action::kLift: check_lift(m, clause.manner, shown, verdict); break;
    case Action::kBend:
      // Bent far at the waist, the pelvis up (not a squat), the feet still.
      verdict.require(m.torso_tilt_deg >= 70,
                      "the torso tilted only " + number(m.torso_tilt_deg) + " deg (>= 70)");
      verdict.require(m.root_drop <= 0.15,
                      "the root dropped " + number(m.root_drop) + " of standing (<= 0.15)");
      verdict.require(steps == 0, "stepped");
      break;
    case Action::kSit:
      // Down onto a seat and still there at the end, upright, the knees up, the feet still.
      verdict.require(m.root_drop >= 0.35,
                      "the root dropped only " + number(m.root_drop) + " of standing (>= 0.35)");
      verdict.require(t.end_root <= 0.7, "ended with the root at " + number(t.end_root) +
                                             " of standing (not seated, <= 0.7)");
      verdict.require(m.lowest_knee >= 0.3,
                      "a knee came down to " + number(m.lowest_knee) + " legs (>= 0.3)");
      verdict.require(t.end_tilt_deg < 25,
                      "ended with the torso tilted " + number(t.end_tilt_deg) + " deg (< 25)");
      verdict.require(steps == 0, "stepped");
      break;
    case Action::kStandUp:
      // From seated, kneeling or lying (low from the start) to standing at the end; from a seat
      // the feet still, from the knees or the floor at most a step of each foot (rising brings
      // them under the body).
      verdict.require(t.start_root <= 0.7, "started with the root at " + number(t.start_root) +
                                               " of standing (not low, <= 0.7)");
      verdict.require(t.end_root >= 0.92, "ended with the root at " + number(t.end_root) +
                                              " of standing (not up, >= 0.92)");
      if (clause.manner == Manner::kKnees || clause.manner == Manner::kFloor) {
        verdict.require(steps <= 2, "took " + std::to_string(steps) + " steps (<= 2)");
      } else {
        verdict.require(steps == 0, "stepped");
      }
      if (clause.manner == Manner::kKnees)
        verdict.require(m.lowest_knee < 0.15, "no knee near the floor (" + number(m.lowest_knee) +
                                                  " legs): not from the knees");
      if (clause.manner == Manner::kFloor)
        verdict.require(t.start_root <= 0.3, "started with the root at " + number(t.start_root) +
                                                 " of standing (not lying, <= 0.3)");
      break;
    default: verdict.require(false, "not a trunk action");
  }
}

double trunk_action_duration_s(const MotionMeasurements& m, Action action) {
  switch (action) {
    case Action::kBend: return m.bent_s;
    case Action::kSit: return m.lowered_s;
    default: return 0;
  }
}

}  // namespace jl2p::checks
