// Motions for tests: deterministic, every coordinate different and not round, so a format
// that drops digits or swaps joints/axes shows.
#pragma once

#include <Eigen/Geometry>
#include <array>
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

// A rigid skeleton (constant bone lengths, segments that move as one) posed by smooth joint
// rotations along `parents`: joint c sits at p_parent + R_parent * rest_c, R_j = R_parent * L_j.
// The root walks along +Z and turns `turn_degrees` in total about y over the motion.
inline Motion make_rigid_motion(int frames, double fps,
                                const std::array<int, kit::kJointCount>& parents,
                                double turn_degrees = 0) {
  // Rest offsets from each joint's parent, mm, y up, facing +Z, left = +X.
  const std::array<Eigen::Vector3d, kit::kJointCount> rest = {
      {{0, 0, 0},      {0, 146, 0},  {0, 218, 0},    {0, 422, 0},     {0, 55, 0},   {158, 342, 0},
       {200, -342, 0}, {0, -264, 0}, {-158, 342, 0}, {-200, -342, 0}, {0, -264, 0}, {95, 0, 0},
       {0, -446, 0},   {0, -448, 0}, {1, -34, 43},   {-16, -26, 98},  {-95, 0, 0},  {0, -446, 0},
       {0, -448, 0},   {1, -34, 43}, {16, -26, 98}}};
  Motion motion(frames, fps);
  std::array<Eigen::Matrix3d, kit::kJointCount> global;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    const double progress = frames > 1 ? static_cast<double>(f) / (frames - 1) : 0.0;
    for (int j = 0; j < kit::kJointCount; ++j) {
      const Eigen::Matrix3d local =
          (Eigen::AngleAxisd(0.4 * std::sin(2.0 * t + j), Eigen::Vector3d::UnitX()) *
           Eigen::AngleAxisd(0.3 * std::sin(1.3 * t + 2 * j), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(0.25 * std::cos(1.7 * t + j), Eigen::Vector3d::UnitZ()))
              .toRotationMatrix();
      const int parent = parents[static_cast<std::size_t>(j)];
      if (parent < 0) {
        const Eigen::Matrix3d yaw =
            Eigen::AngleAxisd(turn_degrees * progress * M_PI / 180.0, Eigen::Vector3d::UnitY())
                .toRotationMatrix();
        global[0] = yaw * local;
        motion.set_joint(f, 0, {30.0 * std::sin(t), 960.0 + 20.0 * std::sin(6.0 * t), 1000.0 * t});
      } else {
        global[static_cast<std::size_t>(j)] = global[static_cast<std::size_t>(parent)] * local;
        motion.set_joint(f, j,
                         motion.joint(f, parent) + global[static_cast<std::size_t>(parent)] *
                                                       rest[static_cast<std::size_t>(j)]);
      }
    }
  }
  return motion;
}

}  // namespace jl2p::testing
