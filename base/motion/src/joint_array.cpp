#include "jl2p/motion/joint_array.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "jl2p/motion/mmm.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

constexpr std::size_t kSmplJointCount = 22;

// For each KIT joint, the two SMPL joints whose mean is it (the same one twice but for the
// metatarsals).
constexpr std::array<std::array<std::size_t, 2>, kit::kJointCount> kSmplOfKit = {{
    {0, 0},    // root: pelvis
    {3, 3},    // BP: spine1
    {9, 9},    // BT: spine3
    {12, 12},  // BLN: neck
    {15, 15},  // BUN: head
    {16, 16},  // LS
    {18, 18},  // LE
    {20, 20},  // LW
    {17, 17},  // RS
    {19, 19},  // RE
    {21, 21},  // RW
    {1, 1},    // LH
    {4, 4},    // LK
    {7, 7},    // LA
    {7, 10},   // LMrot: midway between the ankle and the foot
    {10, 10},  // LF
    {2, 2},    // RH
    {5, 5},    // RK
    {8, 8},    // RA
    {8, 11},   // RMrot
    {11, 11},  // RF
}};

void check_positive(double value, const char* what, const std::string& source) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(source,
                     std::string(what) + " must be a positive number, got " + format_number(value));
  }
}

}  // namespace

Motion motion_from_joint_array(const NpyArray& array, const std::string& source,
                               const JointArrayOptions& options) {
  const auto& shape = array.shape;
  const bool joint_array =
      shape.size() == 3 && shape[0] >= 1 && shape[2] == 3 &&
      (shape[1] == kSmplJointCount || shape[1] == static_cast<std::size_t>(kit::kJointCount));
  // Motion counts frames in an int; the data (checked against the shape) bounds it long before.
  if (!joint_array || shape[0] > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    std::string text;
    for (const std::size_t d : shape) text += (text.empty() ? "" : ", ") + std::to_string(d);
    throw InputError(source, "array of shape (" + text +
                                 ") is not a joint array (expected frames x 22 x 3 for "
                                 "HumanML3D's SMPL joints or frames x 21 x 3 for KIT's)");
  }
  const bool smpl = shape[1] == kSmplJointCount;
  const double fps = options.fps != 0.0 ? options.fps : smpl ? kHumanMl3dFps : kKitMlFps;
  check_positive(fps, "frame rate", source);
  const std::size_t frames = shape[0], joints = shape[1];
  const auto value = [&](std::size_t f, std::size_t j, int axis) {
    return array.values[(f * joints + j) * 3 + static_cast<std::size_t>(axis)];
  };
  double mm_per_unit = options.mm_per_unit;
  if (mm_per_unit == 0.0) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (std::size_t j = 0; j < joints; ++j) {
      low = std::min(low, value(0, j, 1));
      high = std::max(high, value(0, j, 1));
    }
    mm_per_unit = high - low < 10.0 ? 1000.0 : 1.0;
  }
  check_positive(mm_per_unit, "millimetres per unit", source);
  Motion motion(static_cast<int>(frames), fps);
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t k = 0; k < static_cast<std::size_t>(kit::kJointCount); ++k) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int a = 0; a < 3; ++a) {
        p[a] = smpl ? (value(f, kSmplOfKit[k][0], a) + value(f, kSmplOfKit[k][1], a)) / 2
                    : value(f, k, a);
      }
      motion.set_joint(static_cast<int>(f), static_cast<int>(k), p * mm_per_unit);
    }
  }
  face_forward_at_frame_zero(motion);
  motion.validate(source);
  return motion;
}

}  // namespace jl2p
