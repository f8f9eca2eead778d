// The command-following checker: measures what a Motion does and decides whether it
// satisfies each clause of a Meaning. It sees only joint positions (any frame rate, mm, y up,
// floor at y = 0), so it judges generated motion, imported data and the corpus alike.
//
// Conventions: headings from the hips and shoulders; a turn to the body's left (towards +X
// when facing +Z) is positive and is counterclockwise seen from above. Thresholds sit between
// the bands the procedural corpus draws from (see locomotion_speed_band), scaled by the
// subject's leg length where a length is involved.
#pragma once

#include <string>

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
};

struct BodyEstimate {
  double leg_mm = 0;            // thigh + shin
  double standing_root_mm = 0;  // root height when standing straight
};

BodyEstimate estimate_body(const Motion& motion);
MotionMeasurements measure(const Motion& motion, int begin, int end, const BodyEstimate& body);

struct CheckResult {
  bool satisfied = false;
  std::string reason;  // what failed, e.g. "clause 1 (turn): turned -88 deg, expected left"
};

// One clause over [begin, end).
CheckResult check_clause(const MotionMeasurements& measured, const Clause& clause,
                         const BodyEstimate& body);
// The whole meaning: one clause over the whole motion; two clauses over some split of it
// (every split frame is tried, each part at least 0.4 s long).
CheckResult check_meaning(const Motion& motion, const Meaning& meaning);

// The split frames check_meaning tries for two clauses, [first, last] (first > last: none):
// clause 1 covers [0, split), clause 2 [split, frames).
struct ClauseSplitRange {
  int first = 0, last = -1;
};
ClauseSplitRange clause_split_range(const Motion& motion);

}  // namespace jl2p
