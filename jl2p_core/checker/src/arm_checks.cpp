// The measures and checks of point, reach, wipe, throw, punch, clap, stretch, nod and look
// (checks.hpp). The hands are placed from their shoulders and the head from the spine, in the
// hips' facing frame, so a seated body's gestures are judged as a standing one's.
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "checks.hpp"
#include "jl2p/data/clause_defaults.hpp"

namespace jl2p::checks {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::array<int, 2> kShoulderJoints = {kit::kLS, kit::kRS};
constexpr std::array<int, 2> kElbowJoints = {kit::kLE, kit::kRE};
constexpr std::array<int, 2> kWristJoints = {kit::kLW, kit::kRW};
constexpr std::array<double, 2> kSideSign = {1.0, -1.0};  // left on +X
constexpr const char* kArmNames[2] = {"left", "right"};

// Where a pointing arm points, hips' facing frame (x left, y up, z forward), in the order of
// ArmMeasurements::pointing_s: forward, left, right, up, down.
const std::array<Vec3, ArmMeasurements::kPointings>& pointing_directions() {
  static const std::array<Vec3, ArmMeasurements::kPointings> directions = {
      Vec3(0, 0.05, 1).normalized(), Vec3(1, 0, 0.15).normalized(), Vec3(-1, 0, 0.15).normalized(),
      Vec3(0, 1, 0.2).normalized(), Vec3(0, -0.7, 0.7).normalized()};
  return directions;
}
// How near (deg) a pointing arm is to each: down only 25, as it is 45 deg from both the hanging
// arm and forward.
constexpr std::array<double, ArmMeasurements::kPointings> kPointingCone = {40, 40, 40, 40, 25};
// Their cosines (a pointing arm's direction has at least this dot product with the direction).
const std::array<double, ArmMeasurements::kPointings>& pointing_cone_cosines() {
  static const std::array<double, ArmMeasurements::kPointings> cosines = [] {
    std::array<double, ArmMeasurements::kPointings> c{};
    for (std::size_t d = 0; d < c.size(); ++d) c[d] = std::cos(kPointingCone[d] * kDeg);
    return c;
  }();
  return cosines;
}
// A pointing arm is held still: its wrist moves slower than this from its shoulder, mm/s.
constexpr double kSteadyMmPerS = 600;
// The index of `direction` among them, -1 for another.
int pointing_index(Direction direction) {
  switch (direction) {
    case Direction::kForward: return 0;
    case Direction::kLeft: return 1;
    case Direction::kRight: return 2;
    case Direction::kUp: return 3;
    case Direction::kDown: return 4;
    default: return -1;
  }
}

// The angle (rad) from `from` to `to` about the vertical, + = to the left.
double yaw_between(const Vec3& from, const Vec3& to) {
  return std::atan2(from.z() * to.x() - from.x() * to.z(), from.x() * to.x() + from.z() * to.z());
}

// One frame as the arm measures see it.
struct ArmFrame {
  Vec3 left, forward;            // the hips' facing frame, horizontal unit vectors
  Vec3 hip_line;                 // LH - RH
  std::array<Vec3, 2> place;     // each wrist from its shoulder, facing frame, arm lengths
  std::array<bool, 2> straight;  // shoulder to wrist >= 0.9 of the arm's bones
  std::array<Vec3, 2> wrist;     // world, mm
  double head_y = 0;             // BUN's height, mm
  double lower_ankle = 0;        // the lower ankle's height, mm
  double root = 0;               // the root's height, mm
  double chest_ahead = 0;        // BT along the facing, mm
  double hips_ahead = 0;         // the hips' midpoint along the facing, mm
  double pitch_deg = 0;          // the head's pitch, + = forward
  double shoulder_yaw_deg = 0;   // the shoulder line's yaw over the hip line's, + = left
  double upright = 1;            // the cosine of BP -> BLN's tilt from vertical
};

// The head's pitch at `frame`: BLN -> BUN from BP -> BLN about the shoulders' left-right axis,
// rad, + = forward.
double head_pitch(const Motion& motion, int frame) {
  const Vec3 spine = (motion.joint(frame, kit::kBLN) - motion.joint(frame, kit::kBP)).normalized();
  const Vec3 neck = (motion.joint(frame, kit::kBUN) - motion.joint(frame, kit::kBLN)).normalized();
  Vec3 across = motion.joint(frame, kit::kLS) - motion.joint(frame, kit::kRS);
  across = (across - across.dot(spine) * spine).normalized();
  return std::atan2(spine.cross(neck).dot(across), spine.dot(neck));
}

ArmFrame arm_frame(const Motion& motion, int f, double arm_mm) {
  ArmFrame a;
  a.hip_line = motion.joint(f, kit::kLH) - motion.joint(f, kit::kRH);
  a.hip_line.y() = 0;
  a.left = a.hip_line.norm() > 1e-9 ? Vec3(a.hip_line.normalized()) : Vec3::UnitX();
  a.forward = a.left.cross(Vec3::UnitY());
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 shoulder = motion.joint(f, kShoulderJoints[i]);
    const Vec3 elbow = motion.joint(f, kElbowJoints[i]);
    a.wrist[i] = motion.joint(f, kWristJoints[i]);
    const Vec3 reach = a.wrist[i] - shoulder;
    a.place[i] = Vec3(reach.dot(a.left), reach.y(), reach.dot(a.forward)) / arm_mm;
    a.straight[i] = reach.norm() >= 0.9 * ((elbow - shoulder).norm() + (a.wrist[i] - elbow).norm());
  }
  a.head_y = motion.joint(f, kit::kBUN).y();
  a.lower_ankle = std::min(motion.joint(f, kit::kLA).y(), motion.joint(f, kit::kRA).y());
  a.root = motion.joint(f, kit::kRoot).y();
  a.chest_ahead = motion.joint(f, kit::kBT).dot(a.forward);
  a.hips_ahead = 0.5 * (motion.joint(f, kit::kLH) + motion.joint(f, kit::kRH)).dot(a.forward);
  a.pitch_deg = head_pitch(motion, f) / kDeg;
  Vec3 shoulder_line = motion.joint(f, kit::kLS) - motion.joint(f, kit::kRS);
  shoulder_line.y() = 0;
  a.shoulder_yaw_deg = yaw_between(a.hip_line, shoulder_line) / kDeg;
  const Vec3 spine = motion.joint(f, kit::kBLN) - motion.joint(f, kit::kBP);
  a.upright = std::clamp(spine.normalized().y(), -1.0, 1.0);
  return a;
}

