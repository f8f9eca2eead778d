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
};

struct BodyEstimate {
  double leg_mm = 0;            // thigh + shin
  double standing_root_mm = 0;  // root height when standing straight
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

struct CheckResult {
  bool satisfied = false;
  std::string reason;  // what failed, e.g. "clause 1 (turn): turned -88 deg, expected left"
};

// One clause over [begin, end).
CheckResult check_clause(const MotionMeasurements& measured, const Clause& clause,
                         const BodyEstimate& body);
// The whole meaning: one clause over the whole motion; two or three clauses over some split of
// it into consecutive parts, each at least kShortestClauseSeconds long (every split is tried).
CheckResult check_meaning(const Motion& motion, const Meaning& meaning);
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
