#include "jl2p/checker/checker.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <tuple>

#include "checks.hpp"
#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/motion/features.hpp"

namespace jl2p {
namespace {

using namespace checks;

using Vec3 = Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::array<std::array<int, 3>, 2> kFootJoints = {
    {{kit::kLA, kit::kLMrot, kit::kLF}, {kit::kRA, kit::kRMrot, kit::kRF}}};
constexpr std::array<int, 2> kKnees = {kit::kLK, kit::kRK};
constexpr std::array<int, 2> kShoulders = {kit::kLS, kit::kRS};
constexpr std::array<int, 2> kElbows = {kit::kLE, kit::kRE};
constexpr std::array<int, 2> kWrists = {kit::kLW, kit::kRW};

Vec3 forward_of(double heading) {
  return {std::sin(heading), 0, std::cos(heading)};
}
Vec3 left_of(double heading) {
  return {std::cos(heading), 0, -std::sin(heading)};
}

// Per foot (left, right), the lowest height over the motion of each of its kFootJoints, mm.
using FootFloors = std::array<std::array<double, 3>, 2>;

// Lift of a foot's ankle above its lowest height in the motion, mm. (The ankle, not the toe:
// real toes clear the floor by only 1-2 cm in a walking swing, while the heel rises well.)
double foot_lift(const Motion& motion, int frame, int side, const FootFloors& floor) {
  return motion.joint(frame, kFootJoints[static_cast<std::size_t>(side)][0]).y() -
         floor[static_cast<std::size_t>(side)][0];
}

// The median of `values` (the upper one of an even count); `values` is reordered.
double median_of(std::vector<double>& values) {
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2),
                   values.end());
  return values[values.size() / 2];
}

FootFloors foot_floors(const Motion& motion) {
  FootFloors floor{};
  for (int s = 0; s < 2; ++s) {
    for (int k = 0; k < 3; ++k) {
      double lowest = 1e300;
      for (int f = 0; f < motion.frame_count(); ++f) {
        lowest = std::min(
            lowest,
            motion.joint(f, kFootJoints[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)])
                .y());
      }
      floor[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)] = lowest;
    }
  }
  return floor;
}

}  // namespace

BodyEstimate estimate_body(const Motion& motion) {
  motion.validate("motion to check");
  std::vector<double> legs;
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (int s = 0; s < 2; ++s) {
      const int hip = s == 0 ? kit::kLH : kit::kRH;
      legs.push_back(
          (motion.joint(f, kKnees[static_cast<std::size_t>(s)]) - motion.joint(f, hip)).norm() +
          (motion.joint(f, kFootJoints[static_cast<std::size_t>(s)][0]) -
           motion.joint(f, kKnees[static_cast<std::size_t>(s)]))
              .norm());
    }
  }
  BodyEstimate body;
  body.leg_mm = median_of(legs);
  const auto floor = foot_floors(motion);
  body.standing_root_mm = body.leg_mm + 0.5 * (floor[0][0] + floor[1][0]);
  std::vector<double> arms, trunks;  // per frame: both arms; root -> BP -> BT -> BLN -> BUN
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      arms.push_back((motion.joint(f, kElbows[i]) - motion.joint(f, kShoulders[i])).norm() +
                     (motion.joint(f, kWrists[i]) - motion.joint(f, kElbows[i])).norm());
    }
    double trunk = 0;
    const std::array<int, 5> chain = {kit::kRoot, kit::kBP, kit::kBT, kit::kBLN, kit::kBUN};
    for (std::size_t k = 1; k < chain.size(); ++k)
      trunk += (motion.joint(f, chain[k]) - motion.joint(f, chain[k - 1])).norm();
    trunks.push_back(trunk);
  }
  body.arm_mm = median_of(arms);
  body.height_mm = body.standing_root_mm + median_of(trunks);
  return body;
}