// The longest run of consecutive frames a condition held.
struct Run {
  int current = 0, longest = 0;
  void step(bool on) {
    current = on ? current + 1 : 0;
    longest = std::max(longest, current);
  }
};

// What the arm measures gather over a range, frame by frame.
class ArmMeter {
 public:
  ArmMeter(const BodyEstimate& body, double fps, int frames) : body_(body), fps_(fps) {
    for (auto& places : places_) places.reserve(static_cast<std::size_t>(frames));
    pitch_.reserve(static_cast<std::size_t>(frames));
    m_.highest = {-10, -10};
    m_.hindmost = {10, 10};
    m_.windup_height = {-10, -10};
  }

  void add(const ArmFrame& a) {
    if (frames_ == 0) first_ = a;
    for (std::size_t i = 0; i < 2; ++i)
      steady_[i] = frames_ == 0 ||
                   (a.place[i] - previous_.place[i]).norm() * body_.arm_mm * fps_ < kSteadyMmPerS;
    add_places(a);
    add_reaches(a);
    add_throws(a);
    add_punches_and_claps(a);
    add_head(a);
    ++frames_;
    previous_ = a;
  }
  void finish(ArmMeasurements& arm) const;
  const std::vector<Vec3>& places(int side) const {
    return places_[static_cast<std::size_t>(side)];
  }
  int out_first(int side) const { return out_first_[static_cast<std::size_t>(side)]; }
  int out_last(int side) const { return out_last_[static_cast<std::size_t>(side)]; }

 private:
  void add_places(const ArmFrame& a);
  void add_reaches(const ArmFrame& a);
  void add_throws(const ArmFrame& a);
  void add_punches_and_claps(const ArmFrame& a);
  void add_head(const ArmFrame& a);

