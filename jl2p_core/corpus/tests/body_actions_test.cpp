// Tests of the trunk actions' animation (issue 30): pick up, lift, bend, sit and stand up are
// kinematically plausible (rigid bones, planted feet above the floor, human knees), a sit
// leaves the body seated until a stand up, and the sequences a seated body cannot do are
// refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "jl2p/corpus/procedural.hpp"
#include "jl2p/motion/bvh.hpp"

namespace jl2p {
namespace {

using Vec3 = Eigen::Vector3d;

Clause clause_of(Action action, Manner manner = Manner::kNone, double seconds = 0) {
  Clause clause;
  clause.action = action;
  clause.manner = manner;
  clause.duration_s = seconds;
  return clause;
}

Meaning meaning_of(std::vector<Clause> clauses) {
  Meaning meaning;
  meaning.clauses = std::move(clauses);
  return meaning;
}

Clause right_wave() {
  Clause wave = clause_of(Action::kWave);
  wave.side = Side::kRight;
  wave.count = 3;
  return wave;
}

ProceduralMotion animated(const Meaning& meaning, double height, std::uint64_t seed,
                          Variation variation = Variation::kVaried) {
  std::mt19937_64 body_rng(seed + 100);
  const BodyShape body = make_body(height, body_rng);
  std::mt19937_64 rng(seed);
  return animate(meaning, body, 12.5, rng, variation);
}

// The knee's flexion at `frame`, deg (0 = straight leg).
double knee_flexion_deg(const Motion& motion, int frame, int hip, int knee, int ankle) {
  const Vec3 thigh = motion.joint(frame, knee) - motion.joint(frame, hip);
  const Vec3 shin = motion.joint(frame, ankle) - motion.joint(frame, knee);
  return std::acos(std::clamp(thigh.normalized().dot(shin.normalized()), -1.0, 1.0)) * 180 /
         std::numbers::pi;
}

// Rigid bones (1e-6 mm), no joint below the floor or faster than 12 m/s, feet where they
// started (1 mm: the trunk actions take no step), knees bent less than 150 deg.
void expect_plausible(const Motion& motion, const std::string& what) {
  constexpr std::array<int, 6> kFeet = {kit::kLA, kit::kLMrot, kit::kLF,
                                        kit::kRA, kit::kRMrot, kit::kRF};
  double deepest_knee = 0;
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (int j = 1; j < kit::kJointCount; ++j) {
      const int parent = kBvhParents[static_cast<std::size_t>(j)];
      ASSERT_NEAR((motion.joint(f, j) - motion.joint(f, parent)).norm(),
                  (motion.joint(0, j) - motion.joint(0, parent)).norm(), 1e-6)
          << what << " frame " << f;
    }
    for (int j = 0; j < kit::kJointCount; ++j) {
      ASSERT_GE(motion.joint(f, j).y(), -1e-6) << what << " frame " << f;
      if (f > 0) {
        ASSERT_LT((motion.joint(f, j) - motion.joint(f - 1, j)).norm() * motion.fps(), 12000.0)
            << what << " frame " << f;
      }
    }
    for (const int foot : kFeet) {
      ASSERT_LT((motion.joint(f, foot) - motion.joint(0, foot)).norm(), 1.0)
          << what << " " << kit::kJointNames[static_cast<std::size_t>(foot)] << " frame " << f;
    }
    deepest_knee =
        std::max({deepest_knee, knee_flexion_deg(motion, f, kit::kLH, kit::kLK, kit::kLA),
                  knee_flexion_deg(motion, f, kit::kRH, kit::kRK, kit::kRA)});
  }
  EXPECT_LT(deepest_knee, 150.0) << what;
}

std::vector<Meaning> trunk_meanings() {
  return {meaning_of({clause_of(Action::kPickUp, Manner::kFloor)}),
          meaning_of({clause_of(Action::kPickUp, Manner::kTable)}),
          meaning_of({clause_of(Action::kLift, Manner::kFloor)}),
          meaning_of({clause_of(Action::kLift, Manner::kTable)}),
          meaning_of({clause_of(Action::kBend, Manner::kNone, 2.5)}),
          meaning_of({clause_of(Action::kSit)}),
          meaning_of({clause_of(Action::kStandUp)}),
          meaning_of({clause_of(Action::kSit), right_wave(), clause_of(Action::kStandUp)})};
}

TEST(BodyActions, MotionsAreKinematicallyPlausible) {
  for (const Meaning& meaning : trunk_meanings())
    for (const double height : {1550.0, 1750.0, 1950.0})
      for (std::uint64_t seed = 0; seed < 6; ++seed) {
        const Motion motion = animated(meaning, height, seed).motion;
        ASSERT_NO_THROW(motion.validate("trunk action"));
        expect_plausible(motion, describe(meaning) + " " + std::to_string(height) + " seed " +
                                     std::to_string(seed));
      }
}

// The root's height over the body's height at `frame`.
double root_share(const Motion& motion, int frame, double height) {
  return motion.joint(frame, kit::kRoot).y() / height;
}

// Seated from the sit's end to the stand up's start: the root low (0.26-0.31 of the height,
// about knee height) and still (within 15 mm), through the idles and a wave between.
TEST(BodyActions, TheSeatedPostureHoldsUntilTheStandUp) {
  const Meaning meaning =
      meaning_of({clause_of(Action::kSit), right_wave(), clause_of(Action::kStandUp)});
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const double height = 1600 + 40.0 * static_cast<double>(seed);
    const ProceduralMotion result = animated(meaning, height, seed);
    const Motion& motion = result.motion;
    const int seated_from = result.clauses[0].end_frame - 1;
    const int seated_to = result.clauses[2].first_frame;
    const Vec3 seat = motion.joint(seated_from, kit::kRoot);
    for (int f = seated_from; f <= seated_to; ++f) {
      EXPECT_GT(root_share(motion, f, height), 0.26) << "seed " << seed << " frame " << f;
      EXPECT_LT(root_share(motion, f, height), 0.31) << "seed " << seed << " frame " << f;
      EXPECT_LT((motion.joint(f, kit::kRoot) - seat).norm(), 15.0) << "seed " << seed;
    }
    // The wave is done seated: it starts and ends on the seat, the hand going up and back.
    const ClauseRealisation& wave = result.clauses[1];
    for (const int f : {wave.first_frame, wave.end_frame - 1})
      EXPECT_LT((motion.joint(f, kit::kRoot) - seat).norm(), 15.0) << "seed " << seed;
    double highest_wrist = 0;
    for (int f = wave.first_frame; f < wave.end_frame; ++f)
      highest_wrist =
          std::max(highest_wrist, motion.joint(f, kit::kRW).y() - motion.joint(f, kit::kRS).y());
    EXPECT_GT(highest_wrist, 0.0) << "seed " << seed;
    // Standing up ends standing, the root over the feet again.
    const int last = motion.frame_count() - 1;
    EXPECT_GT(root_share(motion, last, height), 0.45) << "seed " << seed;
    const Vec3 feet = 0.5 * (motion.joint(last, kit::kLA) + motion.joint(last, kit::kRA));
    EXPECT_LT(std::hypot(motion.joint(last, kit::kRoot).x() - feet.x(),
                         motion.joint(last, kit::kRoot).z() - feet.z()),
              30.0)
        << "seed " << seed;
  }
}

