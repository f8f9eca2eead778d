#include "jl2p/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "jl2p/util/error.hpp"

namespace jl2p::eval {
namespace {

using kit::Joint;

std::vector<int> all_joints(int first) {
  std::vector<int> joints(static_cast<std::size_t>(kit::kJointCount - first));
  std::iota(joints.begin(), joints.end(), first);
  return joints;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

const std::vector<JointGroup>& table1_groups() {
  static const std::vector<JointGroup> groups = {
      {"Mean", "mean", all_joints(0)},
      {"Mean w/o Root", "mean_without_root", all_joints(1)},
      {"Root", "root", {Joint::kRoot}},
      {"Torso", "torso", {Joint::kBP, Joint::kBT}},
      {"Head", "head", {Joint::kBLN, Joint::kBUN}},
      {"LArm", "left_arm", {Joint::kLS, Joint::kLE, Joint::kLW}},
      {"RArm", "right_arm", {Joint::kRS, Joint::kRE, Joint::kRW}},
      {"LHip", "left_hip", {Joint::kLH, Joint::kLK}},
      {"RHip", "right_hip", {Joint::kRH, Joint::kRK}},
      {"LFoot", "left_foot", {Joint::kLA, Joint::kLMrot, Joint::kLF}},
      {"RFoot", "right_foot", {Joint::kRA, Joint::kRMrot, Joint::kRF}},
  };
  return groups;
}

const std::vector<JointGroup>& figure6_parts() {
  static const std::vector<JointGroup> parts = {
      {"Root", "root", {Joint::kRoot}},
      {"Torso", "torso", {Joint::kBP, Joint::kBT}},
      {"Head", "head", {Joint::kBLN, Joint::kBUN}},
      {"Arms", "arms", {Joint::kLS, Joint::kLE, Joint::kLW, Joint::kRS, Joint::kRE, Joint::kRW}},
      {"Legs",
       "legs",
       {Joint::kLH, Joint::kLK, Joint::kLA, Joint::kLMrot, Joint::kLF, Joint::kRH, Joint::kRK,
        Joint::kRA, Joint::kRMrot, Joint::kRF}},
  };
  return parts;
}

std::vector<double> default_pck_thresholds_mm() {
  std::vector<double> thresholds;
  for (int mm = 35; mm <= 55; ++mm) thresholds.push_back(mm);
  return thresholds;
}

double SampleErrors::ape_mm(const JointGroup& group) const {
  double sum = 0;
  for (const int j : group.joints) sum += joint_ape_mm[static_cast<std::size_t>(j)];
  return sum / static_cast<double>(group.joints.size());
}

Eigen::Matrix<double, Eigen::Dynamic, kit::kJointCount> joint_errors_mm(const Motion& truth,
                                                                        const Motion& generated,
                                                                        const std::string& where) {
  truth.validate(where + ": ground truth");
  generated.validate(where + ": generated motion");
  if (truth.fps() != generated.fps()) {
    throw InputError(where, "ground truth at " + std::to_string(truth.fps()) +
                                " fps, generated motion at " + std::to_string(generated.fps()) +
                                " fps (compare motions at one frame rate)");
  }
  const int frames = std::min(truth.frame_count(), generated.frame_count());
  Eigen::Matrix<double, Eigen::Dynamic, kit::kJointCount> errors(frames, kit::kJointCount);
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < kit::kJointCount; ++j)
      errors(f, j) = (generated.joint(f, j) - truth.joint(f, j)).norm();
  }
  return errors;
}

PositionErrors::PositionErrors(std::vector<double> pck_thresholds_mm)
    : thresholds_(std::move(pck_thresholds_mm)) {
  for (const double t : thresholds_) {
    if (!(std::isfinite(t) && t > 0))
      throw InputError("PCK thresholds", "every threshold must be a positive number of mm");
  }
  frame_error_sums_.resize(0, kit::kJointCount);
}

void PositionErrors::add(const Motion& truth, const Motion& generated, const std::string& where) {
  const auto errors = joint_errors_mm(truth, generated, where);
  const auto frames = errors.rows();
  SampleErrors sample;
  sample.frames = static_cast<int>(frames);
  for (int j = 0; j < kit::kJointCount; ++j)
    sample.joint_ape_mm[static_cast<std::size_t>(j)] = errors.col(j).mean();
  const double pairs = static_cast<double>(errors.size());
  for (const double threshold : thresholds_) {
    sample.pck.push_back(static_cast<double>((errors.array() <= threshold).count()) / pairs);
  }
  samples_.push_back(std::move(sample));

  if (frames > frame_error_sums_.rows()) {
    const auto old_rows = frame_error_sums_.rows();
    frame_error_sums_.conservativeResize(frames, Eigen::NoChange);
    frame_error_sums_.bottomRows(frames - old_rows).setZero();
    frame_samples_.resize(static_cast<std::size_t>(frames), 0);
  }
  frame_error_sums_.topRows(frames) += errors;
  for (Eigen::Index f = 0; f < frames; ++f) ++frame_samples_[static_cast<std::size_t>(f)];
}

double PositionErrors::ape_mm(const JointGroup& group) const {
  if (samples_.empty()) return kNaN;
  double sum = 0;
  for (const SampleErrors& sample : samples_) sum += sample.ape_mm(group);
  return sum / static_cast<double>(samples_.size());
}

std::vector<double> PositionErrors::sample_ape_mm(const JointGroup& group) const {
  std::vector<double> values;
  values.reserve(samples_.size());
  for (const SampleErrors& sample : samples_) values.push_back(sample.ape_mm(group));
  return values;
}

std::vector<double> PositionErrors::pck() const {
  std::vector<double> shares(thresholds_.size(), samples_.empty() ? kNaN : 0.0);
  for (const SampleErrors& sample : samples_) {
    for (std::size_t i = 0; i < thresholds_.size(); ++i)
      shares[i] += sample.pck[i] / static_cast<double>(samples_.size());
  }
  return shares;
}

std::vector<double> PositionErrors::ape_over_time_mm(const JointGroup& group) const {
  std::vector<double> curve(frame_samples_.size());
  for (std::size_t f = 0; f < curve.size(); ++f) {
    double sum = 0;
    for (const int j : group.joints) sum += frame_error_sums_(static_cast<Eigen::Index>(f), j);
    curve[f] =
        sum / static_cast<double>(group.joints.size()) / static_cast<double>(frame_samples_[f]);
  }
  return curve;
}

}  // namespace jl2p::eval