  const BodyEstimate& body_;
  double fps_;
  int frames_ = 0;
  ArmFrame first_, previous_;
  ArmMeasurements m_;                          // what is final as it is gathered
  std::array<bool, 2> steady_ = {true, true};  // the wrist still from its shoulder
  std::array<std::array<Run, ArmMeasurements::kPointings>, 2> pointing_{};
  std::array<std::array<double, ArmMeasurements::kPointings>, 2> nearest_ = {
      {{-1, -1, -1, -1, -1}, {-1, -1, -1, -1, -1}}};  // cosines
  std::array<Vec3, 2> low_ = {Vec3::Constant(1e300), Vec3::Constant(1e300)};
  std::array<Vec3, 2> high_ = {Vec3::Constant(-1e300), Vec3::Constant(-1e300)};
  std::array<Run, 2> forward_{}, up_{}, down_{};
  Run stretch_up_, stretch_out_, head_down_, head_up_;
  double lowest_ankle_ = 1e300, highest_ankle_ = -1e300;
  std::array<int, 2> out_first_ = {-1, -1}, out_last_ = {-1, -1}, out_frames_ = {0, 0};
  std::array<std::vector<Vec3>, 2> places_;
  std::array<bool, 2> behind_ = {false, false};  // a wind-up frame so far
  std::array<double, 2> behind_height_ = {-1e300, -1e300};
  std::array<bool, 2> punch_ready_ = {false, false};
  bool clap_ready_ = false;
  std::vector<double> pitch_;
  double least_upright_ = 1, most_upright_ = -1;
};

// Where each wrist is: pointing, how high and how far behind, the box it stays in, out ahead.
void ArmMeter::add_places(const ArmFrame& a) {
  const auto& directions = pointing_directions();
  const auto& cones = pointing_cone_cosines();
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 along = a.place[i].normalized();
    for (std::size_t d = 0; d < directions.size(); ++d) {
      const double cosine = along.dot(directions[d]);
      if (a.straight[i]) nearest_[i][d] = std::max(nearest_[i][d], cosine);
      pointing_[i][d].step(a.straight[i] && steady_[i] && cosine >= cones[d]);
    }
    m_.highest[i] = std::max(m_.highest[i], a.place[i].y());
    m_.hindmost[i] = std::min(m_.hindmost[i], a.place[i].z());
    low_[i] = low_[i].cwiseMin(a.place[i]);
    high_[i] = high_[i].cwiseMax(a.place[i]);
    if (a.place[i].z() >= 0.3 && a.place[i].y() <= 0.5) {  // out on a surface
      if (out_first_[i] < 0) out_first_[i] = frames_;
      out_last_[i] = frames_;
      ++out_frames_[i];
    }
    places_[i].push_back(a.place[i]);
  }
}

// Reaching forward, up and down, on the toes, stretching up and out.
void ArmMeter::add_reaches(const ArmFrame& a) {
  const double low = body_.standing_root_mm - body_.leg_mm + 0.7 * body_.leg_mm;
  std::array<bool, 2> up{}, out{};
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3& p = a.place[i];
    forward_[i].step(steady_[i] && p.z() >= 0.8 && std::abs(p.y()) <= 0.25);
    up[i] = a.wrist[i].y() > a.head_y;
    up_[i].step(steady_[i] && up[i]);
    down_[i].step(steady_[i] && a.wrist[i].y() <= low &&
                  a.wrist[i].dot(a.forward) - a.hips_ahead >= 0.5 * body_.arm_mm);
    out[i] = std::abs(p.y()) <= 0.2 && p.x() * kSideSign[i] >= 0.8;
  }
  stretch_up_.step(up[0] && up[1] && (a.wrist[0] - a.wrist[1]).norm() < 300);
  stretch_out_.step(out[0] && out[1]);
  lowest_ankle_ = std::min(lowest_ankle_, a.lower_ankle);
  highest_ankle_ = std::max(highest_ankle_, a.lower_ankle);
  m_.highest_root = std::max(m_.highest_root, a.root / body_.standing_root_mm);
}

// Throwing: each wrist's fastest forward step, the wind-up before it and its heights.
void ArmMeter::add_throws(const ArmFrame& a) {
  if (frames_ == 0) return;
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3& before = previous_.place[i];
    if (before.z() <= -0.3) {
      behind_[i] = true;
      behind_height_[i] = std::max(behind_height_[i], before.y());
    }
    const double speed = (a.wrist[i] - previous_.wrist[i]).dot(a.forward) * fps_;
    if (speed > m_.throw_speed[i]) {
      m_.throw_speed[i] = speed;
      m_.wound_up[i] = behind_[i];
      m_.windup_height[i] = behind_height_[i];
      m_.release_high[i] = std::max(before.y(), a.place[i].y());
      m_.release_low[i] = std::min(before.y(), a.place[i].y());
    }
  }
}

