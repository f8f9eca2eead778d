// A small procedural animation system for the KIT skeleton: root path, footsteps with
// two-bone leg IK and swing arcs, arm swing, torso bob and lean, and the non-locomotion actions
// of the motion-language corpus (jump, hop, wave, raise arms, kick, squat, kneel, bow, stand;
// the arm and head actions of arm_actions.cpp; the trunk actions and the seated posture of
// body_actions.cpp). A clause starts and ends at the rest pose of its posture: standing, seated
// from a sit to a stand up, kneeling from a kneel to the stand up after it, or (only before a
// first stand up from=floor) lying face down (Posture, clause_defaults.hpp).
//
// Every motion is kinematically plausible by construction: bone lengths are constant (each
// joint is its parent plus a rotated constant offset; the pelvis and the torso are rigid, as
// in the MMM model), stance feet do not slide, and feet never go below the floor (y = 0).
// Units: mm, seconds, y up; the body starts facing +Z with its left on +X at the origin.
#pragma once

#include <map>
#include <random>
#include <string>
#include <vector>

#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/data/meaning.hpp"
#include "jl2p/motion/motion.hpp"

namespace jl2p {

// Proportions of one synthetic subject; lengths in mm.
struct BodyShape {
  double height = 1750;
  double pelvis_to_waist = 0, waist_to_chest = 0, chest_to_neck = 0, neck_to_head = 0;
  double shoulder_height = 0, shoulder_half_width = 0;  // shoulder joints from BT
  double upper_arm = 0, forearm = 0;
  double hip_half_width = 0, thigh = 0, shin = 0, ankle_height = 0;
  double foot_scale = 0;  // scales the MMM foot offsets (ankle -> metatarsal -> toe)
};

// Winter's anthropometric proportions of `height_mm` with each segment jittered by up to
// +-`jitter` (relative), so that no two subjects share a skeleton.
BodyShape make_body(double height_mm, std::mt19937_64& rng, double jitter = 0.04);

// Continuous parameters the animation drew for each clause (for tests and the checker's
// tuning): speed in mm/s, steps or repetitions actually made, turn angle in degrees (signed,
// + = to the left), the frame range of the clause.
struct ClauseRealisation {
  double speed_mm_per_s = 0;
  int repetitions = 0;
  double turn_deg = 0;
  int first_frame = 0;
  int end_frame = 0;  // one past the last
};

struct ProceduralMotion {
  Motion motion;  // labels() hold the clause index of each frame ("0", "1") or "idle"
  std::vector<ClauseRealisation> clauses;
};

// How much of what a sentence cannot state varies between motions of one meaning: the idles'
// lengths, when the first step starts and which foot leads, step rate and lift, a wave's rate,
// phase and amplitude, jump heights, how deep a squat goes, which knee goes down, and so on.
//   kVaried     drawn at random (the corpus default: people differ)
//   kCanonical  the middle of each range and the first of each choice, so that a meaning and
//               a subject make one motion; what a sentence leaves open that the checker judges
//               (a count or a speed not stated) is still drawn at random.
// A deterministic sentence -> motion model can only learn the average of what varies (see
// bench/following_ceiling.cpp); kCanonical takes that ambiguity out of the data.
enum class Variation { kVaried, kCanonical };
// "varied" and "canonical", for command-line options.
const std::map<std::string, Variation>& variation_names();

// Animates every clause of `meaning` one after the other (each starts and ends at the rest
// pose of its posture: standing, or seated from a sit to a stand up), with short idles before,
// between and after except inside a stated time (idles_in_gap). Unstated attributes are chosen
// at random (e.g. a walk without a speed gets a normal pace, without a count 3-8 steps).
// std::invalid_argument for a clause the animator cannot realise (e.g. a turn of 45 degrees)
// or a sequence its postures do not allow (posture_problem).
ProceduralMotion animate(const Meaning& meaning, const BodyShape& body, double fps,
                         std::mt19937_64& rng, Variation variation = Variation::kVaried);

}  // namespace jl2p
