// The meaning combinations a corpus can hold out of training, for the compositional test split:
// what the corpus leaves out (corpus/synth.hpp), the trainer keeps out of its mirror images, and
// the evaluation tallies apart.
#pragma once

#include <array>
#include <string_view>

#include "jl2p/data/meaning.hpp"

namespace jl2p {

// Meaning combinations held out of training for the compositional test split. Four are single
// clauses: jogging backward, running backward, hopping on the right leg, kicking with the left
// foot; one is an order of two clauses: a kick, then walking. Left-right mirroring of training
// motions could manufacture the hop and the kick but never the other three: training sees
// jogging and running only forward, and walking then kicking but never kicking then walking.
enum class HeldOutCombination { kJogBackward, kRunBackward, kHopRight, kKickLeft, kKickThenWalk };
inline constexpr std::array<HeldOutCombination, 5> kHeldOutCombinations = {
    HeldOutCombination::kJogBackward, HeldOutCombination::kRunBackward,
    HeldOutCombination::kHopRight, HeldOutCombination::kKickLeft,
    HeldOutCombination::kKickThenWalk};
// "jog backward", "run backward", "hop right", "kick left", "kick then walk".
std::string_view held_out_combination_name(HeldOutCombination combination);
// True if `meaning` shows `combination`: one of its clauses is it, or (kick then walk) a kick
// clause is followed by a walk clause.
bool shows_combination(const Meaning& meaning, HeldOutCombination combination);
// True if `meaning` shows any held-out combination; the corpus applies it to the full meaning,
// so that neither the text nor the motion of a training sample shows one.
bool is_held_out_combination(const Meaning& meaning);

}  // namespace jl2p