// A sit ends seated; a motion that starts with a stand up starts seated.
TEST(BodyActions, SitEndsAndStandUpStartsSeated) {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const Motion sit = animated(meaning_of({clause_of(Action::kSit)}), 1750, seed).motion;
    EXPECT_LT(root_share(sit, 0, 1750), 0.6);
    EXPECT_GT(root_share(sit, 0, 1750), 0.45);
    EXPECT_LT(root_share(sit, sit.frame_count() - 1, 1750), 0.31);
    const Motion up = animated(meaning_of({clause_of(Action::kStandUp)}), 1750, seed).motion;
    EXPECT_LT(root_share(up, 0, 1750), 0.31);
    // Seated with the root at the origin (where every motion starts), the feet ahead of it.
    EXPECT_LT(std::hypot(up.joint(0, kit::kRoot).x(), up.joint(0, kit::kRoot).z()), 20.0);
    EXPECT_GT(up.joint(0, kit::kLA).z(), 300.0);
    EXPECT_GT(root_share(up, up.frame_count() - 1, 1750), 0.45);
  }
}

// A stated sit is seated that long: the root is below half its drop for the stated time
// (within 10%), to the motion's end.
TEST(BodyActions, AStatedSitLastsItsTime) {
  for (const double seconds : {1.5, 2.0, 3.5})
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      const Motion motion =
          animated(meaning_of({clause_of(Action::kSit, Manner::kNone, seconds)}), 1750, seed)
              .motion;
      const double standing = motion.joint(0, kit::kRoot).y();
      const double seated = motion.joint(motion.frame_count() - 1, kit::kRoot).y();
      int low = 0;
      for (int f = 0; f < motion.frame_count(); ++f)
        low += motion.joint(f, kit::kRoot).y() < 0.5 * (standing + seated);
      EXPECT_NEAR(low / motion.fps(), seconds, 0.1 * seconds) << seconds << " s, seed " << seed;
    }
}

