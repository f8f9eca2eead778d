#include "jl2p/motion/motion.hpp"

#include <cmath>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p {

Motion::Motion(int frame_count, double fps)
    : positions_(Positions::Zero(frame_count, 63)), fps_(fps) {}

Motion::Motion(Positions positions, double fps) : positions_(std::move(positions)), fps_(fps) {}

void Motion::validate(std::string_view source) const {
  const std::string where(source);
  if (frame_count() == 0) throw InputError(where, "motion has no frames");
  if (!(fps_ >= kMinFps && fps_ <= kMaxFps)) {
    throw InputError(where, "frame rate must be " + format_number(kMinFps) + " to " +
                                format_number(kMaxFps) + " frames per second, got " +
                                format_brief(fps_));
  }
  for (int f = 0; f < frame_count(); ++f) {
    for (int c = 0; c < positions_.cols(); ++c) {
      const double x = positions_(f, c);
      if (!(std::abs(x) <= kMaxCoordinateMm)) {
        throw InputError(where, "frame " + std::to_string(f) + ", joint " +
                                    std::string(kit::kJointNames[static_cast<std::size_t>(c / 3)]) +
                                    ": coordinate " +
                                    (std::isfinite(x) ? format_brief(x) + " mm is beyond 1 km"
                                                      : std::string("is not a finite number")));
      }
    }
  }
  if (!labels_.empty() && static_cast<int>(labels_.size()) != frame_count()) {
    throw InputError(where, std::to_string(labels_.size()) + " frame labels for " +
                                std::to_string(frame_count()) + " frames");
  }
}

}  // namespace jl2p
