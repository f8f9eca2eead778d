// What a clause means where its sentence leaves an attribute unsaid, and the walking speeds the
// corpus animates: facts the animation (corpus/), the motion plan (model/) and the checker
// (checker/) must agree on, so they live below all three.
#pragma once

#include "jl2p/data/meaning.hpp"

namespace jl2p {

// The clause as the corpus animates what it leaves unstated (corpus/procedural.hpp): locomotion
// forward at a normal pace, a turn to the left of 90 degrees, a full circle counterclockwise, a
// jump in place, a hop on and a wave and a kick with the right, both arms raised. Counts and
// durations stay as given (the animation draws a count it is not given).
Clause completed_clause(const Clause& stated);

// Walking speeds the corpus uses, mm/s, by action and speed word (forward; backward and
// sideways use 70% and 35% of them). The checker's speed classes sit between these bands.
struct SpeedBand {
  double low, high;
};
SpeedBand locomotion_speed_band(Action action, Speed speed);
double direction_speed_factor(Direction direction);

}  // namespace jl2p