namespace {

// Every frame's facing heading (rad), unwrapped over the whole motion.
std::vector<double> unwrapped_headings(const Motion& motion) {
  std::vector<double> heading = facing_headings(motion, 1.0);
  for (std::size_t f = 1; f < heading.size(); ++f)
    heading[f] = heading[f - 1] + std::remainder(heading[f] - heading[f - 1], 2 * std::numbers::pi);
  return heading;
}

// Turn, travel, path and speed over [begin, end), from the unwrapped headings.
void measure_travel(const Motion& motion, int begin, int end, const std::vector<double>& heading,
                    MotionMeasurements& m) {
  const double fps = motion.fps();
  const double h0 = heading[static_cast<std::size_t>(begin)];
  m.turn_deg = (heading[static_cast<std::size_t>(end - 1)] - h0) / kDeg;
  const Vec3 root0 = motion.joint(begin, kit::kRoot);
  const Vec3 travel = motion.joint(end - 1, kit::kRoot) - root0;
  m.forward_mm = travel.dot(forward_of(h0));
  m.left_mm = travel.dot(left_of(h0));
  m.distance_mm = std::hypot(m.forward_mm, m.left_mm);
  double path = 0;
  for (int f = begin + 1; f < end; ++f) {
    Vec3 step = motion.joint(f, kit::kRoot) - motion.joint(f - 1, kit::kRoot);
    step.y() = 0;
    path += step.norm();
  }
  m.path_mm = path;
  // Speed: the fastest straight-line travel over any 0.5 s window (about one step of a walk,
  // so the stop-and-go within a step averages out while short runs still show their pace).
  const int window = std::max(2, static_cast<int>(std::lround(0.5 * fps)));
  if (end - begin > window) {
    for (int f = begin; f + window < end; ++f) {
      Vec3 step = motion.joint(f + window, kit::kRoot) - motion.joint(f, kit::kRoot);
      step.y() = 0;
      m.speed_mm_per_s = std::max(m.speed_mm_per_s, step.norm() * fps / window);
    }
  } else {
    m.speed_mm_per_s = m.distance_mm / std::max(m.duration_s, 1.0 / fps);
  }
}

// Feet: lifts with hysteresis, flights (both up), share of frames up.
void measure_feet(const Motion& motion, int begin, int end, const FootFloors& floor, double scale,
                  MotionMeasurements& m) {
  const double up = 30 * scale;
  const double down = 12 * scale;
  std::array<bool, 2> lifted = {foot_lift(motion, begin, 0, floor) > up,
                                foot_lift(motion, begin, 1, floor) > up};
  bool flying = lifted[0] && lifted[1];
  std::array<int, 2> up_frames = {0, 0};
  int first_lift = -1, last_landing = -1;  // frames
  for (int f = begin; f < end; ++f) {
    std::array<double, 2> lift{};
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      lift[i] = foot_lift(motion, f, s, floor);
      if (!lifted[i] && lift[i] > up) {
        lifted[i] = true;
        ++m.lifts[i];
        if (first_lift < 0) first_lift = f;
      } else if (lifted[i] && lift[i] < down) {
        lifted[i] = false;
        last_landing = f;
      }
      if (lift[i] > up) ++up_frames[i];
    }
    const bool both = lift[0] > 25 * scale && lift[1] > 25 * scale;
    if (both && !flying) ++m.flights;
    flying = both || (flying && lift[0] > 10 * scale && lift[1] > 10 * scale);
  }
  for (int s = 0; s < 2; ++s)
    m.foot_up_share[s] =
        static_cast<double>(up_frames[static_cast<std::size_t>(s)]) / (end - begin);
  if (lifted[0] || lifted[1]) last_landing = end - 1;  // still stepping at the range's end
  if (first_lift >= 0 && last_landing > first_lift)
    m.stepping_s = (last_landing - first_lift) / motion.fps();
}

// Hands: raised (wrist above the shoulder) for 30% of the range; waves = forearm swings.
void measure_hands(const Motion& motion, int begin, int end, const std::vector<double>& heading,
                   MotionMeasurements& m) {
  for (int s = 0; s < 2; ++s) {
    const auto i = static_cast<std::size_t>(s);
    int raised_frames = 0;
    int first_up = -1, last_up = -1;
    std::vector<double> lateral;
    double forearm = 0;
    for (int f = begin; f < end; ++f) {
      const Vec3 wrist = motion.joint(f, kWrists[i]);
      const Vec3 elbow = motion.joint(f, kElbows[i]);
      forearm = std::max(forearm, (wrist - elbow).norm());
      if (wrist.y() > motion.joint(f, kShoulders[i]).y()) {
        ++raised_frames;
        if (first_up < 0) first_up = f;
        last_up = f;
        lateral.push_back((wrist - elbow).dot(left_of(heading[static_cast<std::size_t>(f)])));
      }
    }
    m.hand_up_s[i] = first_up >= 0 ? (last_up - first_up + 1) / motion.fps() : 0.0;
    m.hand_raised[i] = raised_frames >= 0.3 * (end - begin);
    // A wave swings the forearm both ways: one turning point is a single sideways move.
    const int extremes = count_extremes(lateral, 0.25 * forearm);
    m.waves[i] = m.hand_raised[i] && extremes >= 2 ? (extremes + 1) / 2 : 0;
  }
}