TEST(BodyActions, SequencesASeatedBodyCannotDoAreRefused) {
  const Clause walk = [] {
    Clause c = clause_of(Action::kWalk);
    c.direction = Direction::kForward;
    return c;
  }();
  const Clause sit = clause_of(Action::kSit);
  const Clause stand_up = clause_of(Action::kStandUp);
  const std::vector<Meaning> refused = {meaning_of({sit, walk}),
                                        meaning_of({sit, sit}),
                                        meaning_of({sit, clause_of(Action::kSquat)}),
                                        meaning_of({sit, clause_of(Action::kPickUp)}),
                                        meaning_of({sit, clause_of(Action::kBend)}),
                                        meaning_of({sit, clause_of(Action::kStand)}),
                                        meaning_of({sit, clause_of(Action::kWipe)}),
                                        meaning_of({sit, right_wave(), clause_of(Action::kJump)}),
                                        meaning_of({walk, stand_up}),
                                        meaning_of({stand_up, stand_up}),
                                        meaning_of({sit, stand_up, stand_up}),
                                        meaning_of({clause_of(Action::kBow), stand_up})};
  for (const Meaning& meaning : refused)
    EXPECT_THROW(animated(meaning, 1750, 1), std::invalid_argument) << describe(meaning);
  const std::vector<Meaning> allowed = {
      meaning_of({sit, right_wave()}), meaning_of({sit, clause_of(Action::kRaiseArms), stand_up}),
      meaning_of({stand_up, walk}), meaning_of({stand_up, sit, stand_up})};
  for (const Meaning& meaning : allowed)
    EXPECT_NO_THROW(animated(meaning, 1750, 1)) << describe(meaning);
}

// Canonical variation makes one motion per meaning and subject, whatever the generator;
// varied, draws differ.
TEST(BodyActions, CanonicalVariationIsDeterministic) {
  std::mt19937_64 body_rng(8);
  const BodyShape body = make_body(1700, body_rng);
  for (const Meaning& meaning : trunk_meanings()) {
    std::array<Motion, 4> motions;
    for (std::size_t k = 0; k < motions.size(); ++k) {
      std::mt19937_64 rng(k % 2);
      motions[k] =
          animate(meaning, body, 12.5, rng, k < 2 ? Variation::kCanonical : Variation::kVaried)
              .motion;
    }
    EXPECT_EQ(motions[0].positions(), motions[1].positions()) << describe(meaning);
    EXPECT_FALSE(motions[2].frame_count() == motions[3].frame_count() &&
                 motions[2].positions() == motions[3].positions())
        << describe(meaning);
  }
}

// The fastest a foot joint (ankle, ball, toe) moves along the floor between two frames where it
// is within 5 mm of its lowest height in the motion (on the floor), mm/s: what a foot slides.
double fastest_slide_mm_per_s(const Motion& motion) {
  constexpr std::array<int, 6> kFeet = {kit::kLA, kit::kLMrot, kit::kLF,
                                        kit::kRA, kit::kRMrot, kit::kRF};
  double fastest = 0;
  for (const int joint : kFeet) {
    double lowest = motion.joint(0, joint).y();
    for (int f = 1; f < motion.frame_count(); ++f)
      lowest = std::min(lowest, motion.joint(f, joint).y());
    for (int f = 1; f < motion.frame_count(); ++f) {
      const Vec3 a = motion.joint(f - 1, joint), b = motion.joint(f, joint);
      if (a.y() > lowest + 5 || b.y() > lowest + 5) continue;
      fastest = std::max(fastest, std::hypot(b.x() - a.x(), b.z() - a.z()) * motion.fps());
    }
  }
  return fastest;
}

