#include "jl2p/corpus/procedural.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "jl2p/checker/checker.hpp"
#include "jl2p/corpus/synth.hpp"
#include "jl2p/motion/bvh.hpp"

namespace jl2p {
namespace {

constexpr int kSamples = 150;

TEST(Procedural, MotionsAreKinematicallyPlausible) {
  for (int i = 0; i < kSamples; ++i) {
    const SynthSample sample = synth_sample(11, static_cast<std::uint64_t>(i), 12.5);
    const Motion& motion = sample.motion.motion;
    ASSERT_NO_THROW(motion.validate(sample.id));
    ASSERT_EQ(motion.labels().size(), static_cast<std::size_t>(motion.frame_count()));
    // Constant bones along the BVH hierarchy (so the BVH export is exact, too).
    for (int j = 1; j < kit::kJointCount; ++j) {
      const int parent = kBvhParents[static_cast<std::size_t>(j)];
      const double first = (motion.joint(0, j) - motion.joint(0, parent)).norm();
      for (int f = 1; f < motion.frame_count(); ++f) {
        ASSERT_NEAR((motion.joint(f, j) - motion.joint(f, parent)).norm(), first, 1e-6)
            << sample.id << " " << kit::kJointNames[static_cast<std::size_t>(j)] << " frame " << f;
      }
    }
    for (int f = 0; f < motion.frame_count(); ++f) {
      for (int j = 0; j < kit::kJointCount; ++j)
        ASSERT_GE(motion.joint(f, j).y(), -1e-6) << sample.id << " below the floor";
      if (f > 0) {
        // No joint faster than 14 m/s, i.e. no jumps between frames: the swinging foot of the
        // fastest run (4.9 m/s) peaks at about 13 m/s over a 12.5 Hz frame, a throwing wrist at
        // about 10 m/s.
        for (int j = 0; j < kit::kJointCount; ++j) {
          ASSERT_LT((motion.joint(f, j) - motion.joint(f - 1, j)).norm() * motion.fps(), 14000.0)
              << sample.id << " frame " << f;
        }
      }
    }
    // Starts at the origin facing +Z, left hip on +X, head above the pelvis.
    EXPECT_NEAR(motion.joint(0, kit::kRoot).x(), 0.0, 20.0) << sample.id;
    EXPECT_NEAR(motion.joint(0, kit::kRoot).z(), 0.0, 20.0) << sample.id;
    EXPECT_GT(motion.joint(0, kit::kLH).x(), motion.joint(0, kit::kRH).x());
    EXPECT_GT(motion.joint(0, kit::kBUN).y(), motion.joint(0, kit::kBP).y());
    std::ostringstream bvh;
    EXPECT_LT(write_motion_bvh(bvh, motion).max_error_mm, 1e-6) << sample.id;
  }
}

TEST(Procedural, SubjectsVaryInSizeAndTheSameSeedGivesTheSameMotion) {
  double shortest = 1e9;
  double tallest = 0;
  for (int i = 0; i < 60; ++i) {
    const SynthSample sample = synth_sample(5, static_cast<std::uint64_t>(i), 12.5);
    shortest = std::min(shortest, sample.height_mm);
    tallest = std::max(tallest, sample.height_mm);
    EXPECT_GE(sample.height_mm, 1550.0);
    EXPECT_LE(sample.height_mm, 1950.0);
  }
  EXPECT_LT(shortest, 1620.0);
  EXPECT_GT(tallest, 1880.0);
  const SynthSample a = synth_sample(5, 17, 12.5);
  const SynthSample b = synth_sample(5, 17, 12.5);
  EXPECT_EQ(a.motion.motion.positions(), b.motion.motion.positions());
  EXPECT_EQ(a.text.sentence, b.text.sentence);
  EXPECT_NE(
      synth_sample(6, 17, 12.5).text.sentence + std::to_string(synth_sample(6, 17, 12.5).height_mm),
      a.text.sentence + std::to_string(a.height_mm));
}

// Canonical variation: a fully stated meaning on one subject is one motion, whatever the
// generator; varied, the same meaning differs from draw to draw.
TEST(Procedural, CanonicalVariationMakesOneMotionPerMeaningAndSubject) {
  std::mt19937_64 body_rng(8);
  const BodyShape body = make_body(1700, body_rng);
  const std::vector<Clause> clauses = {
      {Action::kWalk, Direction::kForward, Speed::kSlow, 5, Side::kNone, 0, Rotation::kNone},
      {Action::kJog, Direction::kBackward, Speed::kNormal, 6, Side::kNone, 0, Rotation::kNone},
      {Action::kWave, Direction::kNone, Speed::kNone, 3, Side::kRight, 0, Rotation::kNone},
      {Action::kJump, Direction::kForward, Speed::kNone, 2, Side::kNone, 0, Rotation::kNone},
      {Action::kTurn, Direction::kLeft, Speed::kNone, 0, Side::kNone, 90, Rotation::kNone},
      {Action::kKneel, Direction::kNone, Speed::kNone, 0, Side::kNone, 0, Rotation::kNone},
      {Action::kRaiseArms, Direction::kNone, Speed::kNone, 0, Side::kBoth, 0, Rotation::kNone},
      {Action::kCircle, Direction::kNone, Speed::kNormal, 0, Side::kNone, 360,
       Rotation::kClockwise},
      {Action::kWalk, Direction::kLeft, Speed::kNormal, 4, Side::kNone, 0, Rotation::kNone},
      {Action::kRun, Direction::kForward, Speed::kFast, 8, Side::kNone, 0, Rotation::kNone},
      {Action::kHop, Direction::kNone, Speed::kNone, 3, Side::kLeft, 0, Rotation::kNone},
      {Action::kKick, Direction::kNone, Speed::kNone, 0, Side::kRight, 0, Rotation::kNone},
      {Action::kSquat, Direction::kNone, Speed::kNone, 0, Side::kNone, 0, Rotation::kNone},
      {Action::kBow, Direction::kNone, Speed::kNone, 0, Side::kNone, 0, Rotation::kNone},
      {Action::kStand, Direction::kNone, Speed::kNone, 0, Side::kNone, 0, Rotation::kNone},
  };
  for (const Clause& clause : clauses) {
    Meaning meaning;
    meaning.clauses.push_back(clause);
    std::mt19937_64 first(1), second(2);
    const Motion a = animate(meaning, body, 12.5, first, Variation::kCanonical).motion;
    const Motion b = animate(meaning, body, 12.5, second, Variation::kCanonical).motion;
    ASSERT_EQ(a.frame_count(), b.frame_count()) << action_name(clause.action);
    EXPECT_EQ(a.positions(), b.positions()) << action_name(clause.action);
    EXPECT_TRUE(check_meaning(a, meaning).satisfied)
        << action_name(clause.action) << ": " << check_meaning(a, meaning).reason;
    std::mt19937_64 third(1), fourth(2);
    const Motion c = animate(meaning, body, 12.5, third).motion;
    const Motion d = animate(meaning, body, 12.5, fourth).motion;
    EXPECT_FALSE(c.frame_count() == d.frame_count() && c.positions() == d.positions())
        << action_name(clause.action);
  }
}

// The canonical corpus keeps each sample's meaning, sentence and subject, and the checker
// agrees with every one of its motions.
TEST(Procedural, CanonicalSamplesKeepTheirTextAndPassTheChecker) {
  for (std::uint64_t i = 0; i < 200; ++i) {
    const SynthSample varied = synth_sample(21, i, 12.5);
    const SynthSample canonical = synth_sample(21, i, 12.5, {.variation = Variation::kCanonical});
    EXPECT_EQ(canonical.text.sentence, varied.text.sentence);
    EXPECT_EQ(canonical.height_mm, varied.height_mm);
    const CheckResult check = check_meaning(canonical.motion.motion, canonical.text.stated);
    EXPECT_TRUE(check.satisfied) << canonical.id << " '" << canonical.text.sentence
                                 << "': " << check.reason;
  }
}

TEST(Procedural, WalkingCoversTheDistanceItsStepsImply) {
  std::mt19937_64 rng(3);
  const BodyShape body = make_body(1750, rng);
  Meaning walk;
  walk.clauses.push_back(
      {Action::kWalk, Direction::kForward, Speed::kNormal, 6, Side::kNone, 0, Rotation::kNone});
  const ProceduralMotion result = animate(walk, body, 25.0, rng);
  const Motion& motion = result.motion;
  ASSERT_EQ(result.clauses.size(), 1u);
  const double speed = result.clauses[0].speed_mm_per_s;
  const SpeedBand band = locomotion_speed_band(Action::kWalk, Speed::kNormal);
  EXPECT_GE(speed, band.low);
  EXPECT_LE(speed, band.high);
  const Eigen::Vector3d travel =
      motion.joint(motion.frame_count() - 1, kit::kRoot) - motion.joint(0, kit::kRoot);
  EXPECT_GT(travel.z(), 5 * 0.5 * speed);  // 5 step lengths of at least half a second
  EXPECT_LT(std::abs(travel.x()), 50.0);
  Meaning bad;
  bad.clauses.push_back(
      {Action::kTurn, Direction::kLeft, Speed::kNone, 0, Side::kNone, 45, Rotation::kNone});
  EXPECT_THROW(animate(bad, body, 25.0, rng), std::invalid_argument);
}

}  // namespace
}  // namespace jl2p
