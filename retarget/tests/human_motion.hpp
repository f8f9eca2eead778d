// Procedural human motions of the KIT skeleton for the retarget tests and benchmarks: an
// arm wave, walking forward, turning on the spot. Millimetres, y up, facing +Z at frame 0,
// the performer's left on +X (jl2p::Motion's conventions); a 1.75 m adult.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "jl2p/motion/motion.hpp"

namespace jl2p::testing {

struct HumanPose {
  double root_x = 0, root_z = 0, root_height = 950, yaw = 0;  // mm, mm, mm, rad about +y
  // Arms: flexion raises forward, abduction raises sideways, elbow bends (rad).
  double l_flexion = 0, l_abduction = 0.1, l_elbow = 0.1;
  double r_flexion = 0, r_abduction = 0.1, r_elbow = 0.1;
  // Legs: hip flexion swings forward, knee bends back (rad).
  double l_hip = 0, l_knee = 0, r_hip = 0, r_knee = 0;
  double torso_lean = 0;   // forward, rad
  double chest_twist = 0;  // the shoulders turned over the hips about the spine, + = left, rad
};

inline void set_pose(Motion& m, int f, const HumanPose& p) {
  using Eigen::Vector3d;
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(p.yaw, Vector3d::UnitY()).toRotationMatrix();
  const Vector3d root(p.root_x, p.root_height, p.root_z);
  const auto put = [&](int joint, const Vector3d& body) {
    m.set_joint(f, joint, root + yaw * body);
  };
  // Spine, leaning forward about the body's x axis.
  const Eigen::Matrix3d lean =
      Eigen::AngleAxisd(p.torso_lean, Vector3d::UnitX()).toRotationMatrix();
  // The chest and what hangs from it (shoulders, arms) turn about the spine, +y, over the hips.
  const Eigen::Matrix3d twist =
      Eigen::AngleAxisd(p.chest_twist, Vector3d::UnitY()).toRotationMatrix();
  const Vector3d bp(0, 50, 0), bt = bp + lean * Vector3d(0, 200, 0),
                               bln = bp + lean * Vector3d(0, 400, 0),
                               bun = bp + lean * Vector3d(0, 520, 0);
  put(kit::kRoot, Vector3d::Zero());
  put(kit::kBP, bp);
  put(kit::kBT, bt);
  put(kit::kBLN, bln);
  put(kit::kBUN, bun);
  const auto arm = [&](int s, int e, int w, double side, double flexion, double abduction,
                       double elbow) {
    const Vector3d shoulder = bp + lean * twist * Vector3d(side * 180, 370, 0);
    // Hanging down, raised sideways (about z, towards `side`) then forward (about -x).
    const Eigen::Matrix3d r =
        twist * Eigen::AngleAxisd(-flexion, Vector3d::UnitX()).toRotationMatrix() *
        Eigen::AngleAxisd(side * abduction, Vector3d::UnitZ()).toRotationMatrix();
    const Vector3d upper = r * Vector3d(0, -290, 0);
    const Vector3d fore =
        r * Eigen::AngleAxisd(-elbow, Vector3d::UnitX()).toRotationMatrix() * Vector3d(0, -250, 0);
    put(s, shoulder);
    put(e, shoulder + upper);
    put(w, shoulder + upper + fore);
  };
  arm(kit::kLS, kit::kLE, kit::kLW, 1.0, p.l_flexion, p.l_abduction, p.l_elbow);
  arm(kit::kRS, kit::kRE, kit::kRW, -1.0, p.r_flexion, p.r_abduction, p.r_elbow);
  const auto leg = [&](int h, int k, int a, int mrot, int foot, double side, double hip,
                       double knee) {
    const Vector3d hip_pos(side * 95, -40, 0);
    const Eigen::Matrix3d thigh = Eigen::AngleAxisd(-hip, Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d shin =
        thigh * Eigen::AngleAxisd(knee, Vector3d::UnitX()).toRotationMatrix();
    const Vector3d knee_pos = hip_pos + thigh * Vector3d(0, -420, 0);
    const Vector3d ankle = knee_pos + shin * Vector3d(0, -400, 0);
    put(h, hip_pos);
    put(k, knee_pos);
    put(a, ankle);
    put(mrot, ankle + shin * Vector3d(0, -60, 110));
    put(foot, ankle + shin * Vector3d(0, -70, 170));
  };
  leg(kit::kLH, kit::kLK, kit::kLA, kit::kLMrot, kit::kLF, 1.0, p.l_hip, p.l_knee);
  leg(kit::kRH, kit::kRK, kit::kRA, kit::kRMrot, kit::kRF, -1.0, p.r_hip, p.r_knee);
}

// Ease in and out over `ramp` seconds at both ends, so a motion starts and ends at rest.
inline double envelope(double t, double duration, double ramp = 1.0) {
  ramp = std::min(ramp, duration / 4.0);
  const auto smooth = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
  };
  return smooth(t / ramp) * smooth((duration - t) / ramp);
}

// The right arm rises sideways over 2 s and waves (elbow and abduction oscillate at
// `wave_hz`); at the default 0.8 Hz no joint of the example robots needs more than ~3 rad/s.
inline Motion arm_wave(double seconds = 6.0, double fps = 30.0, double wave_hz = 0.8) {
  const int frames = static_cast<int>(seconds * fps) + 1;
  Motion m(frames, fps);
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps, e = envelope(t, seconds, 2.0);
    const double w = 2 * std::numbers::pi * wave_hz;
    HumanPose p;
    p.r_abduction = 0.1 + e * (1.9 + 0.25 * std::sin(w * t));
    p.r_elbow = 0.1 + e * (1.0 + 0.5 * std::sin(w * t + 1.0));
    p.r_flexion = e * 0.3;
    p.l_flexion = 0.15 * e * std::sin(2 * std::numbers::pi * 0.5 * t);
    set_pose(m, f, p);
  }
  return m;
}

