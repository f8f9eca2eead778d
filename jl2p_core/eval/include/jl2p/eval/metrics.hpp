// Position-error metrics of generated motion against ground truth: the APE of the paper's
// eq. 8 per joint and per Table-1 body part, per sample (for the t-test), over time (Fig. 6),
// and PCK over thresholds (Fig. 7).
//
// Comparison frame: both motions are compared as given, frame k against frame k, joint by
// joint, in mm. `jl2p eval` makes both with features_to_motion, so both start with the root
// above the origin facing +Z (the features carry no global start position or heading); the
// generated motion is decoded from the ground truth's first frame. When the frame counts
// differ, only the first min(frames) frames are compared. No joint is re-centred: a global
// shift of 10 mm moves every joint, the root included, by 10 mm and gives APE 10 mm everywhere.
//
// Averaging: a sample's APE(j) is the mean over its compared frames of |y_hat_t[j] - y_t[j]|
// (eq. 8); a body part's APE is the mean of its joints' APE (each joint weighs the same, which
// reproduces the paper's Mean and Mean w/o Root columns from its part columns); a split's
// number is the mean over samples (each sample weighs the same, whatever its length).
//
// PCK(sigma): the share of (joint, frame) pairs of a sample, over all 21 joints, whose error is
// at most sigma mm (absolute millimetres: no normalisation by body or bone size, as the
// paper's sigma of 35-55 mm is in the units of its APE); then the mean over samples.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/motion/motion.hpp"
#include "jl2p/motion/skeleton.hpp"

namespace jl2p::eval {

// A named set of KIT joints whose APE is the mean of its joints' APE.
struct JointGroup {
  std::string name;         // as in the paper's table: "Mean", "Root", "LArm", ...
  std::string column;       // file-safe column name: "mean", "root", "left_arm", ...
  std::vector<int> joints;  // kit::Joint indices
};

// The 11 columns of the paper's Table 1, in its order:
//   Mean (all 21 joints), Mean w/o Root (BP..RF), Root, Torso = BP, BT, Head = BLN, BUN,
//   LArm = LS, LE, LW, RArm = RS, RE, RW, LHip = LH, LK, RHip = RH, RK,
//   LFoot = LA, LMrot, LF, RFoot = RA, RMrot, RF.
// The paper does not list its groups; these are the ones whose joint-weighted mean reproduces
// its Mean w/o Root column from its part columns for all five rows of Table 1 (to the printed
// 0.1 mm): the neck (BLN) belongs to the head, and the hips take the knees.
const std::vector<JointGroup>& table1_groups();
// The body parts of the paper's Fig. 6 (APE over time): Root, Torso, Head, Arms (both arms'
// joints), Legs (both hips' and feet's joints).
const std::vector<JointGroup>& figure6_parts();

// 35, 36, ..., 55 mm: the range of the paper's Fig. 7.
std::vector<double> default_pck_thresholds_mm();

// One compared sample: its per-joint APE (mm) and PCK (share, per threshold).
struct SampleErrors {
  std::array<double, kit::kJointCount> joint_ape_mm{};
  std::vector<double> pck;  // per threshold of the PositionErrors it was added to
  int frames = 0;           // frames compared

  double ape_mm(const JointGroup& group) const;
};

// Per-frame joint errors |generated - truth|, mm: min(frames) x 21. InputError naming `where` if
// a motion is invalid or the frame rates differ.
Eigen::Matrix<double, Eigen::Dynamic, kit::kJointCount> joint_errors_mm(const Motion& truth,
                                                                        const Motion& generated,
                                                                        const std::string& where);

// The errors of a set of samples (one model on one split), accumulated sample by sample.
class PositionErrors {
 public:
  // Thresholds in mm, positive and finite (InputError otherwise); empty = no PCK.
  explicit PositionErrors(std::vector<double> pck_thresholds_mm = default_pck_thresholds_mm());

  // Compares one generated motion with its ground truth (see joint_errors_mm).
  void add(const Motion& truth, const Motion& generated, const std::string& where);

  std::size_t sample_count() const { return samples_.size(); }
  const std::vector<SampleErrors>& samples() const { return samples_; }
  const std::vector<double>& pck_thresholds_mm() const { return thresholds_; }

  // Mean over samples of the group's per-sample APE, mm; NaN without samples.
  double ape_mm(const JointGroup& group) const;
  // The group's APE of every sample, in the order added (the paired t-test's input).
  std::vector<double> sample_ape_mm(const JointGroup& group) const;
  // Mean over samples of each sample's PCK, per threshold; NaN without samples.
  std::vector<double> pck() const;
  // Frame index k -> mean over the samples that have frame k of the group's mean joint error
  // at frame k, mm. Its length is the longest sample's compared frames.
  std::vector<double> ape_over_time_mm(const JointGroup& group) const;
  // Frame index k -> how many samples have frame k.
  const std::vector<std::size_t>& samples_per_frame() const { return frame_samples_; }

 private:
  std::vector<double> thresholds_;
  std::vector<SampleErrors> samples_;
  // Sums over samples of the error of each joint at frame k (rows = frame index).
  Eigen::Matrix<double, Eigen::Dynamic, kit::kJointCount> frame_error_sums_;
  std::vector<std::size_t> frame_samples_;
};

}  // namespace jl2p::eval