// Kicks, pelvis drop, knees, torso.
void measure_posture(const Motion& motion, int begin, int end, const BodyEstimate& body,
                     const FootFloors& floor, const std::vector<double>& heading,
                     MotionMeasurements& m) {
  double lowest_root = 1e300;
  double lowest_knee = 1e300;
  std::vector<double> tilts;  // per frame, deg
  for (int f = begin; f < end; ++f) {
    const Vec3 hips = 0.5 * (motion.joint(f, kit::kLH) + motion.joint(f, kit::kRH));
    for (int s = 0; s < 2; ++s) {
      const auto i = static_cast<std::size_t>(s);
      if (foot_lift(motion, f, s, floor) > 0.15 * body.leg_mm) {
        const double ahead = (motion.joint(f, kFootJoints[i][0]) - hips)
                                 .dot(forward_of(heading[static_cast<std::size_t>(f)]));
        m.kick_reach[i] = std::max(m.kick_reach[i], ahead / body.leg_mm);
      }
      lowest_knee = std::min(lowest_knee, motion.joint(f, kKnees[i]).y());
    }
    lowest_root = std::min(lowest_root, motion.joint(f, kit::kRoot).y());
    const Vec3 spine = motion.joint(f, kit::kBLN) - motion.joint(f, kit::kBP);
    tilts.push_back(std::acos(std::clamp(spine.normalized().y(), -1.0, 1.0)) / kDeg);
    m.torso_tilt_deg = std::max(m.torso_tilt_deg, tilts.back());
  }
  m.root_drop = std::max(0.0, (body.standing_root_mm - lowest_root) / body.standing_root_mm);
  m.lowest_knee = lowest_knee / body.leg_mm;
  // How long the pelvis was down and the torso bent: frames past half the largest excursion
  // (from standing for the pelvis, from the range's least tilt for the torso).
  const double half_drop = body.standing_root_mm - 0.5 * (body.standing_root_mm - lowest_root);
  const double least_tilt = *std::min_element(tilts.begin(), tilts.end());
  const double half_tilt = 0.5 * (least_tilt + m.torso_tilt_deg);
  int lowered = 0, bent = 0;
  for (int f = begin; f < end; ++f) {
    lowered += motion.joint(f, kit::kRoot).y() < half_drop;
    bent += tilts[static_cast<std::size_t>(f - begin)] > half_tilt;
  }
  m.lowered_s = m.root_drop > 0.05 ? lowered / motion.fps() : 0.0;
  m.bent_s = m.torso_tilt_deg - least_tilt > 5 ? bent / motion.fps() : 0.0;
}

}  // namespace

namespace {

MotionMeasurements measure_range(const Motion& motion, int begin, int end, const BodyEstimate& body,
                                 const FootFloors& floor, const std::vector<double>& heading) {
  MotionMeasurements m;
  begin = std::clamp(begin, 0, motion.frame_count());
  end = std::clamp(end, begin, motion.frame_count());
  if (end - begin < 2) return m;
  m.duration_s = (end - begin - 1) / motion.fps();
  const double scale = body.leg_mm / 860.0;  // thresholds are for a 1.75 m subject
  measure_travel(motion, begin, end, heading, m);
  measure_feet(motion, begin, end, floor, scale, m);
  measure_hands(motion, begin, end, heading, m);
  measure_posture(motion, begin, end, body, floor, heading, m);
  measure_arms(motion, begin, end, body, m);
  measure_trunk(motion, begin, end, body, heading, m);
  return m;
}

}  // namespace

MotionMeasurer::MotionMeasurer(const Motion& motion)
    : motion_(motion),
      body_(estimate_body(motion)),
      floor_(foot_floors(motion)),
      heading_(unwrapped_headings(motion)) {}

MotionMeasurements MotionMeasurer::measure(int begin, int end) const {
  return measure_range(motion_, begin, end, body_, floor_, heading_);
}

MotionMeasurements measure(const Motion& motion, int begin, int end, const BodyEstimate& body) {
  motion.validate("motion to check");
  return measure_range(motion, begin, end, body, foot_floors(motion), unwrapped_headings(motion));
}

double clause_duration_s(const MotionMeasurements& m, Action action) {
  switch (action) {
    case Action::kStand: return m.duration_s;
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun: return m.stepping_s;
    case Action::kWave:
    case Action::kRaiseArms: return std::max(m.hand_up_s[0], m.hand_up_s[1]);
    case Action::kSquat:
    case Action::kKneel: return m.lowered_s;
    case Action::kBow: return m.bent_s;
    default:
      if (is_trunk_action(action)) return trunk_action_duration_s(m, action);
      if (is_arm_or_head_action(action)) return arm_action_duration_s(m, action);
      return 0;
  }
}

