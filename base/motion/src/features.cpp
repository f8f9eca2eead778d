#include "jl2p/motion/features.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

using Vec3 = Eigen::Vector3d;

// Gaussian smoothing along time with edge replication (scipy's gaussian_filter1d,
// mode 'nearest', truncate 4 sigma).
std::vector<Vec3> gaussian_smooth(const std::vector<Vec3>& values, double sigma) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
    throw InputError("facing smoothing",
                     "sigma must be a finite number >= 0, got " + format_number(sigma));
  }
  // Under a twentieth of a frame the neighbours weigh less than e^-200: no smoothing (and no
  // 0 / 0 at the kernel's centre for a sigma that underflows when squared).
  if (sigma < 0.05 || values.size() < 2) return values;
  // Past the ends the edge value repeats, so a kernel wider than the motion changes nothing.
  const int radius =
      static_cast<int>(std::min(4.0 * sigma + 0.5, 4.0 * static_cast<double>(values.size())));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  double total = 0;
  for (int k = -radius; k <= radius; ++k) {
    kernel[static_cast<std::size_t>(k + radius)] = std::exp(-0.5 * k * k / (sigma * sigma));
    total += kernel[static_cast<std::size_t>(k + radius)];
  }
  for (double& w : kernel) w /= total;
  const int n = static_cast<int>(values.size());
  std::vector<Vec3> smoothed(values.size(), Vec3::Zero());
  for (int i = 0; i < n; ++i) {
    for (int k = -radius; k <= radius; ++k) {
      const int source = std::clamp(i + k, 0, n - 1);
      smoothed[static_cast<std::size_t>(i)] +=
          kernel[static_cast<std::size_t>(k + radius)] * values[static_cast<std::size_t>(source)];
    }
  }
  return smoothed;
}

// Holden's soft minimum (softness 0.5): min - log(0.5 + exp(min - max)).
double soft_minimum(const std::vector<double>& values) {
  const auto [lowest, highest] = std::minmax_element(values.begin(), values.end());
  return *lowest - std::log(0.5 + std::exp(*lowest - *highest));
}

double floor_height(const Motion& motion) {
  std::vector<double> lowest_foot(static_cast<std::size_t>(motion.frame_count()));
  for (int f = 0; f < motion.frame_count(); ++f) {
    double lowest = motion.joint(f, kContactJoints[0]).y();
    for (const int j : kContactJoints) lowest = std::min(lowest, motion.joint(f, j).y());
    lowest_foot[static_cast<std::size_t>(f)] = lowest;
  }
  return soft_minimum(lowest_foot);
}

Eigen::Matrix3d yaw_rotation(double angle) {
  return Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix();
}

double wrap_angle(double angle) {
  return std::remainder(angle, 2 * std::numbers::pi);
}

}  // namespace

const std::array<std::string, kFeatureDim>& feature_names() {
  static const std::array<std::string, kFeatureDim> names = [] {
    std::array<std::string, kFeatureDim> n;
    n[kFeatureRootHeight] = "root_ty";
    for (int j = 1; j < kit::kJointCount; ++j) {
      for (int a = 0; a < 3; ++a) {
        n[static_cast<std::size_t>(feature_column(j, a))] =
            std::string(kit::kJointNames[static_cast<std::size_t>(j)]) + "_t" + "xyz"[a];
      }
    }
    n[kFeatureVelocityX] = "root_Vx";
    n[kFeatureVelocityZ] = "root_Vz";
    n[kFeatureYawVelocity] = "root_Ry";
    n[kFeatureContacts + 0] = "feet_l1";
    n[kFeatureContacts + 1] = "feet_l2";
    n[kFeatureContacts + 2] = "feet_r1";
    n[kFeatureContacts + 3] = "feet_r2";
    return n;
  }();
  return names;
}

std::vector<double> facing_headings(const Motion& motion, double sigma_frames) {
  std::vector<Vec3> forward(static_cast<std::size_t>(motion.frame_count()));
  for (int f = 0; f < motion.frame_count(); ++f) {
    Vec3 across = (motion.joint(f, kit::kLH) - motion.joint(f, kit::kRH)) +
                  (motion.joint(f, kit::kLS) - motion.joint(f, kit::kRS));
    across.y() = 0;
    // Left is +X when facing +Z with y up: forward = left x up.
    forward[static_cast<std::size_t>(f)] =
        across.norm() > 1e-9 ? Vec3(across.normalized().cross(Vec3::UnitY())) : Vec3::UnitZ();
  }
  forward = gaussian_smooth(forward, sigma_frames);
  std::vector<double> headings(forward.size());
  for (std::size_t f = 0; f < forward.size(); ++f)
    headings[f] = std::atan2(forward[f].x(), forward[f].z());
  return headings;
}