// Punches (an arm shooting out from bent to straight ahead at shoulder height) and claps (the
// wrists coming together in front of the chest at about its height).
void ArmMeter::add_punches_and_claps(const ArmFrame& a) {
  bool in_front = true;
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3& p = a.place[i];
    const double away = p.norm();
    if (away < 0.6) punch_ready_[i] = true;
    if (punch_ready_[i] && away > 0.85 && p.z() >= 0.7 && std::abs(p.y()) <= 0.25) {
      ++m_.punches[i];
      punch_ready_[i] = false;
    }
    in_front = in_front && a.wrist[i].dot(a.forward) - a.chest_ahead >= 0.15 * body_.arm_mm &&
               p.y() >= -0.8 && p.y() <= 0.15;
  }
  const double apart = (a.wrist[0] - a.wrist[1]).norm();
  if (apart > 250) clap_ready_ = true;
  if (clap_ready_ && apart < 150 && in_front) {
    ++m_.claps;
    clap_ready_ = false;
  }
}

// The head's pitch, the shoulders' yaw over the hips, the hips' turn, the torso's tilt.
void ArmMeter::add_head(const ArmFrame& a) {
  pitch_.push_back(a.pitch_deg);
  head_down_.step(a.pitch_deg >= 15);
  head_up_.step(a.pitch_deg <= -15);
  m_.shoulder_yaw_left_deg = std::max(m_.shoulder_yaw_left_deg, a.shoulder_yaw_deg);
  m_.shoulder_yaw_right_deg = std::min(m_.shoulder_yaw_right_deg, a.shoulder_yaw_deg);
  m_.hip_turn_deg =
      std::max(m_.hip_turn_deg, std::abs(yaw_between(first_.hip_line, a.hip_line)) / kDeg);
  least_upright_ = std::min(least_upright_, a.upright);
  most_upright_ = std::max(most_upright_, a.upright);
}

void ArmMeter::finish(ArmMeasurements& arm) const {
  arm = m_;
  const auto seconds = [this](const Run& run) { return run.longest / fps_; };
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t d = 0; d < pointing_[i].size(); ++d) {
      arm.pointing_s[i][d] = seconds(pointing_[i][d]);
      arm.nearest_deg[i][d] = std::acos(nearest_[i][d]) / kDeg;
    }
    arm.excursion[i] = frames_ > 0 ? (high_[i] - low_[i]).norm() : 0.0;
    arm.reach_forward_s[i] = seconds(forward_[i]);
    arm.reach_up_s[i] = seconds(up_[i]);
    arm.reach_down_s[i] = seconds(down_[i]);
    const int span = out_last_[i] - out_first_[i] + 1;
    arm.out_s[i] = out_first_[i] >= 0 ? span / fps_ : 0.0;
    arm.out_share[i] = out_first_[i] >= 0 ? static_cast<double>(out_frames_[i]) / span : 0.0;
  }
  arm.heels_up_mm = frames_ > 0 ? highest_ankle_ - lowest_ankle_ : 0.0;
  arm.stretch_up_s = seconds(stretch_up_);
  arm.stretch_out_s = seconds(stretch_out_);
  arm.nods = (count_extremes(pitch_, 8) + 1) / 2;
  arm.head_down_s = seconds(head_down_);
  arm.head_up_s = seconds(head_up_);
  arm.tilt_change_deg =
      frames_ > 0 ? (std::acos(least_upright_) - std::acos(most_upright_)) / kDeg : 0.0;
}

// The longest time (s) `places` (arm lengths) stay still (slower than 0.1 m/s) over
// (first, last].
double longest_still_s(const std::vector<Vec3>& places, int first, int last, double fps,
                       double arm_mm) {
  Run still;
  for (int f = first + 1; f <= last; ++f)
    still.step(
        (places[static_cast<std::size_t>(f)] - places[static_cast<std::size_t>(f - 1)]).norm() *
            arm_mm * fps <
        100);
  return still.longest / fps;
}

