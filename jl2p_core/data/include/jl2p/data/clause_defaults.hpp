// What a clause means where its sentence leaves an attribute unsaid, and the walking speeds the
// corpus animates: facts the animation (corpus/), the motion plan (model/) and the checker
// (checker/) must agree on, so they live below all three.
#pragma once

#include <string>

#include "jl2p/data/meaning.hpp"

namespace jl2p {

// The clause as the corpus animates what it leaves unstated (corpus/procedural.hpp): locomotion
// forward at a normal pace, a turn to the left of 90 degrees, a full circle counterclockwise, a
// jump in place, a hop on and a wave and a kick with the right, both arms raised; pointing and
// reaching forward with the right hand, picking up from the floor, lifting from a table, wiping
// back and forth, throwing overarm and punching with the right, stretching up, looking left.
// Counts and durations stay as given (the animation draws a count it is not given).
Clause completed_clause(const Clause& stated);

// Postures: a sit leaves the body seated until a stand up; a kneel followed by a stand up stays
// on its knees until it (a kneel otherwise rises again by itself). A meaning that begins with
// stand_up begins kneeling if that stand up says from=knees, lying face down if from=floor, else
// seated; only a first stand up rises from lying. Seated, a body does
// only the arm and head actions (point, reach, wave, raise arms, clap, punch, stretch, nod,
// look) and stands up; kneeling, it only stands up; standing, it cannot stand up. An unstated
// stand up rises from the posture before it, a stand up from=knees only from kneeling; after a
// kneel, one said from the floor rises from the knees (with_stand_up_sources).
enum class Posture { kStanding, kSeated, kKneeling, kLying };
inline constexpr int kPostureCount = 4;
std::string_view posture_name(Posture posture);  // "standing", "seated", "kneeling", "lying"
bool can_be_done_seated(Action action);
Posture start_posture(const Meaning& meaning);
// Whether clause `c` of `meaning` is a kneel that stays down for the stand up after it.
bool kneels_until_stand_up(const Meaning& meaning, std::size_t c);
// `meaning` with the source of each stand up after a kneel said as that kneel gives it:
// from=knees, unstated or said from the floor (kneeling, the knees are on the floor); from a seat
// is what an unsaid one means anyway.
Meaning with_stand_up_sources(const Meaning& meaning);
// The first clause the posture before it does not allow, as a reason ("clause 2 (walk): not
// while seated: stand up first", "clause 1 (stand_up): already standing"); empty when every
// clause can be done (the stand ups' sources as with_stand_up_sources gives them). The animation
// refuses such a meaning, the corpus never draws one and the plan model refuses to play one.
std::string posture_problem(const Meaning& stated);

// Whether the corpus idles in gap `gap` of `meaning` (0: before the first clause, c: between
// clauses c - 1 and c, the clause count: after the last). It does not where the idle would lie
// inside a stated time: beside a standing clause of a stated length (it stands exactly that
// long), and after a sit of a stated length that ends the meaning (seated that long). The
// animation and the plan lay out their timelines by it.
bool idles_in_gap(const Meaning& meaning, std::size_t gap);

// Walking speeds the corpus uses, mm/s, by action and speed word (forward; backward and
// sideways use 70% and 35% of them). The checker's speed classes sit between these bands.
struct SpeedBand {
  double low, high;
};
SpeedBand locomotion_speed_band(Action action, Speed speed);
double direction_speed_factor(Direction direction);

}  // namespace jl2p
