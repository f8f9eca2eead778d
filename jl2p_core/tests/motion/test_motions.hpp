// Motions for tests: deterministic, every coordinate different and not round, so a format
// that drops digits or swaps joints/axes shows.
#pragma once

#include <cmath>

#include "jl2p/motion/motion.hpp"

namespace jl2p::testing {

// A body-shaped figure that sways and travels along +Z at ~1 m/s (mm, y up).
inline Motion make_swaying_motion(int frames, double fps) {
  Motion motion(frames, fps);
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    for (int j = 0; j < kit::kJointCount; ++j) {
      const double side = (j % 3) - 1.0;
      motion.set_joint(f, j,
                       {side * 150.0 + 20.0 * std::sin(2.1 * t + j) + 0.123456789 * j,
                        900.0 + 37.0 * j + 11.0 * std::cos(3.3 * t + 0.5 * j),
                        1000.0 * t + 13.0 * std::sin(1.7 * t + j) - 1.0 / 3.0});
    }
  }
  return motion;
}

}  // namespace jl2p::testing