// The wiping wrist's path over the frames it is out: how long it stays still, its principal
// axes (over the frames 0.3 s in from either end, past the reach out and back) and its cycles.
void measure_wipe(const ArmMeter& meter, double fps, double arm_mm, ArmMeasurements& arm) {
  arm.wiping_arm = arm.out_s[0] > arm.out_s[1] ? 0 : 1;
  if (arm.out_s[static_cast<std::size_t>(arm.wiping_arm)] <= 0) {
    arm.wiping_arm = -1;
    return;
  }
  const std::vector<Vec3>& places = meter.places(arm.wiping_arm);
  const int first = meter.out_first(arm.wiping_arm), last = meter.out_last(arm.wiping_arm);
  arm.wipe_still_s = longest_still_s(places, first, last, fps, arm_mm);
  const int trim = static_cast<int>(std::lround(0.3 * fps));
  const bool trimmed = last - first - 2 * trim >= 2;
  const int from = trimmed ? first + trim : first, to = trimmed ? last - trim : last;
  Vec3 mean = Vec3::Zero();
  for (int f = from; f <= to; ++f) mean += places[static_cast<std::size_t>(f)];
  mean /= to - from + 1;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int f = from; f <= to; ++f) {
    const Vec3 d = places[static_cast<std::size_t>(f)] - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance / (to - from + 1));
  const Eigen::Vector3d spread = solver.eigenvalues().cwiseMax(0).cwiseSqrt();  // ascending
  arm.wipe_spread = spread(2) > 1e-9 ? spread(1) / spread(2) : 0.0;
  arm.wipe_size = spread(2);
  // Strokes are counted side to side (a circle swings across as a line does), along the
  // main axis for a line that is not.
  const Vec3 main = solver.eigenvectors().col(2);
  const Vec3 axis =
      arm.wipe_spread <= 0.35 && std::abs(main.x()) < 0.7 ? main : Vec3(Vec3::UnitX());
  // Counted from the reach out to the reach back (0.6 s past the frames out, where the hand
  // comes from and goes to rest): n cycles turn 2n times, and once more as the hand leaves.
  const int reach = static_cast<int>(std::lround(0.6 * fps));
  const int count_to = std::min(static_cast<int>(places.size()) - 1, last + reach);
  std::vector<double> along;
  for (int f = std::max(0, first - reach); f <= count_to; ++f)
    along.push_back(places[static_cast<std::size_t>(f)].dot(axis));
  const double step = 0.7 * std::sqrt(std::max(0.0, axis.dot(covariance * axis)) / (to - from + 1));
  arm.wipe_strokes = count_extremes(along, step) / 2;
}

// ---- the checks ----

// A stated count made: exactly up to 4, within one above (`loose`: within one always).
void require_count(int made, int stated, const char* what, bool loose, Verdict& verdict) {
  if (stated <= 0) return;
  const int tolerance = loose || stated > 4 ? 1 : 0;
  verdict.require(std::abs(made - stated) <= tolerance,
                  std::to_string(made) + " " + what + ", expected " + std::to_string(stated));
}

// The arm a one-handed action was done with: the stated one, else the one `better` prefers.
template <typename Better>
int acting_arm(Side side, const Better& better) {
  if (side == Side::kLeft) return 0;
  if (side == Side::kRight) return 1;
  return better(0) >= better(1) ? 0 : 1;
}

// Pointing: a straight arm held >= 0.4 s within 40 deg of the direction, the torso upright,
// flat-footed, the other hand down (>= 0.3 arm below its shoulder) unless both point.
void check_point(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const Direction direction = clause.direction;  // stated (check_arm_action)
  const int d = pointing_index(direction);
  if (d < 0) {
    verdict.require(false, "no pointing " + std::string(direction_name(direction)));
    return;
  }
  const auto i = static_cast<std::size_t>(d);
  const auto held = [&](std::size_t s) { return m.arm.pointing_s[s][i]; };
  std::array<bool, 2> arms = hands_of(clause.side);
  if (clause.side == Side::kNone) arms[held(0) >= held(1) ? 0 : 1] = true;  // either
  for (std::size_t s = 0; s < 2; ++s) {
    const std::string hand = "the " + std::string(kArmNames[s]) + " ";
    if (arms[s]) {
      verdict.require(held(s) >= 0.4, hand + "arm pointed " + number(m.arm.nearest_deg[s][i]) +
                                          " deg from " + std::string(direction_name(direction)) +
                                          " at nearest, held " + number(held(s)) + " s within " +
                                          number(kPointingCone[i]) + " deg");
    } else {
      verdict.require(m.arm.highest[s] <= -0.3,
                      hand + "hand rose to " + number(m.arm.highest[s]) + " arm over its shoulder");
    }
  }
  verdict.require(m.torso_tilt_deg < 15, "the torso tilted " + number(m.torso_tilt_deg) + " deg");
  verdict.require(m.arm.heels_up_mm < 20,
                  "the heels rose " + number(m.arm.heels_up_mm) + " mm (a reach)");
}

