// The shipped model's 8 fidelity sentences (retarget/tests/fidelity_measures.hpp) retargeted to
// the shipped robots: redundant yaw joints stay still, limbs stay still where the person's do,
// the frames are reached and closely, and time scaling is what makes the fast ones reachable.
// Deterministic: the shipped model and mappings, no random draws. bench/retarget_fidelity.sh
// prints the same measures as a table (bench/RESULTS.md).
#include <gtest/gtest.h>

#include <filesystem>

#include "fidelity_measures.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/model/text_to_motion.hpp"

namespace jl2p {
namespace {

const std::filesystem::path kSource = JL2P_SOURCE_DIR;

class RetargetFidelity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const model::TrainedModel model =
        model::TrainedModel::load(kSource / "models/jl2p_procedural.jl2pmodel");
    model::TextToMotion generator(model);
    motions_ = new std::vector<Motion>(generator.generate(testing::fidelity_sentences(), 4.0));
  }
  static void TearDownTestSuite() {
    delete motions_;
    motions_ = nullptr;
  }
  static const Motion& motion(int sentence) {
    return (*motions_)[static_cast<std::size_t>(sentence)];
  }
  static const testing::FidelitySpec& spec_of(const std::string& robot) {
    for (const auto& spec : testing::fidelity_specs())
      if (spec.robot == robot) return spec;
    throw std::invalid_argument(robot);
  }
  static Mapping mapping_of(const std::string& robot) {
    return load_mapping(kSource / "config/robots" / (robot + "_mapping.yaml"));
  }
  static std::vector<Motion>* motions_;
};
std::vector<Motion>* RetargetFidelity::motions_ = nullptr;

struct Bounds {
  double yaw_excess_deg, still_range_deg, still_velocity_share, unreachable_share, p95_mm;
};

void expect_within(const std::string& robot, const Bounds& bounds,
                   const std::vector<Motion>& motions) {
  const testing::FidelitySpec* spec = nullptr;
  for (const auto& s : testing::fidelity_specs())
    if (s.robot == robot) spec = &s;
  ASSERT_NE(spec, nullptr);
  const Mapping mapping = load_mapping(kSource / "config/robots" / (robot + "_mapping.yaml"));
  int frames = 0;
  int unreachable = 0;
  for (const int s : spec->sentences) {
    const Motion& motion = motions[static_cast<std::size_t>(s)];
    const RetargetResult r = retarget_motion(mapping, motion, "sentence");
    const testing::FidelityMeasures m = testing::measure_fidelity(*spec, mapping, r);
    const std::string what =
        robot + ": " + testing::fidelity_sentences()[static_cast<std::size_t>(s)];
    EXPECT_LE(m.worst_yaw_excess_deg, bounds.yaw_excess_deg) << what << " " << m.worst_yaw_joint;
    EXPECT_LE(m.worst_still_range_deg, bounds.still_range_deg)
        << what << " " << m.worst_still_joint;
    EXPECT_LE(m.worst_still_velocity_share, bounds.still_velocity_share) << what;
    EXPECT_LE(m.p95_error_mm, bounds.p95_mm) << what;
    EXPECT_GE(m.time_scale, 1.0) << what;
    EXPECT_LE(m.time_scale, 3.0) << what;
    frames += m.frames;
    unreachable += m.unreachable_frames;
  }
  // Over all the sentences (a deep squat leaves the humanoid's thighs 16 deg off the person's
  // in 3 of its 52 frames: its proportions differ).
  EXPECT_LE(unreachable, bounds.unreachable_share * frames) << robot;
}

// The targets: yaw <= 5 deg beyond the person's, still limbs <= 15 deg and 30% of the
// velocity limit, <= 5% of the frames out of reach, p95 <= 30 mm on the reached frames.
TEST_F(RetargetFidelity, UpperBodyMeetsEveryTarget) {
  expect_within("upper_body_11dof", {5.0, 15.0, 0.30, 0.05, 30.0}, *motions_);
}

// The humanoid's legs fall short of the still-limb target in "raises both arms" (28 deg at the
// ankle): the person's ankle stays within 100 mm of the hip, but their knee bends 19 deg and
// their foot pitches 18 deg, which the robot shows. The arms meet it (checked on its own below).
TEST_F(RetargetFidelity, HumanoidMeetsTheTargetsButTheStillLegsShowThePersonsKnee) {
  expect_within("humanoid_20dof", {5.0, 30.0, 0.35, 0.05, 30.0}, *motions_);
  testing::FidelitySpec arms = spec_of("humanoid_20dof");
  arms.limbs.resize(2);  // the arms only
  const Mapping mapping = mapping_of("humanoid_20dof");
  for (const int s : arms.sentences) {
    const RetargetResult r = retarget_motion(mapping, motion(s), "sentence");
    const testing::FidelityMeasures m = testing::measure_fidelity(arms, mapping, r);
    EXPECT_LE(m.worst_still_range_deg, 15.0) << s << " " << m.worst_still_joint;
    EXPECT_LE(m.worst_still_velocity_share, 0.30) << s;
  }
}

// The 5-DOF desk arm cannot point its gripper out of its own vertical plane, and the raised arm
// is out of its reach: more frames are unreachable than the target allows (about 20%).
TEST_F(RetargetFidelity, So100ArmKeepsItsReachedFramesClose) {
  expect_within("so100_arm", {0.0, 0.0, 0.0, 0.25, 30.0}, *motions_);
}

// Without time scaling the waving arm lags behind (the wave needs about twice the arm's speed)
// and most frames are out of reach; with it, none are.
TEST_F(RetargetFidelity, TimeScalingIsWhatMakesTheWaveReachable) {
  const Mapping mapping = mapping_of("upper_body_11dof");
  RetargetOptions none;
  none.time_scaling = TimeScalingMode::kNone;
  const RetargetResult lagging = retarget_motion(mapping, motion(0), "wave", none);
  const RetargetResult scaled = retarget_motion(mapping, motion(0), "wave");
  EXPECT_GT(lagging.ik.unreachable_frames.size(), lagging.ik.frames.size() / 2);
  EXPECT_TRUE(scaled.ik.unreachable_frames.empty());
  EXPECT_EQ(lagging.time_scale, 1.0);
  EXPECT_GT(scaled.time_scale, 1.3);
  EXPECT_TRUE(summarise_fidelity(mapping, scaled).follows());
  EXPECT_FALSE(summarise_fidelity(mapping, lagging).follows());
}

}  // namespace
}  // namespace jl2p
