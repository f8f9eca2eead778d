#include "jl2p/motion/features.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "jl2p/motion/bvh.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/motion/normaliser.hpp"
#include "jl2p/motion/resample.hpp"
#include "jl2p/testing/shared_data.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"
#include "test_motions.hpp"

namespace jl2p {
namespace {

double max_joint_error_mm(const Motion& a, const Motion& b) {
  EXPECT_EQ(a.frame_count(), b.frame_count());
  double worst = 0;
  for (int f = 0; f < std::min(a.frame_count(), b.frame_count()); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j)
      worst = std::max(worst, (a.joint(f, j) - b.joint(f, j)).norm());
  }
  return worst;
}

Motion kit_00001(const std::filesystem::path& data, KitScale scale) {
  return kit_motion_from_mmm(load_mmm_model(data / "kit-ml/mmm_reference_model.xml"),
                             load_mmm_motion(data / "kit-ml/00001_mmm.xml"), scale, "00001");
}

TEST(Features, ColumnNamesMatchTheAuthorsStatistics) {
  const auto& names = feature_names();
  EXPECT_EQ(names[0], "root_ty");
  EXPECT_EQ(names[1], "BP_tx");
  EXPECT_EQ(names[static_cast<std::size_t>(feature_column(kit::kRF, 2))], "RF_tz");
  EXPECT_EQ(names[61], "root_Vx");
  EXPECT_EQ(names[63], "root_Ry");
  EXPECT_EQ(names[67], "feet_r2");
}

TEST(Features, SyntheticTurningMotionRoundTripsWithAndWithoutFacingSmoothing) {
  // 1.5 turns while walking: headings wrap across +-180 degrees.
  const Motion motion = testing::make_rigid_motion(150, 12.5, kBvhParents, 540.0);
  for (const double sigma : {0.0, 20.0}) {
    FeatureOptions options;
    options.facing_sigma_frames = sigma;
    const FeatureMatrix features = motion_to_features(motion, options);
    ASSERT_EQ(features.rows(), 150);
    const Motion back = features_to_motion(features, 12.5);
    EXPECT_LT(max_joint_error_mm(back, canonical_motion(motion, options)), 1e-6)
        << "sigma " << sigma;
  }
}

// A facing smoothing that is not a finite number >= 0 is an error, not a crash (NaN used to
// size the kernel); a sigma far wider than the motion works like one as wide.
TEST(Features, AFacingSigmaThatIsNotANumberIsAnError) {
  const Motion motion = testing::make_rigid_motion(30, 12.5, kBvhParents, 90.0);
  for (const double sigma :
       {std::nan(""), -std::nan(""), -1.0, std::numeric_limits<double>::infinity()}) {
    FeatureOptions options;
    options.facing_sigma_frames = sigma;
    EXPECT_THROW(motion_to_features(motion, options), InputError) << sigma;
  }
  FeatureOptions huge;
  huge.facing_sigma_frames = 1e300;
  EXPECT_EQ(motion_to_features(motion, huge).rows(), 30);
  // One so small that its square underflows smooths nothing (it used to make the kernel 0 / 0).
  FeatureOptions tiny, none;
  tiny.facing_sigma_frames = 1e-200;
  none.facing_sigma_frames = 0.0;
  EXPECT_TRUE(motion_to_features(motion, tiny).isApprox(motion_to_features(motion, none)));
}

TEST(Features, RealWalkRoundTripsAt100HzAnd12Point5Hz) {
  JL2P_REQUIRE_SHARED_DATA(data);
  const Motion walk = kit_00001(data, KitScale::kSubjectHeight);
  for (const Motion& motion : {walk, subsample(walk, 8), subsample(walk, 12)}) {
    // Without smoothing the facing of frame 0 is the importer's: the motion comes back in
    // place, only lowered onto the floor.
    FeatureOptions raw;
    raw.facing_sigma_frames = 0;
    const Motion back = features_to_motion(motion_to_features(motion, raw), motion.fps());
    Motion lowered = motion;
    const double shift = lowered.joint(0, kit::kRoot).y() - back.joint(0, kit::kRoot).y();
    for (int f = 0; f < lowered.frame_count(); ++f) {
      for (int j = 0; j < kit::kJointCount; ++j) lowered.positions()(f, 3 * j + 1) -= shift;
    }
    EXPECT_LT(max_joint_error_mm(back, lowered), 1e-6);
    EXPECT_GT(shift, 20.0);  // the floor is the toes' height, above the lab floor
    EXPECT_LT(shift, 60.0);
    // With smoothing (the authors' sigma 20) the round trip is exact up to the frame-0 heading.
    const Motion smoothed_back = features_to_motion(motion_to_features(motion), motion.fps());
    EXPECT_LT(max_joint_error_mm(smoothed_back, canonical_motion(motion)), 1e-6);
    EXPECT_LT(max_joint_error_mm(smoothed_back, lowered), 100.0);  // a few degrees of heading
  }
}

// The motion reflected in x (the body's sagittal plane) with left and right joints swapped.
Motion reflected_motion(const Motion& motion) {
  Motion out = motion;
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j) {
      Eigen::Vector3d p = motion.joint(f, kit::kMirror[static_cast<std::size_t>(j)]);
      p.x() = -p.x();
      out.set_joint(f, j, p);
    }
  }
  return out;
}