// Looking left: the shoulders turn `twist_rad` over the still hips (the arms hanging) and
// back, over `seconds`.
inline Motion look_left(double twist_rad = 0.5, double seconds = 3.0, double fps = 30.0) {
  const int frames = static_cast<int>(seconds * fps) + 1;
  Motion m(frames, fps);
  for (int f = 0; f < frames; ++f) {
    HumanPose p;
    p.chest_twist = twist_rad * envelope(f / fps, seconds);
    set_pose(m, f, p);
  }
  return m;
}

// Walking forward at `speed_mm_s` with 1 Hz strides; arms swing against the legs.
inline Motion walk(double seconds = 4.0, double fps = 30.0, double speed_mm_s = 1000.0,
                   double turn_rad_s = 0.0) {
  const int frames = static_cast<int>(seconds * fps) + 1;
  Motion m(frames, fps);
  double x = 0, z = 0, yaw = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps, e = envelope(t, seconds);
    const double phase = 2 * std::numbers::pi * 1.0 * t;
    HumanPose p;
    p.root_x = x;
    p.root_z = z;
    p.yaw = yaw;
    p.root_height = 950 - 20 * e * (1 - std::cos(2 * phase)) / 2;
    p.l_hip = 0.35 * e * std::sin(phase);
    p.r_hip = -0.35 * e * std::sin(phase);
    p.l_knee = 0.6 * e * std::max(0.0, std::sin(phase + 1.2));
    p.r_knee = 0.6 * e * std::max(0.0, -std::sin(phase + 1.2));
    p.l_flexion = -0.3 * e * std::sin(phase);
    p.r_flexion = 0.3 * e * std::sin(phase);
    p.l_elbow = p.r_elbow = 0.3;
    p.torso_lean = 0.05 * e;
    set_pose(m, f, p);
    const double v = speed_mm_s * e / fps;
    x += v * std::sin(yaw);
    z += v * std::cos(yaw);
    yaw += turn_rad_s * e / fps;
  }
  return m;
}

}  // namespace jl2p::testing