// Reaching forward (ahead at shoulder height, leaning), up (above the head, on the toes unless
// seated) or down (low ahead, bent over), with the stated arm(s) only, >= 0.2 s. The lean, the
// bend and the toes only where the body shows them (`shown`).
void check_reach(const MotionMeasurements& m, const Clause& clause, const BodyEstimate& body,
                 const ShownParts& shown, Verdict& verdict) {
  const Direction direction = clause.direction;  // stated (check_arm_action)
  const std::array<double, 2>* held = direction == Direction::kForward ? &m.arm.reach_forward_s
                                      : direction == Direction::kUp    ? &m.arm.reach_up_s
                                      : direction == Direction::kDown  ? &m.arm.reach_down_s
                                                                       : nullptr;
  if (held == nullptr) {
    verdict.require(false, "no reaching " + std::string(direction_name(direction)));
    return;
  }
  const auto did = [&](std::size_t s) { return (*held)[s] >= 0.3; };
  verdict.require(did(0) || did(1), "no hand reached " + std::string(direction_name(direction)));
  if (clause.side != Side::kNone) {
    const std::array<bool, 2> arms = hands_of(clause.side);
    for (std::size_t s = 0; s < 2; ++s)
      verdict.require(did(s) == arms[s], "the " + std::string(kArmNames[s]) + " hand " +
                                             (did(s) ? "reached too" : "did not reach"));
  }
  if (direction == Direction::kForward && shown.trunk)
    verdict.require(m.torso_tilt_deg >= 10,
                    "leaned only " + number(m.torso_tilt_deg) + " deg into the reach");
  if (direction == Direction::kDown && shown.trunk)
    verdict.require(m.torso_tilt_deg >= 30,
                    "bent only " + number(m.torso_tilt_deg) + " deg reaching down");
  // Seated (the root 20% low all along) the heels stay down.
  if (direction == Direction::kUp && m.arm.highest_root >= 0.8 && shown.heels)
    verdict.require(m.arm.heels_up_mm >= 25 * body.leg_mm / 860,
                    "the heels rose only " + number(m.arm.heels_up_mm) + " mm");
}

// Stretching: both arms up together above the head, or out to the sides, >= 0.4 s.
void check_stretch(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const Direction direction = clause.direction;  // stated (check_arm_action)
  if (direction == Direction::kUp) {
    verdict.require(m.arm.stretch_up_s >= 0.4,
                    "both arms up together for " + number(m.arm.stretch_up_s) + " s");
  } else if (direction == Direction::kOut) {
    verdict.require(m.arm.stretch_out_s >= 0.4,
                    "both arms out to the sides for " + number(m.arm.stretch_out_s) + " s");
  } else {
    verdict.require(false, "no stretching " + std::string(direction_name(direction)));
  }
}

// Wiping: a hand out ahead >= 0.7 s, the other near rest, strokes along a line (back and
// forth, spread <= 0.2) or round (circles, spread >= 0.35), about the stated number.
void check_wipe(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const int arm = m.arm.wiping_arm;
  verdict.require(arm >= 0 && m.arm.out_s[static_cast<std::size_t>(arm)] >= 0.7,
                  "no hand out ahead for 0.7 s");
  if (arm < 0) return;
  const auto i = static_cast<std::size_t>(arm);
  verdict.require(m.arm.out_share[i] >= 0.5,
                  "the hand was out ahead " + number(m.arm.out_share[i]) + " of the time");
  verdict.require(m.arm.wipe_size >= 0.06,
                  "the hand's strokes spread only " + number(m.arm.wipe_size) + " arm");
  verdict.require(m.arm.wipe_still_s < 0.4,
                  "the hand held still " + number(m.arm.wipe_still_s) + " s out");
  if (clause.side == Side::kLeft || clause.side == Side::kRight)
    verdict.require(clause.side == (arm == 0 ? Side::kLeft : Side::kRight),
                    "wiped with the " + std::string(kArmNames[i]) + " hand");
  verdict.require(m.arm.excursion[1 - i] < 0.3, "the " + std::string(kArmNames[1 - i]) +
                                                    " hand moved " +
                                                    number(m.arm.excursion[1 - i]) + " arm too");
  if (clause.manner == Manner::kCircles)
    verdict.require(m.arm.wipe_spread >= 0.35,
                    "a path " + number(m.arm.wipe_spread) + " as wide as long, not circles");
  if (clause.manner == Manner::kBackAndForth)
    verdict.require(m.arm.wipe_spread <= 0.2,
                    "a path " + number(m.arm.wipe_spread) + " as wide as long, not a line");
  verdict.require(m.arm.wipe_strokes >= 1, "no stroke");
  require_count(m.arm.wipe_strokes, clause.count, "strokes", true, verdict);
}

