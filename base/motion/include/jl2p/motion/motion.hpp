// A motion of the KIT skeleton: frames x 21 joints x (x, y, z).
//
// Units and frame (everywhere in jl2p_core): millimetres, y up, the floor at y = 0, and at
// frame 0 the body faces +Z (as the JL2P features expect). Time of frame f is f / fps seconds.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/motion/skeleton.hpp"

namespace jl2p {

class Motion {
 public:
  // Row f holds frame f: joint j at columns 3j..3j+2 (x, y, z), millimetres.
  using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3 * kit::kJointCount, Eigen::RowMajor>;

  Motion() = default;
  Motion(int frame_count, double fps);  // all joints at the origin
  Motion(Positions positions, double fps);

  int frame_count() const { return static_cast<int>(positions_.rows()); }
  double fps() const { return fps_; }
  double duration_s() const { return frame_count() > 1 ? (frame_count() - 1) / fps_ : 0.0; }
  double time_s(int frame) const { return frame / fps_; }

  Eigen::Vector3d joint(int frame, int joint) const {
    return positions_.block<1, 3>(frame, 3 * joint).transpose();
  }
  void set_joint(int frame, int joint, const Eigen::Vector3d& position_mm) {
    positions_.block<1, 3>(frame, 3 * joint) = position_mm.transpose();
  }
  const Positions& positions() const { return positions_; }
  Positions& positions() { return positions_; }

  // Optional per-frame labels (e.g. the clause a frame belongs to): empty or one per frame.
  std::vector<std::string>& labels() { return labels_; }
  const std::vector<std::string>& labels() const { return labels_; }

  // What a motion can be: mocap runs at 30-480 fps, jl2p's corpora at 12.5; a person moves
  // within a few metres of the origin.
  static constexpr double kMinFps = 1.0;
  static constexpr double kMaxFps = 2000.0;
  static constexpr double kMaxCoordinateMm = 1e6;  // 1 km

  // InputError naming `source` if the motion has no frames, a frame rate outside [kMinFps,
  // kMaxFps], a coordinate that is NaN, infinite or beyond kMaxCoordinateMm (with its frame and
  // joint), or a label count that is neither 0 nor frame_count().
  void validate(std::string_view source) const;

 private:
  Positions positions_;
  double fps_ = 12.5;
  std::vector<std::string> labels_;
};

}  // namespace jl2p
