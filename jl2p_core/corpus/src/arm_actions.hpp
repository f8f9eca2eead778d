// The animation of point, reach, wipe, throw, punch, clap, stretch, nod and look (animation.hpp's
// toolkit). Internal to jl2p_corpus.
#pragma once

#include <string>

#include "animation.hpp"

namespace jl2p::animation {

// Animates `clause` (one of these actions) at the end of the animator's timeline, its frames
// labelled `label`; the count it made (0 for an action without one).
int perform_arm_action(Animator& animator, const Clause& clause, const std::string& label);

}  // namespace jl2p::animation