// Throwing: a wrist's forward speed >= 2.5 m/s after a wind-up >= 0.3 arm behind its shoulder;
// overarm: wound up and released above the shoulder; underarm: below it all along.
void check_throw(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const ArmMeasurements& a = m.arm;
  const int arm =
      acting_arm(clause.side, [&](int s) { return a.throw_speed[static_cast<std::size_t>(s)]; });
  const auto i = static_cast<std::size_t>(arm);
  const std::string hand = "the " + std::string(kArmNames[i]) + " hand";
  verdict.require(a.throw_speed[i] >= 2500,
                  hand + " moved forward at only " + number(a.throw_speed[i] / 1000) + " m/s");
  verdict.require(a.throw_speed[i] >= a.throw_speed[1 - i], "threw with the other hand");
  verdict.require(a.wound_up[i], hand + " did not wind up behind the shoulder");
  if (clause.manner == Manner::kUnderarm) {
    verdict.require(a.windup_height[i] < 0 && a.release_high[i] < 0,
                    hand + " came over the shoulder (" +
                        number(std::max(a.windup_height[i], a.release_high[i])) + " arm above)");
  } else if (clause.manner == Manner::kOverarm) {
    verdict.require(
        a.windup_height[i] > 0 && a.release_high[i] > 0,
        hand + " stayed below the shoulder (" + number(a.release_high[i]) + " arm at the release)");
  }
}

// Punching: the stated arm(s) shooting out straight ahead, the count of them (both: each at
// least once), no wind-up behind the shoulder, no punch by the other arm.
void check_punch(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const ArmMeasurements& a = m.arm;
  const std::array<bool, 2> arms =
      clause.side == Side::kNone ? std::array<bool, 2>{true, true} : hands_of(clause.side);
  int made = 0;
  for (std::size_t s = 0; s < 2; ++s) {
    const std::string hand = "the " + std::string(kArmNames[s]) + " hand";
    if (arms[s]) {
      made += a.punches[s];
      if (clause.side == Side::kBoth && clause.count != 1)
        verdict.require(a.punches[s] >= 1, hand + " did not punch");
      verdict.require(a.hindmost[s] > -0.3,
                      hand + " swung " + number(-a.hindmost[s]) + " arm behind its shoulder");
    } else {
      verdict.require(a.punches[s] == 0, hand + " punched too");
    }
  }
  verdict.require(made >= 1, "no punch");
  require_count(made, clause.count, "punches", false, verdict);
}

// Nodding: cycles of the head's pitch, the torso and the arms still, the head not held down.
void check_nod(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const ArmMeasurements& a = m.arm;
  verdict.require(a.nods >= 1, "the head did not nod");
  require_count(a.nods, clause.count, "nods", false, verdict);
  verdict.require(a.tilt_change_deg < 8,
                  "the torso tilted by " + number(a.tilt_change_deg) + " deg");
  verdict.require(a.head_down_s < 0.4 && a.head_up_s < 0.4,
                  std::string("the head stayed ") + (a.head_down_s >= 0.4 ? "down" : "up"));
  verdict.require(std::max(a.excursion[0], a.excursion[1]) < 0.3, "the arms moved");
}

