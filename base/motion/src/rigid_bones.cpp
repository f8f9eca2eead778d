#include "jl2p/motion/rigid_bones.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <string>

#include "jl2p/motion/bvh.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kNoDirectionMm = 1e-9;  // a bone shorter than this in a frame has no direction
constexpr int kProcrustesRounds = 3;     // mean-shape refinements (converged to 1e-9 in tests)

std::array<std::vector<int>, kit::kJointCount> segment_children() {
  std::array<std::vector<int>, kit::kJointCount> children;
  for (int j = 1; j < kit::kJointCount; ++j)
    children[static_cast<std::size_t>(kBvhParents[static_cast<std::size_t>(j)])].push_back(j);
  return children;
}

Vec3 offset(const Motion& motion, int frame, int joint) {
  return motion.joint(frame, joint) -
         motion.joint(frame, kBvhParents[static_cast<std::size_t>(joint)]);
}

// The legs: root (hip), middle (knee), end (ankle). (The arms keep their bone directions: a
// forearm that stretches would otherwise bend the elbow to keep the wrist, and a hanging arm's
// elbow would swing.)
struct Limb {
  int root, middle, end;
};
constexpr std::array<Limb, 2> kLimbs = {
    {{kit::kLH, kit::kLK, kit::kLA}, {kit::kRH, kit::kRK, kit::kRA}}};

const Limb* limb_from(int root) {
  for (const Limb& limb : kLimbs)
    if (limb.root == root) return &limb;
  return nullptr;
}
bool is_limb_middle(int joint) {
  for (const Limb& limb : kLimbs)
    if (limb.middle == joint) return true;
  return false;
}

// Places a leg's knee and ankle from its (already placed) hip with the bones' lengths, keeping
// the ankle where the input has it whenever it is within reach (a planted foot stays on the
// floor) and the knee in the input's bend plane; out of reach the leg stretches straight
// towards the input's ankle.
void place_limb(const Motion& input, int frame, const Limb& limb,
                const std::array<double, kit::kJointCount>& length, Motion& out) {
  const double upper = length[static_cast<std::size_t>(limb.middle)];
  const double lower = length[static_cast<std::size_t>(limb.end)];
  const Vec3 root = out.joint(frame, limb.root);
  const Vec3 bend = input.joint(frame, limb.middle) - input.joint(frame, limb.root);
  Vec3 reach = input.joint(frame, limb.end) - root;
  double d = reach.norm();
  // Reach, else the thigh's direction, else straight down (a leg collapsed onto its hip).
  const Vec3 along = d > kNoDirectionMm             ? Vec3(reach / d)
                     : bend.norm() > kNoDirectionMm ? Vec3(bend.normalized())
                                                    : Vec3(-Vec3::UnitY());
  // Within [|upper - lower|, upper + lower], kept off both ends by a hair (no NaN in acos).
  const double shortest = std::abs(upper - lower) + 1e-9;
  const double longest = upper + lower - 1e-9;
  d = std::clamp(d, shortest, longest);
  Vec3 side = bend - bend.dot(along) * along;  // towards the input's middle joint
  if (side.norm() < kNoDirectionMm) side = along.unitOrthogonal();
  side.normalize();
  const double cos_angle =
      std::clamp((upper * upper + d * d - lower * lower) / (2 * upper * d), -1.0, 1.0);
  const double angle = std::acos(cos_angle);
  const Vec3 middle = root + upper * (std::cos(angle) * along + std::sin(angle) * side);
  out.set_joint(frame, limb.middle, middle);
  out.set_joint(frame, limb.end, root + d * along);
}

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

using Children = std::array<std::vector<int>, kit::kJointCount>;

// The rigid skeleton fitted to a motion: what placing a frame needs.
struct BoneModel {
  std::array<double, kit::kJointCount> length{};          // mm, the median over the frames
  std::array<Vec3, kit::kJointCount> fallback_direction;  // unit, for frames with none
  // Template child offsets (mm) of each joint with several children, in children order.
  std::array<std::vector<Vec3>, kit::kJointCount> shape;
};

// Median length of every bone, and a direction for frames where the bone has none (its first
// frame with one, else +y); InputError when a bone has no length.
BoneModel median_bones(const Motion& motion, std::string_view source) {
  const int frames = motion.frame_count();
  BoneModel bones;
  std::array<double, kit::kJointCount>& length = bones.length;
  std::array<Vec3, kit::kJointCount>& fallback_direction = bones.fallback_direction;
  fallback_direction.fill(Vec3::UnitY());
  for (int j = 1; j < kit::kJointCount; ++j) {
    std::vector<double> lengths(static_cast<std::size_t>(frames));
    bool found_direction = false;
    for (int f = 0; f < frames; ++f) {
      const Vec3 v = offset(motion, f, j);
      lengths[static_cast<std::size_t>(f)] = v.norm();
      if (!found_direction && v.norm() > kNoDirectionMm) {
        fallback_direction[static_cast<std::size_t>(j)] = v.normalized();
        found_direction = true;
      }
    }
    length[static_cast<std::size_t>(j)] = median(std::move(lengths));
    if (length[static_cast<std::size_t>(j)] < kMinBoneLengthMm) {
      const auto parent = static_cast<std::size_t>(kBvhParents[static_cast<std::size_t>(j)]);
      throw InputError(std::string(source),
                       "the bone " + std::string(kit::kJointNames[parent]) + " -> " +
                           std::string(kit::kJointNames[static_cast<std::size_t>(j)]) +
                           " has no length (median " +
                           format_number(length[static_cast<std::size_t>(j)]) +
                           " mm over the frames), so the motion has no skeleton to fit");
    }
  }
  return bones;
}

