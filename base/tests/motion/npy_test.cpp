// HumanML3D joint arrays: SMPL (22 joints, metres) and KIT (21 joints) arrays read as KIT
// motions; every malformed file is one error naming it.
#include "jl2p/motion/npy.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "jl2p/testing/input_error.hpp"

namespace jl2p {
namespace {

using ::testing::HasSubstr;

// A .npy file (format 1.0, C order) of `values` with `shape`, as numpy.save writes it.
std::string npy_bytes(const std::vector<double>& values, const std::string& shape, bool f8,
                      const std::string& order = "False") {
  std::string dict = "{'descr': '" + std::string(f8 ? "<f8" : "<f4") +
                     "', 'fortran_order': " + order + ", 'shape': (" + shape + "), }";
  while ((10 + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(dict.size() & 0xff);
  out += static_cast<char>(dict.size() >> 8);
  out += dict;
  for (const double v : values) {
    if (f8) {
      out.append(reinterpret_cast<const char*>(&v), 8);
    } else {
      const auto f = static_cast<float>(v);
      out.append(reinterpret_cast<const char*>(&f), 4);
    }
  }
  return out;
}

// A standing figure (metres) swaying its arms, in SMPL's 22-joint order: frames x 22 x 3.
std::vector<double> smpl_frames(int frames) {
  // pelvis, l/r hip, spine1, l/r knee, spine2, l/r ankle, spine3, l/r foot, neck, l/r collar,
  // head, l/r shoulder, l/r elbow, l/r wrist; x left, y up, z forward.
  const double rest[22][3] = {
      {0, 0.95, 0},       {0.09, 0.88, 0},     {-0.09, 0.88, 0}, {0, 1.05, 0},     {0.09, 0.5, 0},
      {-0.09, 0.5, 0},    {0, 1.18, 0},        {0.09, 0.08, 0},  {-0.09, 0.08, 0}, {0, 1.3, 0},
      {0.09, 0.02, 0.12}, {-0.09, 0.02, 0.12}, {0, 1.5, 0},      {0.07, 1.42, 0},  {-0.07, 1.42, 0},
      {0, 1.62, 0},       {0.18, 1.42, 0},     {-0.18, 1.42, 0}, {0.2, 1.15, 0},   {-0.2, 1.15, 0},
      {0.2, 0.9, 0.05},   {-0.2, 0.9, 0.05}};
  std::vector<double> out;
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < 22; ++j) {
      const double sway = (j >= 18) ? 0.1 * std::sin(f * 0.3) : 0.0;
      out.push_back(rest[j][0]);
      out.push_back(rest[j][1]);
      out.push_back(rest[j][2] + sway);
    }
  }
  return out;
}

TEST(Npy, SmplJointsBecomeKitJointsInMillimetresAt20Fps) {
  const auto values = smpl_frames(10);
  for (const bool f8 : {false, true}) {
    const Motion m = parse_motion_npy(npy_bytes(values, "10, 22, 3", f8), "walk.npy");
    EXPECT_EQ(m.frame_count(), 10);
    EXPECT_DOUBLE_EQ(m.fps(), kHumanMl3dFps);
    const double tolerance = f8 ? 1e-9 : 1e-3;  // float32 metres: 0.1 um
    // The figure already faces +Z at frame 0 with the root at the origin: positions stay.
    const auto at = [&](int f, int j) -> Eigen::Vector3d {
      const std::size_t i = (static_cast<std::size_t>(f) * 22 + static_cast<std::size_t>(j)) * 3;
      return Eigen::Vector3d(values[i], values[i + 1], values[i + 2]) * 1000.0;
    };
    for (int f = 0; f < 10; ++f) {
      EXPECT_LT((m.joint(f, kit::kRoot) - at(f, 0)).norm(), tolerance);
      EXPECT_LT((m.joint(f, kit::kBUN) - at(f, 15)).norm(), tolerance);
      EXPECT_LT((m.joint(f, kit::kRW) - at(f, 21)).norm(), tolerance);
      EXPECT_LT((m.joint(f, kit::kLS) - at(f, 16)).norm(), tolerance);
      EXPECT_LT((m.joint(f, kit::kLF) - at(f, 10)).norm(), tolerance);
      // The metatarsal midway between ankle and foot.
      EXPECT_LT((m.joint(f, kit::kLMrot) - (at(f, 7) + at(f, 10)) / 2).norm(), tolerance);
    }
  }
}

TEST(Npy, KitJointArraysKeepTheirOrderAndMillimetres) {
  std::vector<double> values;
  for (int f = 0; f < 3; ++f) {
    for (int j = 0; j < kit::kJointCount; ++j) {
      values.push_back(10.0 * j);
      values.push_back(100.0 * j + f);  // a 2 m figure in mm
      values.push_back(-5.0 * j);
    }
  }
  const Motion m = parse_motion_npy(npy_bytes(values, "3, 21, 3", true), "kit.npy", 25.0);
  EXPECT_DOUBLE_EQ(m.fps(), 25.0);
  EXPECT_EQ(m.joint(2, 20), Eigen::Vector3d(200.0, 2002.0, -100.0));
  EXPECT_DOUBLE_EQ(parse_motion_npy(npy_bytes(values, "3, 21, 3", true), "kit.npy").fps(),
                   kKitMlFps);
}

TEST(Npy, MalformedFilesAreOneErrorNamingTheFile) {
  const auto values = smpl_frames(2);
  const auto error = [](const std::string& bytes) {
    return testing::input_error_of([&] { parse_motion_npy(bytes, "x.npy"); });
  };
  EXPECT_THAT(error("not numpy"), HasSubstr("x.npy: not a NumPy .npy file"));
  EXPECT_THAT(error(npy_bytes(values, "2, 44, 3", false)),
              HasSubstr("x.npy: array of shape (2, 44, 3) is not a joint array"));
  EXPECT_THAT(error(npy_bytes(values, "2, 22, 3", false, "True")),
              HasSubstr("Fortran-order array is not supported"));
  const std::string whole = npy_bytes(values, "2, 22, 3", false);
  EXPECT_THAT(error(whole.substr(0, whole.size() - 4)),
              HasSubstr("x.npy: holds 524 data bytes, its shape needs 528"));
  std::string ints = whole;
  ints.replace(ints.find("<f4"), 3, "<i8");
  EXPECT_THAT(error(ints), HasSubstr("dtype '<i8' is not supported"));
  auto with_nan = values;
  with_nan[7] = std::nan("");
  EXPECT_THROW(parse_motion_npy(npy_bytes(with_nan, "2, 22, 3", true), "x.npy"), InputError);
  EXPECT_THROW(parse_motion_npy(whole, "x.npy", -1.0), InputError);
}

}  // namespace
}  // namespace jl2p
