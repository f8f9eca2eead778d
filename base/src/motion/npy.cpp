#include "jl2p/motion/npy.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "jl2p/motion/mmm.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

constexpr int kSmplJointCount = 22;

// For each KIT joint, the SMPL joints whose mean is it (one, or two for the metatarsals).
constexpr std::array<std::array<int, 2>, kit::kJointCount> kSmplOfKit = {{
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

struct NpyHeader {
  bool float64 = false;
  std::vector<std::size_t> shape;
  std::size_t data_offset = 0;
};

// The value of `key` in the header dict text ("'descr': '<f4', ..."), up to the next comma at
// depth 0 (a shape tuple keeps its commas).
std::string header_value(const std::string& dict, const std::string& key,
                         const std::string& source) {
  const std::size_t at = dict.find("'" + key + "'");
  if (at == std::string::npos) throw InputError(source, "the .npy header has no '" + key + "'");
  std::size_t start = dict.find(':', at);
  if (start == std::string::npos) throw InputError(source, "malformed .npy header");
  ++start;
  int depth = 0;
  std::size_t end = start;
  for (; end < dict.size(); ++end) {
    const char c = dict[end];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if ((c == ',' && depth == 0) || c == '}') break;
  }
  std::string value = dict.substr(start, end - start);
  const auto first = value.find_first_not_of(" ");
  const auto last = value.find_last_not_of(" ");
  return first == std::string::npos ? "" : value.substr(first, last - first + 1);
}

NpyHeader parse_header(std::string_view bytes, const std::string& source) {
  static constexpr char kMagic[] = "\x93NUMPY";
  if (bytes.size() < 10 || bytes.substr(0, 6) != std::string_view(kMagic, 6))
    throw InputError(source, "not a NumPy .npy file (no \\x93NUMPY magic)");
  const auto major = static_cast<unsigned char>(bytes[6]);
  std::size_t length = 0, offset = 0;
  if (major == 1) {
    length = static_cast<unsigned char>(bytes[8]) | static_cast<unsigned char>(bytes[9]) << 8;
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw InputError(source, "the .npy header is truncated");
    for (int i = 3; i >= 0; --i) length = length << 8 | static_cast<unsigned char>(bytes[8 + i]);
    offset = 12;
  } else {
    throw InputError(
        source, ".npy format version " + std::to_string(major) + " is not supported (1 to 3 are)");
  }
  if (bytes.size() < offset + length) throw InputError(source, "the .npy header is truncated");
  const std::string dict(bytes.substr(offset, length));
  NpyHeader header;
  header.data_offset = offset + length;
  const std::string descr = header_value(dict, "descr", source);
  if (descr == "'<f4'") {
    header.float64 = false;
  } else if (descr == "'<f8'") {
    header.float64 = true;
  } else {
    throw InputError(source, "dtype " + descr + " is not supported (expected '<f4' or '<f8')");
  }
  if (header_value(dict, "fortran_order", source) != "False")
    throw InputError(source, "a Fortran-order array is not supported (save it in C order)");
  const std::string shape = header_value(dict, "shape", source);
  std::size_t i = shape.find('(');
  while (i != std::string::npos && i < shape.size()) {
    const std::size_t digit = shape.find_first_of("0123456789", i);
    if (digit == std::string::npos) break;
    std::size_t end = digit;
    while (end < shape.size() && std::isdigit(static_cast<unsigned char>(shape[end]))) ++end;
    header.shape.push_back(std::stoul(shape.substr(digit, end - digit)));
    i = end;
  }
  return header;
}

}  // namespace

Motion parse_motion_npy(std::string_view bytes, const std::string& source, double fps) {
  const NpyHeader header = parse_header(bytes, source);
  const auto& shape = header.shape;
  if (shape.size() != 3 || shape[2] != 3 ||
      (shape[1] != kSmplJointCount && shape[1] != static_cast<std::size_t>(kit::kJointCount))) {
    std::string text;
    for (const std::size_t d : shape) text += (text.empty() ? "" : ", ") + std::to_string(d);
    throw InputError(source, "array of shape (" + text +
                                 ") is not a joint array (expected frames x 22 x 3 for "
                                 "HumanML3D's SMPL joints or frames x 21 x 3 for KIT's)");
  }
  const bool smpl = shape[1] == kSmplJointCount;
  if (fps == 0.0) fps = smpl ? kHumanMl3dFps : kKitMlFps;
  if (!(fps > 0.0) || !std::isfinite(fps))
    throw InputError(source, "frame rate must be a positive number, got " + format_number(fps));
  const std::size_t frames = shape[0], joints = shape[1];
  const std::size_t size = header.float64 ? 8 : 4;
  if (frames == 0) throw InputError(source, "the array has no frames");
  const std::size_t count = frames * joints * 3;
  if (bytes.size() - header.data_offset != count * size) {
    throw InputError(source, "holds " + std::to_string(bytes.size() - header.data_offset) +
                                 " data bytes, its shape needs " + std::to_string(count * size));
  }
  const char* data = bytes.data() + header.data_offset;
  const auto value = [&](std::size_t f, std::size_t j, int axis) {
    const std::size_t index = (f * joints + j) * 3 + static_cast<std::size_t>(axis);
    if (header.float64) {
      double v;
      std::memcpy(&v, data + index * 8, 8);
      return v;
    }
    float v;
    std::memcpy(&v, data + index * 4, 4);
    return static_cast<double>(v);
  };
  // Metres or millimetres, from the figure's height at frame 0.
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t j = 0; j < joints; ++j) {
    low = std::min(low, value(0, j, 1));
    high = std::max(high, value(0, j, 1));
  }
  const double mm_per_unit = high - low < 10.0 ? 1000.0 : 1.0;
  Motion motion(static_cast<int>(frames), fps);
  for (std::size_t f = 0; f < frames; ++f) {
    for (int k = 0; k < kit::kJointCount; ++k) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      if (smpl) {
        const auto& pair = kSmplOfKit[static_cast<std::size_t>(k)];
        for (const int s : pair) {
          for (int a = 0; a < 3; ++a) p[a] += value(f, static_cast<std::size_t>(s), a) / 2;
        }
      } else {
        for (int a = 0; a < 3; ++a) p[a] = value(f, static_cast<std::size_t>(k), a);
      }
      motion.set_joint(static_cast<int>(f), k, p * mm_per_unit);
    }
  }
  if (smpl) face_forward_at_frame_zero(motion);
  motion.validate(source);
  return motion;
}

}  // namespace jl2p