TEST(Features, MirroredFeaturesAreTheFeaturesOfTheReflectedMotion) {
  JL2P_REQUIRE_SHARED_DATA(data);
  const Motion walk = subsample(kit_00001(data, KitScale::kSubjectHeight), 8);
  const Motion turn = testing::make_rigid_motion(150, 12.5, kBvhParents, 540.0);
  for (const Motion* motion : {&walk, &turn}) {
    const FeatureMatrix features = motion_to_features(*motion);
    const FeatureMatrix mirrored = mirrored_features(features);
    const FeatureMatrix expected = motion_to_features(reflected_motion(*motion));
    EXPECT_LT((mirrored - expected).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_EQ(mirrored_features(mirrored), features);
    // A turn to one side is a turn to the other; a step to the right one to the left.
    EXPECT_NEAR(mirrored.col(kFeatureYawVelocity).sum(), -features.col(kFeatureYawVelocity).sum(),
                1e-9);
  }
}

TEST(Features, WalkingForwardHasForwardVelocityAndAlternatingFootContacts) {
  JL2P_REQUIRE_SHARED_DATA(data);
  const Motion walk = subsample(kit_00001(data, KitScale::kSubjectHeight), 8);
  const FeatureMatrix features = motion_to_features(walk);
  // Root moves along +Z in its own facing frame, ~1.4 m in total; turns little.
  EXPECT_NEAR(features.col(kFeatureVelocityZ).head(features.rows() - 1).sum(), 1360.0, 80.0);
  EXPECT_LT(std::abs(features.col(kFeatureYawVelocity).sum()), 0.3);
  // Every foot joint is in contact some of the time and off the floor some of the time.
  for (int c = 0; c < 4; ++c) {
    const double share = features.col(kFeatureContacts + c).mean();
    EXPECT_GT(share, 0.2) << c;
    EXPECT_LT(share, 0.95) << c;
  }
}

// The authors' per-dimension statistics over their training split, mirrored into jl2p's frame.
struct AuthorsStats {
  std::vector<std::string> names;
  std::vector<double> mean;
  std::vector<double> variance;
};

std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  return cells;
}

AuthorsStats load_authors_stats(const std::filesystem::path& data) {
  AuthorsStats stats;
  for (const bool mean : {true, false}) {
    std::ifstream in(data / (std::string("kit-ml/stats/") + (mean ? "mean" : "variance") +
                             "_11212_0_rifke_KITMocap_8.csv"));
    std::string header, values;
    std::getline(in, header);
    std::getline(in, values);
    const auto names = csv_cells(header);
    const auto numbers = csv_cells(values);
    stats.names.assign(names.begin() + 1, names.end());  // the first column is the row index
    auto& target = mean ? stats.mean : stats.variance;
    for (std::size_t i = 1; i < numbers.size(); ++i) target.push_back(std::stod(numbers[i]));
  }
  return stats;
}

