// Changing the frame rate of a Motion.
#pragma once

#include "jl2p/motion/motion.hpp"

namespace jl2p {

// The motion at `target_fps`, same start time: frame k is at k / target_fps seconds, for every
// k with k / target_fps <= duration (1e-9 s slack), positions linearly interpolated between the
// two nearest source frames; each frame takes the label of the nearest source frame.
// InputError if target_fps is not a positive finite number or the motion is invalid.
Motion resample(const Motion& motion, double target_fps);

// Every `step`-th frame starting with frame 0, at fps / step: the authors' subsampling of
// 100 Hz KIT-ML (step 8 gives the paper's 12.5 Hz, step 12 the code's 8.33 Hz). Exact: no
// interpolation. InputError if step < 1.
Motion subsample(const Motion& motion, int step);

}  // namespace jl2p
