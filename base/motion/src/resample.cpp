#include "jl2p/motion/resample.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {

Motion resample(const Motion& motion, double target_fps) {
  motion.validate("resample input");
  if (!std::isfinite(target_fps) || target_fps <= 0) {
    throw InputError("resample", "target frame rate must be a positive number, got " +
                                     format_number(target_fps));
  }
  constexpr double kSlack_s = 1e-9;
  const int count =
      static_cast<int>(std::floor(motion.duration_s() * target_fps + kSlack_s * target_fps)) + 1;
  Motion out(count, target_fps);
  const bool labelled = !motion.labels().empty();
  if (labelled) out.labels().resize(static_cast<std::size_t>(count));
  const int last = motion.frame_count() - 1;
  for (int k = 0; k < count; ++k) {
    const double source_frame = k / target_fps * motion.fps();  // fractional source index
    const int before = std::min(last, static_cast<int>(std::floor(source_frame + 1e-9)));
    const int after = std::min(last, before + 1);
    const double weight = std::clamp(source_frame - before, 0.0, 1.0);
    out.positions().row(k) =
        (1.0 - weight) * motion.positions().row(before) + weight * motion.positions().row(after);
    if (labelled) {
      out.labels()[static_cast<std::size_t>(k)] =
          motion.labels()[static_cast<std::size_t>(weight < 0.5 ? before : after)];
    }
  }
  return out;
}

Motion subsample(const Motion& motion, int step) {
  if (step < 1)
    throw InputError("subsample", "step must be at least 1, got " + std::to_string(step));
  const int count = (motion.frame_count() + step - 1) / step;
  Motion out(count, motion.fps() / step);
  const bool labelled = !motion.labels().empty();
  for (int k = 0; k < count; ++k) {
    out.positions().row(k) = motion.positions().row(k * step);
    if (labelled) out.labels().push_back(motion.labels()[static_cast<std::size_t>(k * step)]);
  }
  return out;
}

}  // namespace jl2p