TEST(Features, RealWalkLiesWithinTheAuthorsFeatureDistribution) {
  JL2P_REQUIRE_SHARED_DATA(data);
  const AuthorsStats stats = load_authors_stats(data);
  ASSERT_EQ(stats.names.size(), static_cast<std::size_t>(kFeatureDim));
  for (int d = 0; d < kFeatureDim; ++d)
    EXPECT_EQ(stats.names[static_cast<std::size_t>(d)],
              feature_names()[static_cast<std::size_t>(d)]);
  // The authors computed features at 100 Hz on the unscaled (1 m) model.
  const FeatureMatrix features = motion_to_features(kit_00001(data, KitScale::kReference));
  const Eigen::Matrix<double, 1, kFeatureDim> ours = features.colwise().mean();
  // Known difference: the authors' shoulders sit 114 / 94 mm from the spine and BLN 40 mm
  // above BT, where the MMM model puts them 197 mm out and 232 mm up (collar segment, 188 mm,
  // and clavicles, 87 mm); jl2p follows the model. Contacts use other thresholds (theirs are
  // almost always 0). Every other dimension of this walk lies within 2 SD of their mean.
  for (int d = 0; d < kFeatureContacts; ++d) {
    const std::string& name = feature_names()[static_cast<std::size_t>(d)];
    if (name == "LS_tx" || name == "RS_tx") continue;
    // Their data is mirrored: z and yaw flip sign.
    const bool flips = name.ends_with("_tz") || name == "root_Vz" || name == "root_Ry";
    const double mean = ours(d) * (flips ? -1.0 : 1.0);
    const double sd = std::sqrt(stats.variance[static_cast<std::size_t>(d)]);
    EXPECT_LT(std::abs(mean - stats.mean[static_cast<std::size_t>(d)]), 2.0 * sd + 1e-3)
        << name << ": ours " << mean << ", theirs " << stats.mean[static_cast<std::size_t>(d)]
        << " +- " << sd;
  }
  // Hip width and root height of the 1 m model match theirs closely.
  EXPECT_NEAR(ours(feature_column(kit::kLH, 0)),
              stats.mean[static_cast<std::size_t>(feature_column(kit::kLH, 0))], 3.0);
  EXPECT_NEAR(ours(kFeatureRootHeight), stats.mean[kFeatureRootHeight], 50.0);
}

TEST(FeatureNormaliser, FitsMeanAndPopulationVarianceAndInverts) {
  FeatureMatrix a = FeatureMatrix::Zero(2, kFeatureDim);
  FeatureMatrix b = FeatureMatrix::Zero(1, kFeatureDim);
  for (int d = 0; d < kFeatureDim - 1; ++d) {  // the last dimension stays constant 0
    a(0, d) = 1.0 + d;
    a(1, d) = 2.0 + d;
    b(0, d) = 6.0 + d;
  }
  const FeatureNormaliser normaliser = FeatureNormaliser::fit({a, b});
  EXPECT_DOUBLE_EQ(normaliser.mean()(5), 3.0 + 5);
  EXPECT_DOUBLE_EQ(normaliser.variance()(5), (4.0 + 1.0 + 9.0) / 3.0);  // population, not sample
  EXPECT_DOUBLE_EQ(normaliser.variance()(kFeatureDim - 1), 1e-30);
  const FeatureMatrix z = normaliser.normalise(a);
  EXPECT_NEAR(z(0, 5), (1.0 + 5 - 8.0) / (1e-8 + std::sqrt(14.0 / 3.0)), 1e-12);
  EXPECT_TRUE(z.allFinite());
  EXPECT_LT((normaliser.denormalise(z) - a).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_THROW(FeatureNormaliser::fit({}), InputError);
}

TEST(FeatureNormaliser, SavesAndLoadsAndRejectsDamagedFiles) {
  testing::TempDir dir;
  const Motion motion = testing::make_rigid_motion(40, 12.5, kBvhParents, 90.0);
  const FeatureNormaliser normaliser = FeatureNormaliser::fit({motion_to_features(motion)});
  normaliser.save(dir / "norm.bin", Overwrite::kRefuse);
  const FeatureNormaliser back = FeatureNormaliser::load(dir / "norm.bin");
  EXPECT_EQ(back.mean(), normaliser.mean());
  EXPECT_EQ(back.variance(), normaliser.variance());
  EXPECT_THROW(normaliser.save(dir / "norm.bin", Overwrite::kRefuse), InputError);
  std::filesystem::resize_file(dir / "norm.bin", std::filesystem::file_size(dir / "norm.bin") - 8);
  EXPECT_THROW(FeatureNormaliser::load(dir / "norm.bin"), InputError);
}

}  // namespace
}  // namespace jl2p