// Looking: the head >= 15 deg up or down for >= 0.4 s, or the shoulders turned >= 15 deg over
// the hips; the hips, the feet and the arms still.
void check_look(const MotionMeasurements& m, const Clause& clause, Verdict& verdict) {
  const ArmMeasurements& a = m.arm;
  const Direction direction = clause.direction;  // stated (check_arm_action)
  switch (direction) {
    case Direction::kUp:
      verdict.require(a.head_up_s >= 0.4, "the head was up for " + number(a.head_up_s) + " s");
      break;
    case Direction::kDown:
      verdict.require(a.head_down_s >= 0.4,
                      "the head was down for " + number(a.head_down_s) + " s");
      break;
    case Direction::kLeft:
      verdict.require(a.shoulder_yaw_left_deg >= 15,
                      "the shoulders turned " + number(a.shoulder_yaw_left_deg) + " deg left");
      break;
    case Direction::kRight:
      verdict.require(a.shoulder_yaw_right_deg <= -15,
                      "the shoulders turned " + number(-a.shoulder_yaw_right_deg) + " deg right");
      break;
    default: verdict.require(false, "no looking " + std::string(direction_name(direction)));
  }
  verdict.require(a.hip_turn_deg < 15, "the hips turned " + number(a.hip_turn_deg) + " deg");
  verdict.require(m.lifts[0] + m.lifts[1] == 0, "stepped");
  verdict.require(std::max(a.excursion[0], a.excursion[1]) < 0.3, "the arms moved");
}

}  // namespace

void measure_arms(const Motion& motion, int begin, int end, const BodyEstimate& body,
                  MotionMeasurements& m) {
  ArmMeter meter(body, motion.fps(), end - begin);
  for (int f = begin; f < end; ++f) meter.add(arm_frame(motion, f, body.arm_mm));
  meter.finish(m.arm);
  measure_wipe(meter, motion.fps(), body.arm_mm, m.arm);
}

namespace {

// The directions a clause of `action` may take (none for an action without one).
std::vector<Direction> directions_of(Action action) {
  switch (action) {
    case Action::kPoint:
      return {Direction::kForward, Direction::kLeft, Direction::kRight, Direction::kUp,
              Direction::kDown};
    case Action::kReach: return {Direction::kForward, Direction::kUp, Direction::kDown};
    case Action::kStretch: return {Direction::kUp, Direction::kOut};
    case Action::kLook:
      return {Direction::kLeft, Direction::kRight, Direction::kUp, Direction::kDown};
    default: return {};
  }
}

void check_stated_arm_action(const MotionMeasurements& m, const Clause& clause,
                             const BodyEstimate& body, const ShownParts& shown, Verdict& verdict);

}  // namespace

// A direction the clause does not state is not checked (meaning.hpp): any of the action's
// directions will do; when none does, the reason is the completed clause's (point forward,
// stretch up, look left).
void check_arm_action(const MotionMeasurements& m, const Clause& clause, const BodyEstimate& body,
                      const ShownParts& shown, Verdict& verdict) {
  const std::vector<Direction> directions = directions_of(clause.action);
  if (clause.direction != Direction::kNone || directions.empty()) {
    check_stated_arm_action(m, clause, body, shown, verdict);
    return;
  }
  for (const Direction direction : directions) {
    Clause stated = clause;
    stated.direction = direction;
    Verdict tried = verdict;
    check_stated_arm_action(m, stated, body, shown, tried);
    if (tried.result().satisfied) return;
  }
  check_stated_arm_action(m, completed_clause(clause), body, shown, verdict);
}

namespace {

void check_stated_arm_action(const MotionMeasurements& m, const Clause& clause,
                             const BodyEstimate& body, const ShownParts& shown, Verdict& verdict) {
  switch (clause.action) {
    case Action::kPoint: check_point(m, clause, verdict); break;
    case Action::kReach: check_reach(m, clause, body, shown, verdict); break;
    case Action::kWipe: check_wipe(m, clause, verdict); break;
    case Action::kThrow: check_throw(m, clause, verdict); break;
    case Action::kPunch: check_punch(m, clause, verdict); break;
    case Action::kClap:
      verdict.require(m.arm.claps >= 1, "no clap");
      require_count(m.arm.claps, clause.count, "claps", false, verdict);
      break;
    case Action::kStretch: check_stretch(m, clause, verdict); break;
    case Action::kNod: check_nod(m, clause, verdict); break;
    case Action::kLook: check_look(m, clause, verdict); break;
    default: verdict.require(false, "not an arm or head action");
  }
}

}  // namespace

double arm_action_duration_s(const MotionMeasurements& m, Action action) {
  switch (action) {
    case Action::kWipe: return m.arm.wiping_arm >= 0 ? m.arm.out_s[m.arm.wiping_arm] : 0.0;
    case Action::kStretch: return std::max(m.arm.stretch_up_s, m.arm.stretch_out_s);
    default: return 0;
  }
}

}  // namespace jl2p::checks