FeatureMatrix motion_to_features(const Motion& motion, const FeatureOptions& options) {
  motion.validate("motion for features");
  const int frames = motion.frame_count();
  const double floor = floor_height(motion);
  const std::vector<double> heading = facing_headings(motion, options.facing_sigma_frames);
  FeatureMatrix features(frames, kFeatureDim);
  features.setZero();
  for (int f = 0; f < frames; ++f) {
    const Eigen::Matrix3d to_local = yaw_rotation(-heading[static_cast<std::size_t>(f)]);
    const Vec3 reference(motion.joint(f, kit::kRoot).x(), floor, motion.joint(f, kit::kRoot).z());
    features(f, kFeatureRootHeight) = motion.joint(f, kit::kRoot).y() - floor;
    for (int j = 1; j < kit::kJointCount; ++j) {
      const Vec3 local = to_local * (motion.joint(f, j) - reference);
      for (int a = 0; a < 3; ++a) features(f, feature_column(j, a)) = local[a];
    }
  }
  // Velocities from frame f to f + 1; the last frame repeats the one before.
  for (int f = 0; f + 1 < frames; ++f) {
    const Eigen::Matrix3d next_to_local = yaw_rotation(-heading[static_cast<std::size_t>(f + 1)]);
    const Vec3 step =
        next_to_local * (motion.joint(f + 1, kit::kRoot) - motion.joint(f, kit::kRoot));
    features(f, kFeatureVelocityX) = step.x();
    features(f, kFeatureVelocityZ) = step.z();
    features(f, kFeatureYawVelocity) = -wrap_angle(heading[static_cast<std::size_t>(f + 1)] -
                                                   heading[static_cast<std::size_t>(f)]);
  }
  // Contacts: slow and near the joint's lowest height of the motion.
  for (int c = 0; c < 4; ++c) {
    const int joint = kContactJoints[static_cast<std::size_t>(c)];
    double lowest = motion.joint(0, joint).y();
    for (int f = 0; f < frames; ++f) lowest = std::min(lowest, motion.joint(f, joint).y());
    for (int f = 0; f + 1 < frames; ++f) {
      const double speed =
          (motion.joint(f + 1, joint) - motion.joint(f, joint)).norm() * motion.fps();
      const bool contact = speed < options.contact_speed_mm_per_s &&
                           motion.joint(f, joint).y() - lowest < options.contact_height_mm;
      features(f, kFeatureContacts + c) = contact ? 1.0 : 0.0;
    }
    if (frames == 1)
      features(0, kFeatureContacts + c) =
          motion.joint(0, joint).y() - lowest < options.contact_height_mm ? 1.0 : 0.0;
  }
  if (frames > 1) {
    features.block<1, 7>(frames - 1, kFeatureVelocityX) =
        features.block<1, 7>(frames - 2, kFeatureVelocityX);
  }
  return features;
}

FeatureMatrix mirrored_features(const FeatureMatrix& features) {
  FeatureMatrix out = features;
  for (int joint = 1; joint < kit::kJointCount; ++joint) {
    const int partner = kit::kMirror[static_cast<std::size_t>(joint)];
    out.col(feature_column(joint, 0)) = -features.col(feature_column(partner, 0));
    for (int axis = 1; axis < 3; ++axis)
      out.col(feature_column(joint, axis)) = features.col(feature_column(partner, axis));
  }
  out.col(kFeatureVelocityX) = -features.col(kFeatureVelocityX);
  out.col(kFeatureYawVelocity) = -features.col(kFeatureYawVelocity);
  // Contacts LA, LF, RA, RF: the left pair becomes the right pair.
  for (int k = 0; k < 2; ++k) {
    out.col(kFeatureContacts + k) = features.col(kFeatureContacts + 2 + k);
    out.col(kFeatureContacts + 2 + k) = features.col(kFeatureContacts + k);
  }
  return out;
}

Motion features_to_motion(const FeatureMatrix& features, double fps) {
  if (features.rows() == 0) throw InputError("features", "no frames");
  if (!features.allFinite()) throw InputError("features", "a value is not a finite number");
  const int frames = static_cast<int>(features.rows());
  Motion motion(frames, fps);
  double heading = 0;
  Vec3 reference = Vec3::Zero();
  for (int f = 0; f < frames; ++f) {
    const Eigen::Matrix3d to_world = yaw_rotation(heading);
    motion.set_joint(f, kit::kRoot, reference + Vec3(0, features(f, kFeatureRootHeight), 0));
    for (int j = 1; j < kit::kJointCount; ++j) {
      const Vec3 local(features(f, feature_column(j, 0)), features(f, feature_column(j, 1)),
                       features(f, feature_column(j, 2)));
      motion.set_joint(f, j, reference + to_world * local);
    }
    heading -= features(f, kFeatureYawVelocity);
    reference += yaw_rotation(heading) *
                 Vec3(features(f, kFeatureVelocityX), 0, features(f, kFeatureVelocityZ));
  }
  motion.validate("motion from features");
  return motion;
}

Motion canonical_motion(const Motion& motion, const FeatureOptions& options) {
  motion.validate("motion for features");
  const double floor = floor_height(motion);
  const double heading = facing_headings(motion, options.facing_sigma_frames).front();
  const Eigen::Matrix3d turn = yaw_rotation(-heading);
  const Vec3 origin(motion.joint(0, kit::kRoot).x(), floor, motion.joint(0, kit::kRoot).z());
  Motion canonical(motion.frame_count(), motion.fps());
  canonical.labels() = motion.labels();
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j)
      canonical.set_joint(f, j, turn * (motion.joint(f, j) - origin));
  }
  return canonical;
}

}  // namespace jl2p