bool duration_matches(double measured_s, double stated_s) {
  return std::abs(measured_s - stated_s) <= 0.1 * stated_s;
}

namespace {

// Speed classes between the corpus's bands (forward walking; scaled by the direction factor).
Speed classify_speed(Action gait, double speed) {
  const SpeedBand slow = locomotion_speed_band(gait, Speed::kSlow);
  const SpeedBand normal = locomotion_speed_band(gait, Speed::kNormal);
  const SpeedBand fast = locomotion_speed_band(gait, Speed::kFast);
  if (speed < 0.5 * (slow.high + normal.low)) return Speed::kSlow;
  if (speed < 0.5 * (normal.high + fast.low)) return Speed::kNormal;
  return Speed::kFast;
}

Action classify_gait(double speed) {
  if (speed < 0.5 * (locomotion_speed_band(Action::kWalk, Speed::kFast).high +
                     locomotion_speed_band(Action::kJog, Speed::kSlow).low)) {
    return Action::kWalk;
  }
  if (speed < 0.5 * (locomotion_speed_band(Action::kJog, Speed::kFast).high +
                     locomotion_speed_band(Action::kRun, Speed::kSlow).low)) {
    return Action::kJog;
  }
  return Action::kRun;
}

Direction travel_direction(const MotionMeasurements& m) {
  if (m.forward_mm > 0.75 * m.distance_mm) return Direction::kForward;
  if (m.forward_mm < -0.75 * m.distance_mm) return Direction::kBackward;
  if (m.left_mm > 0.75 * m.distance_mm) return Direction::kLeft;
  if (m.left_mm < -0.75 * m.distance_mm) return Direction::kRight;
  return Direction::kNone;
}

}  // namespace