// Gives each template offset its bone's median length, keeping its direction (the fallback
// direction for an offset that has none).
void scale_to_lengths(std::vector<Vec3>& t, const std::vector<int>& kids, const BoneModel& bones) {
  for (std::size_t i = 0; i < kids.size(); ++i) {
    const double l = bones.length[static_cast<std::size_t>(kids[i])];
    t[i] = t[i].norm() > kNoDirectionMm
               ? Vec3(t[i].normalized() * l)
               : Vec3(bones.fallback_direction[static_cast<std::size_t>(kids[i])] * l);
  }
}

// Template offsets of a multi-child segment: the Procrustes mean shape of its child offsets,
// scaled to the median lengths, started from frame 0.
std::vector<Vec3> segment_template(const Motion& motion, const std::vector<int>& kids,
                                   const BoneModel& bones) {
  const int frames = motion.frame_count();
  std::vector<Vec3> t;
  for (const int c : kids) t.push_back(offset(motion, 0, c));
  scale_to_lengths(t, kids, bones);
  std::vector<Vec3> observed(kids.size());
  for (int round = 0; round < kProcrustesRounds; ++round) {
    std::vector<Vec3> sum(kids.size(), Vec3::Zero());
    for (int f = 0; f < frames; ++f) {
      for (std::size_t i = 0; i < kids.size(); ++i) observed[i] = offset(motion, f, kids[i]);
      const Eigen::Matrix3d r = best_fit_rotation(t, observed);
      for (std::size_t i = 0; i < kids.size(); ++i) sum[i] += r.transpose() * observed[i];
    }
    t = sum;
    scale_to_lengths(t, kids, bones);
  }
  return t;
}

// Places frame `f` of `out` (its root already there), parents before children: legs by
// two-bone IK, a single child along its input direction, several children as a rigid segment.
// `observed` is scratch space kept across frames.
void place_frame(const Motion& motion, int f, const Children& children, const BoneModel& bones,
                 std::vector<Vec3>& observed, Motion& out) {
  for (int j = 0; j < kit::kJointCount; ++j) {  // parents before children
    const auto& kids = children[static_cast<std::size_t>(j)];
    const Vec3 at = out.joint(f, j);
    if (const Limb* limb = limb_from(j)) {
      place_limb(motion, f, *limb, bones.length, out);
      continue;
    }
    if (is_limb_middle(j)) continue;  // placed with its limb
    if (kids.size() == 1) {
      const int c = kids.front();
      const Vec3 v = offset(motion, f, c);
      const Vec3 direction =
          v.norm() > kNoDirectionMm
              ? Vec3(v.normalized())
              : (f > 0 ? Vec3((out.joint(f - 1, c) - out.joint(f - 1, j)).normalized())
                       : bones.fallback_direction[static_cast<std::size_t>(c)]);
      out.set_joint(f, c, at + bones.length[static_cast<std::size_t>(c)] * direction);
    } else if (kids.size() > 1) {
      observed.clear();
      for (const int c : kids) observed.push_back(offset(motion, f, c));
      const auto& t = bones.shape[static_cast<std::size_t>(j)];
      const Eigen::Matrix3d r = best_fit_rotation(t, observed);
      for (std::size_t i = 0; i < kids.size(); ++i) out.set_joint(f, kids[i], at + r * t[i]);
    }
  }
}

}  // namespace

Eigen::Matrix3d best_fit_rotation(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) covariance += from[i] * to[i].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d correction = Eigen::Matrix3d::Identity();
  correction(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixV() * correction * svd.matrixU().transpose();
}

RigidBonesFit fit_rigid_bones(const Motion& motion, std::string_view source) {
  motion.validate(source);
  const int frames = motion.frame_count();
  const Children children = segment_children();
  BoneModel bones = median_bones(motion, source);
  for (int j = 0; j < kit::kJointCount; ++j) {
    const auto& kids = children[static_cast<std::size_t>(j)];
    if (kids.size() >= 2)
      bones.shape[static_cast<std::size_t>(j)] = segment_template(motion, kids, bones);
  }

  RigidBonesFit fit{motion, 0.0};
  std::vector<Vec3> observed;
  for (int f = 0; f < frames; ++f) {
    place_frame(motion, f, children, bones, observed, fit.motion);
    for (int j = 0; j < kit::kJointCount; ++j) {
      fit.max_change_mm =
          std::max(fit.max_change_mm, (fit.motion.joint(f, j) - motion.joint(f, j)).norm());
    }
  }
  return fit;
}

}  // namespace jl2p
