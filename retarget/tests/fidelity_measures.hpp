// The retargeting fidelity measures (docs/retargeting.md), shared by
// retarget/tests/fidelity_test.cpp and bench/retarget_fidelity.cpp: over 8 sentences of the
// shipped model and the robots that can show them, do redundant yaw joints stay still when the
// person does not turn, do limbs stay still where the person's do, are the frames reached and how
// closely.
//
// Measured on the motion part of the trajectory (after the ramp from rest, before braking), at
// the motion's rate. Angles in degrees, lengths in millimetres.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "jl2p/retarget/mapping.hpp"
#include "jl2p/retarget/retarget.hpp"

namespace jl2p::testing {

inline const std::vector<std::string>& fidelity_sentences() {
  static const std::vector<std::string> sentences = {"a person waves with the right hand",
                                                     "a person waves with the left hand",
                                                     "a person waves with both hands",
                                                     "a person raises both arms",
                                                     "a person walks forward",
                                                     "a person turns left",
                                                     "a person squats",
                                                     "a person kicks with the right foot"};
  return sentences;
}

// Sentences the mappings were not tuned on, in the same order of kinds (so a spec's sentence
// indices apply: 0 a right-arm wave, 3 raising the arms).
inline const std::vector<std::string>& held_out_fidelity_sentences() {
  static const std::vector<std::string> sentences = {"someone waves his right arm",
                                                     "a man waves the left arm slowly",
                                                     "a person waves both arms above the head",
                                                     "a person lifts both hands up",
                                                     "a person walks forward slowly",
                                                     "a person turns around to the right",
                                                     "a person bows",
                                                     "a person kicks with the left leg"};
  return sentences;
}

// What a redundant yaw joint may follow in the person.
enum class YawCounterpart {
  kNone,           // nothing (head pan: the KIT skeleton has no head orientation)
  kShoulderTwist,  // the shoulder line against the hips' (a fixed base's torso yaw)
  kHeading,        // the body's heading (a moving base's yaw)
};

struct YawJoint {
  std::string joint;
  YawCounterpart counterpart;
};

// A limb of the robot and the human joints whose relative motion it shows.
struct Limb {
  std::string name;
  int human_end;     // wrist or ankle
  int human_root;    // shoulder or hip
  int human_middle;  // elbow or knee
  int human_foot;    // the foot's metatarsal for a leg, -1 for an arm
  std::vector<std::string> joints;
};

struct FidelitySpec {
  std::string robot;
  std::vector<YawJoint> yaw_joints;
  std::vector<Limb> limbs;
  // Sentences (indices into fidelity_sentences()) the robot can show.
  std::vector<int> sentences;
};

// The limbs of a side ("l" or "r") named as the shipped humanoid robots name their joints.
inline Limb arm_of(const std::string& side) {
  const bool left = side == "l";
  return {
      left ? "left arm" : "right arm",
      left ? kit::kLW : kit::kRW,
      left ? kit::kLS : kit::kRS,
      left ? kit::kLE : kit::kRE,
      -1,
      {side + "_shoulder_pitch", side + "_shoulder_roll", side + "_shoulder_yaw", side + "_elbow"}};
}
inline Limb leg_of(const std::string& side) {
  const bool left = side == "l";
  return {left ? "left leg" : "right leg",
          left ? kit::kLA : kit::kRA,
          left ? kit::kLH : kit::kRH,
          left ? kit::kLK : kit::kRK,
          left ? kit::kLMrot : kit::kRMrot,
          {side + "_hip_yaw", side + "_hip_roll", side + "_hip_pitch", side + "_knee",
           side + "_ankle_pitch", side + "_ankle_roll"}};
}

inline const std::vector<FidelitySpec>& fidelity_specs() {
  static const std::vector<FidelitySpec> specs = {
      {"upper_body_11dof",
       {{"torso_yaw", YawCounterpart::kShoulderTwist}, {"head_pan", YawCounterpart::kNone}},
       {arm_of("l"), arm_of("r")},
       {0, 1, 2, 3, 4, 5, 6, 7}},
      {"humanoid_20dof",
       {{"base_yaw", YawCounterpart::kHeading}},
       {arm_of("l"), arm_of("r"), leg_of("l"), leg_of("r")},
       {0, 1, 2, 3, 4, 5, 6, 7}},
      {"so100_arm", {}, {}, {0, 3}},  // the right wrist: waves and raising the arms
  };
  return specs;
}

// Range (max - min) of an angle sequence, unwrapped, degrees.
inline double angle_range_deg(std::vector<double> radians) {
  for (std::size_t i = 1; i < radians.size(); ++i) {
    radians[i] = radians[i - 1] + std::remainder(radians[i] - radians[i - 1], 2 * std::numbers::pi);
  }
  if (radians.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(radians.begin(), radians.end());
  return (*hi - *lo) * 180.0 / std::numbers::pi;
}

inline double counterpart_range_deg(const HumanFrames& human, YawCounterpart counterpart) {
  if (counterpart == YawCounterpart::kNone) return 0.0;
  std::vector<double> yaw;
  double heading = 0.0;
  for (const auto& body : human) {
    if (counterpart == YawCounterpart::kHeading) {
      heading = body_heading(body, heading);
      yaw.push_back(heading);
    } else {
      heading = hips_heading(body, heading);  // what a fixed base sees the body in (map_motion)
      const Eigen::Vector3d line = body[kit::kLS] - body[kit::kRS];
      yaw.push_back(std::atan2(line.y(), line.x()) - std::numbers::pi / 2.0 - heading);
    }
  }
  return angle_range_deg(yaw);
}

// Extent (bounding-box diagonal, mm) of the path of `end` relative to `root`, in the body's own
// heading.
inline double relative_extent_mm(const HumanFrames& human, int end, int root) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  double heading = 0.0;
  for (const auto& body : human) {
    heading = body_heading(body, heading);
    const Eigen::Vector3d v =
        Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()) *
        (body[static_cast<std::size_t>(end)] - body[static_cast<std::size_t>(root)]);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return 1000.0 * (hi - lo).norm();
}

// What the person's own limb does that a robot joint of it shows, as an angle range (deg) over
// the motion: an elbow or a knee its bend (the angle between the segments above and below it),
// a shoulder or a hip joint the largest angle between two directions of the upper arm in the
// torso's frame or of the thigh in the pelvis's, an ankle joint the bend between shank and foot.
// The robot joint's range beyond this is what the robot adds: flailing, not the person's own bend.
inline double person_angle_range_deg(const HumanFrames& human, const Limb& limb,
                                     const std::string& joint) {
  const auto bend = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c) {
    return std::atan2((b - a).cross(c - b).norm(), (b - a).dot(c - b));
  };
  const auto ends_with = [&](const char* suffix) { return joint.ends_with(suffix); };
  std::vector<double> angles;
  if (ends_with("_elbow") || ends_with("_knee") || joint.find("_ankle") != std::string::npos) {
    const bool ankle = joint.find("_ankle") != std::string::npos;
    if (ankle && limb.human_foot < 0) return 0.0;
    for (const auto& body : human) {
      const auto at = [&](int j) { return body[static_cast<std::size_t>(j)]; };
      angles.push_back(ankle
                           ? bend(at(limb.human_middle), at(limb.human_end), at(limb.human_foot))
                           : bend(at(limb.human_root), at(limb.human_middle), at(limb.human_end)));
    }
    const auto [lo, hi] = std::minmax_element(angles.begin(), angles.end());
    return angles.empty() ? 0.0 : (*hi - *lo) * 180.0 / std::numbers::pi;
  }
  // The upper arm in the torso's frame, the thigh in the pelvis's (x: the body's left, z: up
  // its spine), as the robot's shoulder and hip joints measure them.
  const bool arm = limb.human_foot < 0;
  std::vector<Eigen::Vector3d> directions;
  for (const auto& body : human) {
    const auto at = [&](int j) { return body[static_cast<std::size_t>(j)]; };
    const Eigen::Vector3d left = arm ? at(kit::kLS) - at(kit::kRS) : at(kit::kLH) - at(kit::kRH);
    const Eigen::Vector3d up = arm ? at(kit::kBUN) - at(kit::kBT) : at(kit::kBT) - at(kit::kRoot);
    Eigen::Matrix3d frame;
    frame.col(0) = left.normalized();
    frame.col(2) = (up - up.dot(frame.col(0)) * frame.col(0)).normalized();
    frame.col(1) = frame.col(2).cross(frame.col(0));
    directions.push_back(frame.transpose() *
                         (at(limb.human_middle) - at(limb.human_root)).normalized());
  }
  double widest = 0.0;
  for (std::size_t i = 0; i < directions.size(); ++i) {
    for (std::size_t k = i + 1; k < directions.size(); ++k) {
      widest = std::max(widest, std::atan2(directions[i].cross(directions[k]).norm(),
                                           directions[i].dot(directions[k])));
    }
  }
  return widest * 180.0 / std::numbers::pi;
}