namespace {

// Standing: no travel, no turn, no step, hands down, upright.
void check_stand(const MotionMeasurements& m, double scale, Verdict& verdict) {
  const int steps = m.lifts[0] + m.lifts[1];
  verdict.require(m.distance_mm < 150 * scale, "travelled " + number(m.distance_mm) + " mm");
  verdict.require(std::abs(m.turn_deg) < 20, "turned " + number(m.turn_deg) + " deg");
  verdict.require(steps == 0, "lifted a foot " + std::to_string(steps) + " times");
  verdict.require(!m.hand_raised[0] && !m.hand_raised[1], "raised a hand");
  verdict.require(m.root_drop < 0.1 && m.torso_tilt_deg < 15, "bent down");
  // The arms and the head at rest: no wrist moving over a quarter arm, no nod or held head
  // pitch, the shoulders not turned over the hips.
  const double moved = std::max(m.arm.excursion[0], m.arm.excursion[1]);
  verdict.require(moved < 0.25, "a hand moved " + number(moved) + " arm lengths");
  verdict.require(m.arm.nods == 0 && m.arm.head_down_s == 0 && m.arm.head_up_s == 0,
                  "moved the head");
  verdict.require(m.arm.shoulder_yaw_left_deg < 12 && m.arm.shoulder_yaw_right_deg > -12,
                  "turned the shoulders");
}

// Walking, jogging, running: far enough, the stated direction, straight, the gait and speed
// of the forward speed, no flight when walking, the stated number of steps.
// Stepping on the spot: little travel, steps of both feet; jogging steps faster than walking
// (about 2.8 steps a second against at most 2.2) and walking never leaves the floor.
void check_in_place(const MotionMeasurements& m, const Clause& clause, double scale,
                    Verdict& verdict) {
  const int steps = m.lifts[0] + m.lifts[1];
  verdict.require(m.distance_mm < 400 * scale,
                  "travelled " + number(m.distance_mm) + " mm, expected to stay in place");
  verdict.require(m.lifts[0] >= 1 && m.lifts[1] >= 1 && steps >= 3,
                  "stepped " + std::to_string(steps) + " times on the spot");
  verdict.require(std::abs(m.turn_deg) < 40, "turned " + number(m.turn_deg) + " deg");
  const double cadence = m.stepping_s > 0 ? steps / m.stepping_s : 0.0;  // steps per second
  if (clause.action == Action::kWalk) {
    verdict.require(m.flights == 0,
                    "left the floor with both feet " + std::to_string(m.flights) + " times");
    verdict.require(cadence < 2.45, number(cadence) + " steps a second, a jog");
  } else {
    verdict.require(cadence >= 2.45, number(cadence) + " steps a second, a walk");
  }
  if (clause.count > 0)
    verdict.require(steps == clause.count, "took " + std::to_string(steps) + " steps, expected " +
                                               std::to_string(clause.count));
}

void check_locomotion(const MotionMeasurements& m, const Clause& clause, double scale,
                      Verdict& verdict) {
  if (clause.direction == Direction::kInPlace) {
    check_in_place(m, clause, scale, verdict);
    return;
  }
  const int steps = m.lifts[0] + m.lifts[1];
  const Direction direction = travel_direction(m);
  const Direction wanted = clause.direction == Direction::kNone ? direction : clause.direction;
  verdict.require(m.distance_mm > 250 * scale, "travelled only " + number(m.distance_mm) + " mm");
  verdict.require(direction != Direction::kNone && direction == wanted,
                  "travelled " + std::string(direction_name(direction)) + ", expected " +
                      std::string(direction_name(wanted)));
  verdict.require(std::abs(m.turn_deg) < 40,
                  "turned " + number(m.turn_deg) + " deg while going straight");
  if (clause.action == Action::kWalk)
    verdict.require(m.flights == 0,
                    "left the floor with both feet " + std::to_string(m.flights) + " times");
  const double factor = direction_speed_factor(direction);
  const double forward_speed = m.speed_mm_per_s / factor;
  const Action gait = classify_gait(forward_speed);
  verdict.require(gait == clause.action, "moved at " + number(m.speed_mm_per_s) + " mm/s, a " +
                                             std::string(action_name(gait)));
  if (clause.speed != Speed::kNone) {
    const Speed speed = classify_speed(gait, forward_speed);
    verdict.require(speed == clause.speed, "moved at " + number(m.speed_mm_per_s) + " mm/s, " +
                                               std::string(speed_name(speed)));
  }
  if (clause.count > 0)
    verdict.require(steps == clause.count, "took " + std::to_string(steps) + " steps, expected " +
                                               std::to_string(clause.count));
}

// Turning on the spot: little travel, the stated angle (or more than 50 deg), the stated way.
void check_turn(const MotionMeasurements& m, const Clause& clause, double scale, Verdict& verdict) {
  verdict.require(m.distance_mm < 400 * scale,
                  "travelled " + number(m.distance_mm) + " mm while turning on the spot");
  const double angle = clause.angle_deg == 0 ? 0.0 : clause.angle_deg;
  if (angle != 0) {
    verdict.require(std::abs(std::abs(m.turn_deg) - angle) < 35,
                    "turned " + number(m.turn_deg) + " deg, expected " + number(angle));
  } else {
    verdict.require(std::abs(m.turn_deg) > 50, "turned only " + number(m.turn_deg) + " deg");
  }
  if (clause.direction == Direction::kLeft) verdict.require(m.turn_deg > 0, "turned right");
  if (clause.direction == Direction::kRight) verdict.require(m.turn_deg < 0, "turned left");
}

// A circle: a path as long as the arc, the stated angle and way round, no jump.
void check_circle(const MotionMeasurements& m, const Clause& clause, double scale,
                  Verdict& verdict) {
  const double angle = clause.angle_deg == 0 ? 360.0 : clause.angle_deg;
  verdict.require(m.path_mm > 0.7 * angle * kDeg * 1000 * scale,
                  "walked only " + number(m.path_mm) + " mm");
  verdict.require(std::abs(std::abs(m.turn_deg) - angle) < 50,
                  "turned " + number(m.turn_deg) + " deg along the way, expected " + number(angle));
  verdict.require(m.flights == 0, "jumped");
  if (clause.rotation == Rotation::kCounterClockwise)
    verdict.require(m.turn_deg > 0, "went clockwise");
  if (clause.rotation == Rotation::kClockwise)
    verdict.require(m.turn_deg < 0, "went counterclockwise");
}

// Jumping: both feet leave together each time, the stated count, direction or on the spot.
void check_jump(const MotionMeasurements& m, const Clause& clause, double scale, Verdict& verdict) {
  verdict.require(m.flights >= 1, "never left the floor with both feet");
  // Both feet leave together every time (running lifts them one after the other).
  verdict.require(m.lifts[0] == m.flights && m.lifts[1] == m.flights,
                  "feet lifted " + std::to_string(m.lifts[0]) + " and " +
                      std::to_string(m.lifts[1]) + " times for " + std::to_string(m.flights) +
                      " flights");
  if (clause.count > 0)
    verdict.require(m.flights == clause.count,
                    std::to_string(m.flights) + " jumps, expected " + std::to_string(clause.count));
  if (clause.direction != Direction::kNone && clause.direction != Direction::kInPlace) {
    const Direction direction = travel_direction(m);
    verdict.require(
        m.distance_mm > 250 * scale && direction == clause.direction,
        "jumped " + number(m.distance_mm) + " mm " + std::string(direction_name(direction)));
  }
  if (clause.direction == Direction::kInPlace)
    verdict.require(m.distance_mm < 200 * scale, "moved " + number(m.distance_mm) + " mm");
}

// Hopping: one foot held up, the other leaving the floor the stated number of times.
void check_hop(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  // One foot stays up; the other leaves the floor `count` times.
  const int free_foot = m.foot_up_share[0] > m.foot_up_share[1] ? 0 : 1;
  const int stance = 1 - free_foot;
  verdict.require(m.foot_up_share[free_foot] > 0.4,
                  "no foot held up (" + number(m.foot_up_share[free_foot]) + " of the time)");
  verdict.require(m.lifts[stance] >= 1, "the standing foot never left the floor");
  if (clause.side != Side::kNone) {
    verdict.require(clause.side == (stance == 0 ? Side::kLeft : Side::kRight),
                    "hopped on the " + std::string(stance == 0 ? "left" : "right") + " leg");
  }
  if (clause.count > 0)
    verdict.require(
        m.lifts[stance] == clause.count,
        std::to_string(m.lifts[stance]) + " hops, expected " + std::to_string(clause.count));
}

// Waving: the stated hand waves (the other stays down), about the stated number of times.
void check_wave(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const auto wanted = hands_of(clause.side);
  const bool any = m.waves[0] >= 1 || m.waves[1] >= 1;
  verdict.require(any, "no hand waved");
  if (clause.side != Side::kNone) {
    for (int s = 0; s < 2; ++s) {
      const char* hand = s == 0 ? "left" : "right";
      if (wanted[static_cast<std::size_t>(s)])
        verdict.require(m.waves[s] >= 1, std::string("the ") + hand + " hand did not wave");
      if (!wanted[static_cast<std::size_t>(s)])
        verdict.require(!m.hand_raised[s], std::string("the ") + hand + " hand was raised too");
    }
  }
  if (clause.count > 0) {
    const int waved = std::max(m.waves[0], m.waves[1]);
    verdict.require(std::abs(waved - clause.count) <= 1,
                    std::to_string(waved) + " waves, expected " + std::to_string(clause.count));
  }
}

// Raising arms: the stated hands up, no waving.
void check_raise_arms(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const auto wanted =
      clause.side == Side::kNone ? std::array<bool, 2>{true, true} : hands_of(clause.side);
  for (int s = 0; s < 2; ++s) {
    const char* hand = s == 0 ? "left" : "right";
    if (clause.side == Side::kNone) continue;
    verdict.require(
        m.hand_raised[s] == wanted[static_cast<std::size_t>(s)],
        std::string("the ") + hand + " hand was " + (m.hand_raised[s] ? "" : "not ") + "raised");
  }
  verdict.require(m.hand_raised[0] || m.hand_raised[1], "no hand raised");
  verdict.require(m.waves[0] <= 1 && m.waves[1] <= 1, "waved");
  // Raised means well up: the wrist half an arm over its shoulder (a punch's guard, arms out
  // to the sides or reaching forward stay near shoulder height).
  for (int s = 0; s < 2; ++s) {
    const auto i = static_cast<std::size_t>(s);
    if (m.hand_raised[s] && (clause.side == Side::kNone || wanted[i]))
      verdict.require(m.arm.highest[i] >= 0.5, std::string("the ") + (s == 0 ? "left" : "right") +
                                                   " hand rose only " + number(m.arm.highest[i]) +
                                                   " arm over its shoulder");
  }
}

// Kicking: a foot swings forward while the other stays on the floor, the stated foot.
void check_kick(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const int kicker = m.kick_reach[0] > m.kick_reach[1] ? 0 : 1;
  verdict.require(m.kick_reach[kicker] > 0.25,
                  "no foot swung forward (reach " + number(m.kick_reach[kicker]) + " legs)");
  verdict.require(m.flights == 0, "jumped");
  verdict.require(m.foot_up_share[1 - kicker] < 0.2, "both feet were off the floor");
  if (clause.side != Side::kNone) {
    verdict.require(clause.side == (kicker == 0 ? Side::kLeft : Side::kRight),
                    "kicked with the " + std::string(kicker == 0 ? "left" : "right") + " foot");
  }
}

// Squatting: from standing the pelvis drops and comes back up, the knees stay off the floor,
// the hands stay off it (not a pick up), no step.
void check_squat(const MotionMeasurements& m, Verdict& verdict) {
  const int steps = m.lifts[0] + m.lifts[1];
  verdict.require(m.root_drop > 0.25, "pelvis dropped only " + number(m.root_drop));
  verdict.require(m.lowest_knee > 0.15, "a knee touched the floor");
  verdict.require(steps == 0, "stepped");
  verdict.require(m.trunk.start_root >= 0.85 && m.trunk.end_root >= 0.85,
                  "not from standing to standing (the root at " + number(m.trunk.start_root) +
                      " and " + number(m.trunk.end_root) + " of standing)");
  verdict.require(m.trunk.lowest_wrist >= 0.17,
                  "a hand went down to " + number(m.trunk.lowest_wrist) + " of the height");
}

// Kneeling: the pelvis drops and a knee reaches the floor.
void check_kneel(const MotionMeasurements& m, Verdict& verdict) {
  verdict.require(m.root_drop > 0.25, "pelvis dropped only " + number(m.root_drop));
  verdict.require(m.lowest_knee < 0.15,
                  "no knee near the floor (" + number(m.lowest_knee) + " legs)");
}

// Bowing: the torso tilts, less than a bend at the waist, the pelvis stays up, the hands do not
// reach out ahead and come up (not a pick up or a lift from a table), no step.
void check_bow(const MotionMeasurements& m, Verdict& verdict) {
  const int steps = m.lifts[0] + m.lifts[1];
  verdict.require(m.torso_tilt_deg > 20, "torso tilted only " + number(m.torso_tilt_deg) + " deg");
  verdict.require(m.torso_tilt_deg < 70,
                  "torso tilted " + number(m.torso_tilt_deg) + " deg: a bend, not a bow");
  // A pick up or lift from a table reaches a hand well ahead at its height, then brings it up.
  verdict.require(m.trunk.table_reach < 0.25 || m.trunk.table_reach_after < 0.55,
                  "a hand reached " + number(m.trunk.table_reach) +
                      " of the height ahead of the hips and brought something up");
  verdict.require(m.root_drop < 0.15, "pelvis dropped " + number(m.root_drop));
  verdict.require(steps == 0, "stepped");
}

}  // namespace

