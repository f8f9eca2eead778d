// The command-following checker: measures what a Motion does and decides whether it
// satisfies each clause of a Meaning. It sees only joint positions (any frame rate, mm, y up,
// floor at y = 0), so it judges generated motion, imported data and the corpus alike.
//
// Conventions: headings from the hips and shoulders; a turn to the body's left (towards +X
// when facing +Z) is positive and is counterclockwise seen from above. Thresholds sit between
// the bands the procedural corpus draws from (see locomotion_speed_band), scaled by the
// subject's leg length where a length is involved.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "jl2p/data/meaning.hpp"
#include "jl2p/motion/motion.hpp"

namespace jl2p {

// What the arms and head do in a range: pointing, reaching, wiping, throwing, punching,
// clapping, stretching, nodding, looking (measured and checked in arm_checks.cpp). Arrays are
// per arm (left, right). A wrist's place is taken from its shoulder in the hips' facing frame
// (x left, y up, z forward), in arm lengths (upper arm + forearm); times are the longest run
// of consecutive frames, s.
struct ArmMeasurements {
  static constexpr int kPointings = 5;  // forward, left, right, up, down
  // The arm straight (shoulder to wrist >= 0.9 arm) and still (the wrist slower than 0.6 m/s)
  // within 40 deg of each direction (25 of down); the nearest a straight arm came (deg).
  std::array<std::array<double, kPointings>, 2> pointing_s{};
  std::array<std::array<double, kPointings>, 2> nearest_deg{};
  std::array<double, 2> highest{};    // the wrist's highest height over its shoulder
  std::array<double, 2> hindmost{};   // the wrist's least ahead (negative: behind)
  std::array<double, 2> excursion{};  // the diagonal of the box the wrist's place stays in
  // Reaches, held still (the wrist slower than 0.6 m/s): ahead >= 0.8 at shoulder height
  // +-0.25; above the head point; low (at most 0.7 leg over the ankles' standing height) and
  // >= 0.5 arm ahead of the hips.
  std::array<double, 2> reach_forward_s{}, reach_up_s{}, reach_down_s{};
  double heels_up_mm = 0;   // the lower ankle's rise over its lowest in the range
  double highest_root = 0;  // the root's highest height, / the standing root height
  // Both wrists above the head point and within 0.3 m; both at shoulder height +-0.2 and
  // >= 0.8 out to their sides.
  double stretch_up_s = 0, stretch_out_s = 0;
  // Wiping: the first to the last frame with the wrist out on a surface (>= 0.3 arm ahead and
  // not above 0.5 arm), s, and the share of those frames it is out; of the arm out longest,
  // its path's spread along its main axis (PCA, arm lengths), the spread across it over along
  // it, its cycles side to side, and the longest it stays still out (slower than 0.1 m/s), s.
  std::array<double, 2> out_s{}, out_share{};
  int wiping_arm = -1;
  double wipe_size = 0, wipe_spread = 0, wipe_still_s = 0;
  int wipe_strokes = 0;
  // Throwing: the wrist's fastest forward speed (mm/s); whether it was >= 0.3 arm behind its
  // shoulder before that (the wind-up) and its highest height then; the higher and the lower
  // height of the two frames of the fastest step.
  std::array<double, 2> throw_speed{};
  std::array<bool, 2> wound_up{};
  std::array<double, 2> windup_height{}, release_high{}, release_low{};
  // Punches: the wrist from < 0.6 to > 0.85 arm from its shoulder, >= 0.7 ahead at shoulder
  // height +-0.25. Claps: the wrists from > 0.25 m to < 0.15 m apart, both ahead of the chest
  // between 0.8 arm below their shoulders and 0.15 above.
  std::array<int, 2> punches{};
  int claps = 0;
  // The head's pitch (BLN -> BUN from BP -> BLN, + = forward): its cycles of >= 8 deg, the
  // longest time it stayed >= 15 deg down and up.
  int nods = 0;
  double head_down_s = 0, head_up_s = 0;
  // The shoulder line's yaw over the hip line's (+ = left): most left and most right, deg;
  // the hip line's largest turn from the first frame, deg; the torso tilt's range, deg.
  double shoulder_yaw_left_deg = 0, shoulder_yaw_right_deg = 0;
  double hip_turn_deg = 0;
  double tilt_change_deg = 0;
};

// What the trunk and the legs do in a range beyond locomotion: picking up, lifting, bending,
// sitting, standing up (measured and checked in body_checks.cpp). Heights and distances are
// shares of the body's height, "ahead" along the facing direction from the hips' midpoint; root
// heights are shares of the standing root height.
struct TrunkMeasurements {
  double lowest_wrist = 0;       // the lowest height of either wrist
  double lowest_wrist_root = 0;  // the root's height at that frame
  double highest_wrist = 0;      // the highest height of either wrist
  double table_reach = 0;        // furthest ahead a wrist got at table height (0.35-0.55)
  double table_reach_after = 0;  // that wrist's highest height after that frame
  // Both wrists together (< 0.5 m apart) and ahead (>= 0.15): the lowest height of the higher
  // one before the highest height of the lower one, over the rise of most gain (0 and 0 if
  // they never were together ahead), and the torso's tilt at that lowest frame.
  double lift_low = 0, lift_high = 0, lift_low_tilt_deg = 0;
  double start_root = 0;    // the highest root in the range's first 10%
  double end_root = 0;      // the root at the range's last frame
  double end_tilt_deg = 0;  // the torso's tilt (BP -> BLN from vertical) there
};

// What one frame range [begin, end) of a motion does.
struct MotionMeasurements {
  double duration_s = 0;
  double forward_mm = 0, left_mm = 0;  // root travel in the facing frame of the first frame
  double distance_mm = 0;              // straight-line root travel
  double path_mm = 0;                  // root path length
  double speed_mm_per_s = 0;           // fastest travel over a 0.5 s window
  double turn_deg = 0;                 // signed heading change, + = left
  int lifts[2] = {0, 0};               // foot lifts (left, right)
  int flights = 0;                     // both feet off the floor together
  double foot_up_share[2] = {0, 0};    // share of frames each foot is off the floor
  bool hand_raised[2] = {false, false};
  int waves[2] = {0, 0};          // side-to-side cycles of each raised forearm
  double kick_reach[2] = {0, 0};  // ankle ahead of the hips while raised, / leg length
  double root_drop = 0;           // largest root lowering, / standing root height
  double lowest_knee = 0;         // lowest knee joint height / leg length
  double torso_tilt_deg = 0;      // largest tilt of BP -> BLN from vertical
  // How long each part of the body was busy, s (what Clause::duration_s measures):
  double stepping_s = 0;         // the first foot lift to the last landing
  double hand_up_s[2] = {0, 0};  // the first to the last frame with the wrist above the shoulder
  double lowered_s = 0;          // the pelvis more than half its largest drop below standing
  double bent_s = 0;             // the torso tilted more than half its largest tilt
  ArmMeasurements arm;
  TrunkMeasurements trunk;
};

struct BodyEstimate {
  double leg_mm = 0;            // thigh + shin
  double standing_root_mm = 0;  // root height when standing straight
  double arm_mm = 0;            // upper arm + forearm
  double height_mm = 0;         // the head point's height when standing straight
};

BodyEstimate estimate_body(const Motion& motion);
MotionMeasurements measure(const Motion& motion, int begin, int end, const BodyEstimate& body);

// Measures many ranges of one motion (the checker tries many splits): what does not depend on
// the range (the body, the feet's floor heights, the facing headings) is computed once. The
// motion must outlive it. InputError (Motion::validate) for an invalid motion.
class MotionMeasurer {
 public:
  explicit MotionMeasurer(const Motion& motion);
  const Motion& motion() const { return motion_; }
  const BodyEstimate& body() const { return body_; }
  MotionMeasurements measure(int begin, int end) const;