struct JointMotion {
  double range_deg = 0.0;
  double peak_velocity_share = 0.0;  // of the joint's velocity limit
};

// A joint over the motion part of the solve (rows ramp_steps-1 .. last-braking).
inline JointMotion joint_motion(const IkTrajectoryResult& ik, int dof) {
  const JointTrajectory& t = ik.trajectory;
  const int first = std::max(ik.ramp_steps - 1, 0);
  const int last = t.step_count() - 1 - ik.braking_steps;
  JointMotion m;
  double lo = 1e9, hi = -1e9;
  for (int k = first; k <= last; ++k) {
    lo = std::min(lo, t.positions(k, dof));
    hi = std::max(hi, t.positions(k, dof));
    if (k > first) {
      m.peak_velocity_share =
          std::max(m.peak_velocity_share, std::abs(t.velocities(k, dof)) /
                                              t.limits[static_cast<std::size_t>(dof)].velocity);
    }
  }
  m.range_deg = (hi - lo) * 180.0 / std::numbers::pi;
  return m;
}

struct FidelityMeasures {
  double worst_yaw_excess_deg = 0.0;  // yaw joint range minus its counterpart's
  std::string worst_yaw_joint;
  int still_limbs = 0;                 // limbs whose human end moved < 100 mm
  double worst_still_range_deg = 0.0;  // over every joint of those limbs
  double worst_still_velocity_share = 0.0;
  std::string worst_still_joint;
  // The same joints' range beyond the person's own (person_angle_range_deg): what the robot adds.
  double worst_still_excess_deg = 0.0;
  std::string worst_excess_joint;
  int frames = 0;
  int unreachable_frames = 0;
  double p95_error_mm = 0.0;  // position targets of the reachable frames
  double time_scale = 1.0;
};