CheckResult check_clause(const MotionMeasurements& m, const Clause& clause,
                         const BodyEstimate& body, const ShownParts& shown) {
  Verdict verdict(clause);
  const double scale = body.leg_mm / 860.0;  // distances are for an 860 mm leg
  switch (clause.action) {
    case Action::kStand: check_stand(m, scale, verdict); break;
    case Action::kWalk:
    case Action::kJog:
    case Action::kRun: check_locomotion(m, clause, scale, verdict); break;
    case Action::kTurn: check_turn(m, clause, scale, verdict); break;
    case Action::kCircle: check_circle(m, clause, scale, verdict); break;
    case Action::kJump: check_jump(m, clause, scale, verdict); break;
    case Action::kHop: check_hop(m, clause, verdict); break;
    case Action::kWave: check_wave(m, clause, verdict); break;
    case Action::kRaiseArms: check_raise_arms(m, clause, verdict); break;
    case Action::kKick: check_kick(m, clause, verdict); break;
    case Action::kSquat: check_squat(m, verdict); break;
    case Action::kKneel: check_kneel(m, verdict); break;
    case Action::kBow: check_bow(m, verdict); break;
    default:  // the arm, head and trunk actions (checks.hpp)
      if (is_trunk_action(clause.action)) check_trunk_action(m, clause, shown, verdict);
      if (is_arm_or_head_action(clause.action)) check_arm_action(m, clause, body, shown, verdict);
      break;
  }
  if (clause.duration_s > 0) {
    const double lasted = clause_duration_s(m, clause.action);
    verdict.require(
        duration_matches(lasted, clause.duration_s),
        "lasted " + number(lasted) + " s, expected " + number(clause.duration_s) + " s");
  }
  return verdict.result();
}

