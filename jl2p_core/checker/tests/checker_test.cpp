#include "jl2p/checker/checker.hpp"

#include <gtest/gtest.h>

#include <optional>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/motion/features.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/motion/resample.hpp"
#include "jl2p/testing/sanitizers.hpp"
#include "jl2p/testing/shared_data.hpp"

namespace jl2p {
namespace {

constexpr int kAllSamples = 400;
// The slower tests run a quarter of them under the sanitizers ("jl2p/testing/sanitizers.hpp").
constexpr int kSamples = testing::samples_for_this_build(kAllSamples);

TEST(Checker, AgreesWithTheCorpusOwnLabels) {
  int agree_stated = 0;
  int agree_full = 0;
  std::string failures;
  for (int i = 0; i < kSamples; ++i) {
    const SynthSample sample = synth_sample(2024, static_cast<std::uint64_t>(i), 12.5);
    const CheckResult stated = check_meaning(sample.motion.motion, sample.text.stated);
    agree_stated += stated.satisfied;
    agree_full += check_meaning(sample.motion.motion, sample.full).satisfied;
    if (!stated.satisfied && failures.size() < 2000)
      failures += sample.text.sentence + " -> " + stated.reason + "\n";
  }
  EXPECT_GE(agree_stated, 0.98 * kSamples) << failures;
  EXPECT_GE(agree_full, 0.98 * kSamples);
}

// The commands corpus (durations, stepping in place, three clauses, counts from one): the
// checker passes its ground truth, in both variations, and its performance's measured
// durations are within 10% of every stated one.
TEST(Checker, AgreesWithTheCommandsCorpus) {
  for (const Variation variation : {Variation::kCanonical, Variation::kVaried}) {
    SynthOptions options;
    options.meanings = MeaningSet::kCommands;
    options.phrasing = Phrasing::kCommand;
    options.variation = variation;
    int agree_stated = 0, agree_full = 0, timed = 0, timed_ok = 0, three = 0;
    std::string failures;
    for (int i = 0; i < kSamples; ++i) {
      const SynthSample sample =
          synth_sample(77, static_cast<std::uint64_t>(i) + 100000, 12.5, options);
      const CheckResult stated = check_meaning(sample.motion.motion, sample.text.stated);
      agree_stated += stated.satisfied;
      const CheckResult full = check_meaning(sample.motion.motion, sample.full);
      agree_full += full.satisfied;
      three += sample.full.clauses.size() == 3;
      if (!full.satisfied && failures.size() < 3000)
        failures += describe(sample.full) + " -> " + full.reason + "\n";
      const Performance performance = performance_of(sample);
      for (std::size_t c = 0; c < sample.full.clauses.size(); ++c) {
        if (sample.full.clauses[c].duration_s <= 0) continue;
        ++timed;
        timed_ok += duration_matches(performance.meaning.clauses[c].duration_s,
                                     sample.full.clauses[c].duration_s);
      }
    }
    EXPECT_GE(agree_stated, 0.99 * kSamples) << failures;
    EXPECT_GE(agree_full, 1 * kSamples) << failures;
    EXPECT_GT(timed, kSamples / 10);
    EXPECT_EQ(timed_ok, timed);
    EXPECT_GT(three, kSamples / 20);
  }
}

// The mirror image of a motion (its features mirrored) does the mirrored meaning: what the
// plan model's left-right augmentation trains on is as true as the corpus itself.
TEST(Checker, MirroredMotionsDoTheMirroredMeaning) {
  SynthOptions options;
  options.meanings = MeaningSet::kCommands;
  int agree = 0, sided = 0;
  std::string failures;
  for (int i = 0; i < kSamples; ++i) {
    const SynthSample sample = synth_sample(78, static_cast<std::uint64_t>(i), 12.5, options);
    const Motion mirror = features_to_motion(
        mirrored_features(motion_to_features(sample.motion.motion)), sample.motion.motion.fps());
    const Meaning meaning = mirrored(sample.full);
    sided += meaning != sample.full;
    const CheckResult result = check_meaning(mirror, meaning);
    agree += result.satisfied;
    if (!result.satisfied && failures.size() < 3000)
      failures += describe(meaning) + " -> " + result.reason + "\n";
  }
  EXPECT_EQ(agree, kSamples) << failures;
  EXPECT_GT(sided, kSamples / 4);  // most meanings have a side, a direction or a rotation
}

// The same label with one attribute contradicted, or nothing if the clause has none of it.
std::optional<Meaning> contradicted(const Meaning& meaning, int attribute) {
  Meaning wrong = meaning;
  Clause& c = wrong.clauses.front();
  switch (attribute) {
    case 0:
      if (c.direction == Direction::kForward)
        c.direction = Direction::kBackward;
      else if (c.direction == Direction::kBackward)
        c.direction = Direction::kForward;
      else if (c.direction == Direction::kLeft)
        c.direction = Direction::kRight;
      else if (c.direction == Direction::kRight)
        c.direction = Direction::kLeft;
      else if (c.direction == Direction::kInPlace)
        c.direction = Direction::kForward;
      else if (c.direction == Direction::kUp)
        c.direction = Direction::kDown;
      else if (c.direction == Direction::kDown)
        c.direction = Direction::kUp;
      else if (c.direction == Direction::kOut)
        c.direction = Direction::kUp;
      else
        return std::nullopt;
      return wrong;
    case 1:
      if (c.side == Side::kNone) return std::nullopt;
      c.side = c.side == Side::kLeft ? Side::kRight : Side::kLeft;
      return wrong;
    case 2:
      if (c.count == 0) return std::nullopt;
      c.count += 2;
      return wrong;
    case 3:
      if (c.speed == Speed::kNone) return std::nullopt;
      c.speed = c.speed == Speed::kFast ? Speed::kSlow : Speed::kFast;
      return wrong;
    case 4:
      if (c.rotation == Rotation::kNone) return std::nullopt;
      c.rotation =
          c.rotation == Rotation::kClockwise ? Rotation::kCounterClockwise : Rotation::kClockwise;
      return wrong;
    case 5:
      if (c.action != Action::kTurn) return std::nullopt;
      c.angle_deg = c.angle_deg == 90 ? 180 : 90;
      return wrong;
    case 7: {
      // A stand up from the knees said from the floor (one from the floor does kneel on its
      // way up: no contradiction the other way).
      if (c.action == Action::kStandUp) {
        if (c.manner != Manner::kKnees) return std::nullopt;
        c.manner = Manner::kFloor;
        return wrong;
      }
      // The other manner of the same kind.
      static constexpr std::pair<Manner, Manner> kOther[] = {
          {Manner::kFloor, Manner::kTable},
          {Manner::kBackAndForth, Manner::kCircles},
          {Manner::kOverarm, Manner::kUnderarm}};
      for (const auto& [a, b] : kOther) {
        if (c.manner == a || c.manner == b) {
          c.manner = c.manner == a ? b : a;
          return wrong;
        }
      }
      return std::nullopt;
    }
    default: {
      // Another action, no attributes (walk, jog and run are told apart by speed: skip those).
      const bool locomotion = c.action == Action::kWalk || c.action == Action::kJog ||
                              c.action == Action::kRun || c.action == Action::kCircle;
      for (const Action other : {Action::kStand, Action::kJump, Action::kWave, Action::kSquat,
                                 Action::kKneel, Action::kBow, Action::kKick, Action::kRaiseArms,
                                 Action::kTurn, Action::kHop, Action::kWalk}) {
        if (other == c.action || (locomotion && other == Action::kWalk)) continue;
        Clause replaced;
        replaced.action = other;
        c = replaced;
        return wrong;
      }
      return std::nullopt;
    }
  }
}

// How many of the single-clause samples' contradicted labels (contradicted(), every
// attribute) the checker refuses; the accepted ones listed.
struct Rejections {
  int tried = 0, rejected = 0;
  std::string accepted;
};
Rejections contradicted_labels(const SynthOptions& options, int samples) {
  Rejections r;
  for (int i = 0; i < samples; ++i) {
    const SynthSample sample = synth_sample(77, static_cast<std::uint64_t>(i), 12.5, options);
    if (sample.full.clauses.size() != 1) continue;
    for (int attribute = 0; attribute < 8; ++attribute) {
      const auto wrong = contradicted(sample.full, attribute);
      if (!wrong) continue;
      ++r.tried;
      if (!check_meaning(sample.motion.motion, *wrong).satisfied) {
        ++r.rejected;
      } else if (r.accepted.size() < 2000) {
        r.accepted += describe(sample.full) + " accepted as " + describe(*wrong) + "\n";
      }
    }
  }
  return r;
}

TEST(Checker, RejectsLabelsThatContradictTheMotion) {
  SynthOptions whole_body;
  whole_body.actions = ActionSet::kWholeBody;
  // Quick (no motion is made twice): every build runs every sample.
  const Rejections old = contradicted_labels(whole_body, kAllSamples);
  EXPECT_GT(old.tried, 1000);
  EXPECT_GE(old.rejected, 0.97 * old.tried) << old.accepted;
  // Every action: a third of the clauses are the arm, trunk and head ones.
  const Rejections all = contradicted_labels(SynthOptions{}, 2 * kAllSamples);
  EXPECT_GT(all.tried, 1800);
  EXPECT_GE(all.rejected, 0.97 * all.tried) << all.accepted;
}

// Two actions the checker cannot tell apart in either order, where the motions overlap in
// what joints show: an arm raised overhead and a reach or a stretch up; the flight of a
// running stride and a single jump forward.
bool look_alike(Action a, Action b) {
  const auto pair = [&](Action x, Action y) { return (a == x && b == y) || (a == y && b == x); };
  return pair(Action::kRaiseArms, Action::kReach) || pair(Action::kRaiseArms, Action::kStretch) ||
         pair(Action::kRun, Action::kJump) || pair(Action::kJog, Action::kJump);
}

void expect_order_matters(const SynthOptions& options, int samples) {
  for (int i = 0; i < samples; ++i) {
    const SynthSample sample = synth_sample(9, static_cast<std::uint64_t>(i), 12.5, options);
    const Meaning& full = sample.full;
    if (full.clauses.size() != 2 || full.clauses[0].action == full.clauses[1].action) continue;
    Meaning swapped = full;
    std::swap(swapped.clauses[0], swapped.clauses[1]);
    EXPECT_TRUE(check_meaning(sample.motion.motion, full).satisfied) << sample.text.sentence;
    // Swapped clauses can only pass if each clause also fits the other's part (e.g. stand),
    // and a swapped sit or stand up is no meaning.
    const bool either_stands =
        full.clauses[0].action == Action::kStand || full.clauses[1].action == Action::kStand;
    if (!either_stands && !look_alike(full.clauses[0].action, full.clauses[1].action) &&
        posture_problem(swapped).empty()) {
      EXPECT_FALSE(check_meaning(sample.motion.motion, swapped).satisfied) << sample.text.sentence;
    }
  }
}

TEST(Checker, TwoClausesMustHappenInOrder) {
  SynthOptions whole_body;
  whole_body.actions = ActionSet::kWholeBody;
  expect_order_matters(whole_body, 200);
  expect_order_matters(SynthOptions{}, 400);
}

TEST(Checker, RealKitWalkIsAForwardWalk) {
  JL2P_REQUIRE_SHARED_DATA(data);
  const Motion walk =
      subsample(kit_motion_from_mmm(load_mmm_model(data / "kit-ml/mmm_reference_model.xml"),
                                    load_mmm_motion(data / "kit-ml/00001_mmm.xml"),
                                    KitScale::kSubjectHeight, "00001"),
                8);
  const BodyEstimate body = estimate_body(walk);
  const MotionMeasurements m = measure(walk, 0, walk.frame_count(), body);
  EXPECT_NEAR(m.forward_mm, 1360.0, 100.0);
  EXPECT_GE(m.lifts[0] + m.lifts[1], 3);
  EXPECT_LT(std::abs(m.turn_deg), 20.0);
  Meaning forward;
  forward.clauses.push_back(
      {Action::kWalk, Direction::kForward, Speed::kNone, 0, Side::kNone, 0, Rotation::kNone});
  EXPECT_TRUE(check_meaning(walk, forward).satisfied) << check_meaning(walk, forward).reason;
  Meaning backward = forward;
  backward.clauses[0].direction = Direction::kBackward;
  EXPECT_FALSE(check_meaning(walk, backward).satisfied);
  // Through the features and back (as generated motion arrives) the verdict is the same.
  EXPECT_TRUE(
      check_meaning(features_to_motion(motion_to_features(walk), walk.fps()), forward).satisfied);
}

}  // namespace
}  // namespace jl2p