inline constexpr double kStillLimbMm = 100.0;

inline FidelityMeasures measure_fidelity(const FidelitySpec& spec, const Mapping& mapping,
                                         const RetargetResult& r) {
  FidelityMeasures out;
  const HumanFrames human = human_in_robot_frame(r.human);
  const RobotModel& model = *mapping.ik_model;
  for (const YawJoint& y : spec.yaw_joints) {
    const int dof = *model.find_dof(y.joint);
    const double excess =
        joint_motion(r.ik, dof).range_deg - counterpart_range_deg(human, y.counterpart);
    if (excess > out.worst_yaw_excess_deg || out.worst_yaw_joint.empty()) {
      out.worst_yaw_excess_deg = std::max(excess, 0.0);
      out.worst_yaw_joint = y.joint;
    }
  }
  for (const Limb& limb : spec.limbs) {
    if (relative_extent_mm(human, limb.human_end, limb.human_root) >= kStillLimbMm) continue;
    ++out.still_limbs;
    for (const std::string& joint : limb.joints) {
      const JointMotion m = joint_motion(r.ik, *model.find_dof(joint));
      if (m.range_deg > out.worst_still_range_deg) {
        out.worst_still_range_deg = m.range_deg;
        out.worst_still_joint = joint;
      }
      out.worst_still_velocity_share =
          std::max(out.worst_still_velocity_share, m.peak_velocity_share);
      const double excess = m.range_deg - person_angle_range_deg(human, limb, joint);
      if (excess > out.worst_still_excess_deg) {
        out.worst_still_excess_deg = excess;
        out.worst_excess_joint = joint;
      }
    }
  }
  out.frames = static_cast<int>(r.ik.frames.size());
  out.unreachable_frames = static_cast<int>(r.ik.unreachable_frames.size());
  std::vector<double> errors;
  for (const IkFrameReport& frame : r.ik.frames) {
    if (frame.unreachable) continue;
    for (std::size_t t = 0; t < frame.target_errors.size(); ++t) {
      if (mapping.ik_targets[t].kind == IkTargetKind::kPosition)
        errors.push_back(frame.target_errors[t]);
    }
  }
  std::sort(errors.begin(), errors.end());
  out.p95_error_mm = quantile(errors, 0.95);
  out.time_scale = r.time_scale;
  return out;
}

}  // namespace jl2p::testing