int shortest_clause_frames(const Motion& motion) {
  return std::max(2, static_cast<int>(std::lround(kShortestClauseSeconds * motion.fps())));
}

namespace {

// The accepted splits of one motion into parts, searched from the last part back: a part's
// range is measured and judged only once, and only where the parts after it can be accepted.
class SplitSearch {
 public:
  using Accept = std::function<bool(std::size_t, const MotionMeasurements&)>;
  using Visit =
      std::function<bool(const std::vector<int>&, const std::vector<const MotionMeasurements*>&)>;

  SplitSearch(const MotionMeasurer& measurer, std::size_t parts, const Accept& accept)
      : measurer_(measurer),
        parts_(parts),
        accept_(accept),
        frames_(measurer.motion().frame_count()),
        shortest_(shortest_clause_frames(measurer.motion())) {}

  // Visits the accepted splits in order of their first part's end, then the second's...;
  // false if `visit` asked to stop.
  bool run(const Visit& visit) {
    std::vector<int> begins;
    std::vector<const MotionMeasurements*> measured;
    return walk(0, 0, begins, measured, visit);
  }

 private:
  struct Judged {
    MotionMeasurements measured;
    bool accepted = false;
  };

  const Judged& judge(std::size_t part, int begin, int end) {
    const auto key = std::make_tuple(part, begin, end);
    auto found = judged_.find(key);
    if (found == judged_.end()) {
      Judged judged;
      judged.measured = measurer_.measure(begin, end);
      judged.accepted = accept_(part, judged.measured);
      found = judged_.emplace(key, std::move(judged)).first;
    }
    return found->second;
  }

