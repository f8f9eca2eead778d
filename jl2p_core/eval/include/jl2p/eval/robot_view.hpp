// The robot's motion seen as a person: what the command-following checker judges when it asks
// "did the robot do what was said" (`jl2p eval --robot`).
//
// Every solved frame's robot frames (forward kinematics) are mapped back through the mapping's
// targets to the KIT joints they follow, scaled to the person's size: an anchored position
// target puts its human joint at its human anchor + (robot frame - robot anchor - offset) /
// scale; a floor target puts it at the robot frame's place over the floor / body scale; a
// direction target puts its human joint along the robot's direction at the person's bone
// length. An elbow no target follows whose wrist a target places (the SO-100 follows the wrist
// alone) lies between the shoulder and the wrist with the person's bone lengths, as far out of
// their line as the bones need (straight when the two are an arm's length apart), on the side
// the person's elbow is on at that frame. Any other joint no target follows moves with its
// parent as it stood in the person's first frame (a fixed-base robot's legs stand still,
// whatever the person's did). Frames at the
// robot's timing (time-scaled motions last longer), in jl2p::Motion's conventions (mm, y up,
// facing +Z at frame 0).
#pragma once

#include "jl2p/checker/checker.hpp"
#include "jl2p/data/meaning.hpp"
#include "jl2p/motion/motion.hpp"
#include "jl2p/retarget/mapping.hpp"
#include "jl2p/retarget/retarget.hpp"

namespace jl2p {

// The person's proportions and first pose come from `result.human`.
Motion robot_motion_as_person(const Mapping& mapping, const RetargetResult& result);

// Whether the robot's mapping follows what the meaning's actions need (a target places the
// joint):
//   waves, raised arms, pointing, reaching, wiping, throwing, punching: the stated side's wrists
//     (both for a side left unstated), and for reaching down the spine too (it bends over);
//     clapping, stretching: both wrists; lifting: both wrists
//     and, from the floor (stated or not), the legs; picking up: either wrist and the spine and,
//     from the floor, the legs
//   walking, turning, circles: a root that moves over the floor
//   jumps, hops, kicks, squats, kneeling, sitting, standing up: "the legs", a root that moves
//     in height and both ankles
//   bows, bends: the spine (BT or BLN); nods, looking up or down: the head (BUN or BLN);
//     looking left or right: the shoulder line (LS or RS) or the chest (BT)
bool robot_can_show(const Mapping& mapping, const Meaning& meaning);

// What of a person the robot's motion shows, for the checks (checker.hpp): the trunk's lean
// where a target follows the spine (BT or BLN), the heels where the legs are followed as above.
ShownParts robot_shown_parts(const Mapping& mapping);

}  // namespace jl2p