// Standing up from the knees or from lying face down: rigid bones, nothing below the floor, no
// foot sliding along it (under 60 mm/s), never in the air; it starts low (kneeling: the root about
// half of standing and a knee on the floor; lying: the root under 0.1 of the height, the trunk
// level) and ends standing; a kneel before it stays down until it. (A lone kneel still glides its
// feet as before, FeetPath::kGlided in animation.hpp.)
TEST(BodyActions, StandingUpFromTheKneesAndFromTheFloor) {
  for (const char* description :
       {"stand_up from=knees", "stand_up from=floor", "kneel; stand_up",
        "kneel seconds=3; stand_up", "stand_up from=floor; walk dir=forward count=4"})
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      const double height = 1550 + 80.0 * static_cast<double>(seed);
      const Meaning meaning = parse_description(description, "test");
      const ProceduralMotion result = animated(meaning, height, seed);
      const Motion& motion = result.motion;
      const std::string what = std::string(description) + " seed " + std::to_string(seed);
      ASSERT_NO_THROW(motion.validate(what));
      for (int f = 0; f < motion.frame_count(); ++f)
        for (int j = 1; j < kit::kJointCount; ++j) {
          const int parent = kBvhParents[static_cast<std::size_t>(j)];
          ASSERT_NEAR((motion.joint(f, j) - motion.joint(f, parent)).norm(),
                      (motion.joint(0, j) - motion.joint(0, parent)).norm(), 1e-6)
              << what << " frame " << f;
          ASSERT_GE(motion.joint(f, j).y(), -1e-6) << what << " frame " << f;
        }
      EXPECT_LT(fastest_slide_mm_per_s(motion), 60.0) << what;
      // Never in the air: a foot, a knee or a hand is on the floor in every frame.
      for (int f = 0; f < motion.frame_count(); ++f) {
        double lowest = 1e9;
        for (const int j : {kit::kLA, kit::kRA, kit::kLMrot, kit::kRMrot, kit::kLF, kit::kRF,
                            kit::kLK, kit::kRK, kit::kLW, kit::kRW})
          lowest = std::min(lowest, motion.joint(f, j).y());
        ASSERT_LT(lowest, 30.0) << what << " frame " << f;
      }
      const double standing = animated(parse_description("stand", "test"), height, seed)
                                  .motion.joint(0, kit::kRoot)
                                  .y();
      const double first_root = motion.joint(0, kit::kRoot).y();
      const double last_root = motion.joint(motion.frame_count() - 1, kit::kRoot).y();
      EXPECT_GT(last_root, 0.97 * standing) << what;
      if (meaning.clauses[0].manner == Manner::kFloor) {
        EXPECT_LT(first_root, 0.1 * height) << what;
        const Vec3 spine = motion.joint(0, kit::kBLN) - motion.joint(0, kit::kRoot);
        EXPECT_LT(std::abs(spine.y()), 0.25 * spine.norm()) << what << ": the trunk is not level";
      } else if (meaning.clauses[0].manner == Manner::kKnees) {
        EXPECT_NEAR(first_root / standing, 0.5, 0.08) << what;
        EXPECT_LT(std::min(motion.joint(0, kit::kLK).y(), motion.joint(0, kit::kRK).y()), 60.0)
            << what;
      } else if (meaning.clauses.size() == 2) {  // kneel; stand_up: down from kneel to stand up
        for (int f = result.clauses[0].end_frame - 1; f <= result.clauses[1].first_frame; ++f)
          EXPECT_LT(motion.joint(f, kit::kRoot).y(), 0.6 * standing) << what << " frame " << f;
      }
    }
}

}  // namespace
}  // namespace jl2p
