// HumanML3D joint arrays: SMPL (22 joints, metres) and KIT (21 joints) arrays read as KIT
// motions; every malformed file is one error naming it.
#include "jl2p/motion/joint_array.hpp"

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

// A .npy file of `values` with `shape`, as numpy.save writes it (float32 unless `f8`).
std::string npy_file(const std::vector<double>& values, const std::vector<std::size_t>& shape,
                     bool f8) {
  return npy_bytes(shape, values, !f8);
}

Motion read(const std::string& bytes, const std::string& source,
            const JointArrayOptions& options = {}) {
  return motion_from_joint_array(parse_npy(bytes, source), source, options);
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
    const Motion m = read(npy_file(values, {10, 22, 3}, f8), "walk.npy");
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
  const Motion m = read(npy_file(values, {3, 21, 3}, true), "kit.npy", {.fps = 25.0});
  EXPECT_DOUBLE_EQ(m.fps(), 25.0);
  // Turned to face +Z about the vertical: heights and horizontal distances stay.
  EXPECT_NEAR(m.joint(2, 20).y(), 2002.0, 1e-9);
  const Eigen::Vector3d across = m.joint(2, 20) - m.joint(2, 0);
  EXPECT_NEAR(std::hypot(across.x(), across.z()), std::hypot(200.0, 100.0), 1e-9);
  EXPECT_DOUBLE_EQ(read(npy_file(values, {3, 21, 3}, true), "kit.npy").fps(), kKitMlFps);
}

TEST(Npy, ArraysOfAnotherShapeOrRateAreOneErrorNamingTheFile) {
  const auto values = smpl_frames(2);
  const auto error = [](const std::string& bytes, const JointArrayOptions& options = {}) {
    return testing::input_error_of([&] { read(bytes, "x.npy", options); });
  };
  EXPECT_THAT(error(npy_file(std::vector<double>(2 * 44 * 3, 0.0), {2, 44, 3}, false)),
              HasSubstr("x.npy: array of shape (2, 44, 3) is not a joint array"));
  EXPECT_THAT(error(npy_file(std::vector<double>(2 * 22 * 3 * 2, 0.0), {2, 22, 3, 2}, false)),
              HasSubstr("x.npy: array of shape (2, 22, 3, 2) is not a joint array"));
  EXPECT_THAT(error(npy_file({}, {0, 22, 3}, false)),
              HasSubstr("x.npy: array of shape (0, 22, 3) is not a joint array"));
  EXPECT_THAT(error(npy_file(values, {2, 22, 3}, false), {.fps = -1.0}),
              HasSubstr("x.npy: frame rate must be a positive number, got -1"));
  // Headers written by hand around the data of 2 frames: a shape whose byte count wraps around
  // 2^64, and a negative one. Both are refused by the .npy reader.
  const std::string file = npy_file(values, {2, 22, 3}, false);
  const std::string data = file.substr(file.size() - 2 * 22 * 3 * 4);
  const auto with_shape = [&](const std::string& shape) {
    std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + shape + "), }";
    while ((10 + dict.size() + 1) % 64 != 0) dict += ' ';
    dict += '\n';
    return std::string("\x93NUMPY\x01\x00", 8) + static_cast<char>(dict.size() & 0xff) +
           static_cast<char>(dict.size() >> 8) + dict + data;
  };
  ASSERT_NO_THROW(read(with_shape("2, 22, 3"), "x.npy"));  // the helper writes a valid file
  EXPECT_THROW(read(with_shape("2305843009213693954, 22, 3"), "x.npy"), InputError);
  EXPECT_THROW(read(with_shape("-2, 22, 3"), "x.npy"), InputError);
}

TEST(Npy, AKitArrayFacingElsewhereIsTurnedToFacePlusZ) {
  // The KIT joints of a figure facing +X (its left towards -Z): turned, its left is on +X.
  std::vector<double> values;
  for (int j = 0; j < kit::kJointCount; ++j) {
    const bool left = j == kit::kLS || j == kit::kLH, right = j == kit::kRS || j == kit::kRH;
    values.push_back(0.0);
    values.push_back(1000.0 + j);
    values.push_back(left ? -150.0 : right ? 150.0 : 0.0);
  }
  const Motion m = read(npy_file(values, {1, 21, 3}, true), "kit.npy", {.mm_per_unit = 1.0});
  EXPECT_GT(m.joint(0, kit::kLS).x(), 100.0);
  EXPECT_LT(m.joint(0, kit::kRS).x(), -100.0);
}

}  // namespace
}  // namespace jl2p
