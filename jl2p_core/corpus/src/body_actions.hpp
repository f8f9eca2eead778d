// The animation of pick up, lift, bend, sit and stand up (animation.hpp's toolkit): a sit leaves
// the body seated until a stand up (the posture rules of a sequence: posture_problem in
// jl2p/data/clause_defaults.hpp). Internal to jl2p_corpus.
#pragma once

#include <string>

#include "animation.hpp"

namespace jl2p::animation {

// Animates `clause` (one of these actions) at the end of the animator's timeline, its frames
// labelled `label`; the count it made (0 for an action without one). A sit leaves the animator
// seated, a stand up standing; std::invalid_argument for a sit while seated or a stand up while
// standing.
int perform_trunk_action(Animator& animator, const Clause& clause, const std::string& label);

// Seats the animator's body (how it sits is drawn) with its root where it stands and its feet
// ahead, for a motion that starts seated (starts_seated).
void start_seated(Animator& animator);

}  // namespace jl2p::animation
