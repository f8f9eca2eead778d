// The animation of pick up, lift, bend, sit and stand up (animation.hpp's toolkit): a sit leaves
// the body seated until a stand up, and a stand up rises from a seat, the knees or the floor (the
// posture rules of a sequence: posture_problem in jl2p/data/clause_defaults.hpp). Internal to
// jl2p_corpus.
#pragma once

#include <string>

#include "animation.hpp"

namespace jl2p::animation {

// Animates `clause` (one of these actions) at the end of the animator's timeline, its frames
// labelled `label`; the count it made (0 for an action without one). A sit leaves the animator
// seated, a stand up standing (from the seat, the knees or the floor the animator rests on);
// std::invalid_argument for a sit while seated or a stand up while standing.
int perform_trunk_action(Animator& animator, const Clause& clause, const std::string& label);

// Puts the animator's body in `posture` (seated, kneeling or lying) for a motion that starts
// there (start_posture): seated (how it sits is drawn) with its root where it stands and its
// feet ahead, on one knee (which is drawn) over its feet, or lying face down with its root
// there, to rise onto a knee that is drawn.
void start_low(Animator& animator, Posture posture);

}  // namespace jl2p::animation