 private:
  const Motion& motion_;
  BodyEstimate body_;
  std::array<std::array<double, 3>, 2> floor_{};  // per foot, per foot joint: lowest height, mm
  std::vector<double> heading_;                   // per frame, unwrapped facing heading, rad
};

// How long `action` went on in a range (the measure of Clause::duration_s): the whole range for
// standing, stepping_s for locomotion, the longer hand_up_s for a wave or a raise, lowered_s
// for a squat or kneel, bent_s for a bow; 0 for an action that takes no duration.
double clause_duration_s(const MotionMeasurements& measured, Action action);
// Whether a measured duration is the stated one: within 10%.
bool duration_matches(double measured_s, double stated_s);

// What a motion's body can show. A person shows everything; a robot seen as a person
// (jl2p/eval/robot_view.hpp) only what its mapping follows, and a check then asks nothing of the
// parts the robot cannot move: a reach's lean forward or down, its rise on the toes, a lift's
// tilt of the torso. (What a check forbids, a lean while pointing, is still forbidden.)
struct ShownParts {
  bool trunk = true;  // the spine leans and bends
  bool heels = true;  // the feet rise on the toes
};

struct CheckResult {
  bool satisfied = false;
  std::string reason;  // what failed, e.g. "clause 1 (turn): turned -88 deg, expected left"
};

// One clause over [begin, end).
CheckResult check_clause(const MotionMeasurements& measured, const Clause& clause,
                         const BodyEstimate& body, const ShownParts& shown = {});
// The whole meaning: one clause over the whole motion; two or three clauses over some split of
// it into consecutive parts, each at least kShortestClauseSeconds long (every split is tried).
CheckResult check_meaning(const Motion& motion, const Meaning& meaning,
                          const ShownParts& shown = {});
inline constexpr double kShortestClauseSeconds = 0.4;

// The shortest part check_meaning gives a clause, frames.
int shortest_clause_frames(const Motion& motion);

// Calls visit(part_begins) for every split of the measurer's motion into `parts` consecutive
// parts (part k covers [begins[k], begins[k+1]), the last ends at the motion's end) such that
// part k passes accept(k, measurements of part k) for every k; `visit` returns false to stop.
// Parts are at least shortest_clause_frames long. What accept says about a range is asked once.
void for_each_accepted_split(
    const MotionMeasurer& measurer, std::size_t parts,
    const std::function<bool(std::size_t part, const MotionMeasurements&)>& accept,
    const std::function<bool(const std::vector<int>& begins,
                             const std::vector<const MotionMeasurements*>& measured)>& visit);

}  // namespace jl2p