  // The last frame + 1 that part `part` starting at `begin` may end at.
  int latest_end(std::size_t part) const {
    return frames_ - static_cast<int>(parts_ - 1 - part) * shortest_;
  }

  // Whether parts part.. can be accepted on [begin, frames).
  bool feasible(std::size_t part, int begin) {
    if (part + 1 == parts_) return judge(part, begin, frames_).accepted;
    const auto key = std::make_pair(part, begin);
    if (const auto found = feasible_.find(key); found != feasible_.end()) return found->second;
    bool any = false;
    for (int end = begin + shortest_; end <= latest_end(part) && !any; ++end)
      any = feasible(part + 1, end) && judge(part, begin, end).accepted;
    feasible_.emplace(key, any);
    return any;
  }

  bool walk(std::size_t part, int begin, std::vector<int>& begins,
            std::vector<const MotionMeasurements*>& measured, const Visit& visit) {
    begins.push_back(begin);
    bool go_on = true;
    if (part + 1 == parts_) {
      const Judged& last = judge(part, begin, frames_);
      if (last.accepted) {
        measured.push_back(&last.measured);
        go_on = visit(begins, measured);
        measured.pop_back();
      }
    } else {
      for (int end = begin + shortest_; end <= latest_end(part) && go_on; ++end) {
        if (!feasible(part + 1, end)) continue;
        const Judged& here = judge(part, begin, end);
        if (!here.accepted) continue;
        measured.push_back(&here.measured);
        go_on = walk(part + 1, end, begins, measured, visit);
        measured.pop_back();
      }
    }
    begins.pop_back();
    return go_on;
  }

  const MotionMeasurer& measurer_;
  std::size_t parts_;
  const Accept& accept_;
  int frames_;
  int shortest_;
  std::map<std::tuple<std::size_t, int, int>, Judged> judged_;
  std::map<std::pair<std::size_t, int>, bool> feasible_;
};

}  // namespace

void for_each_accepted_split(
    const MotionMeasurer& measurer, std::size_t parts,
    const std::function<bool(std::size_t part, const MotionMeasurements&)>& accept,
    const std::function<bool(const std::vector<int>& begins,
                             const std::vector<const MotionMeasurements*>& measured)>& visit) {
  if (parts == 0) return;
  if (parts > 1 && measurer.motion().frame_count() <
                       static_cast<int>(parts) * shortest_clause_frames(measurer.motion()))
    return;
  SplitSearch search(measurer, parts, accept);
  search.run(visit);
}

CheckResult check_meaning(const Motion& motion, const Meaning& stated, const ShownParts& shown) {
  const Meaning meaning = with_stand_up_sources(stated);  // "kneel; stand up": from the knees
  const MotionMeasurer measurer(motion);
  const std::size_t parts = meaning.clauses.size();
  if (parts == 1) {
    return check_clause(measurer.measure(0, motion.frame_count()), meaning.clauses.front(),
                        measurer.body(), shown);
  }
  if (parts == 0 || parts > kMaxClauses)
    return {false, "the checker takes 1 to " + std::to_string(kMaxClauses) + " clauses"};
  // Why the clause that got furthest failed, for the report.
  std::size_t furthest = 0;
  std::string furthest_reason;
  const auto accept = [&](std::size_t part, const MotionMeasurements& measured) {
    const CheckResult result =
        check_clause(measured, meaning.clauses[part], measurer.body(), shown);
    // The last judged range of the furthest part: the one that starts latest, so the least
    // mixed with the clauses before it.
    if (!result.satisfied && (furthest_reason.empty() || part >= furthest)) {
      furthest = part;
      furthest_reason = "clause " + std::to_string(part + 1) + " " + result.reason;
    }
    return result.satisfied;
  };
  bool satisfied = false;
  for_each_accepted_split(
      measurer, parts, accept,
      [&](const std::vector<int>&, const std::vector<const MotionMeasurements*>&) {
        satisfied = true;
        return false;
      });
  if (satisfied) return {true, ""};
  if (furthest_reason.empty())
    furthest_reason = "motion too short for " + std::to_string(parts) + " clauses";
  return {false, furthest_reason};
}

}  // namespace jl2p
