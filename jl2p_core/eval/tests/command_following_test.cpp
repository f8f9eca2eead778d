// Command-following accuracy per label kind, on the procedural corpus's own motions and labels.
#include "jl2p/eval/command_following.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/testing/sanitizers.hpp"

namespace jl2p::eval {
namespace {

constexpr std::uint64_t kSeed = 2024;

// The first sample (by index) whose stated meaning satisfies `wanted` and passes the checker.
std::optional<SynthSample> find_sample(const std::function<bool(const Meaning&)>& wanted) {
  for (std::uint64_t i = 0; i < 400; ++i) {
    SynthSample sample = synth_sample(kSeed, i, 12.5);
    if (wanted(sample.text.stated) &&
        check_meaning_by_kind(sample.motion.motion, sample.text.stated).satisfied)
      return sample;
  }
  return std::nullopt;
}

bool is_gait(Action action) {
  return action == Action::kWalk || action == Action::kJog || action == Action::kRun;
}

TEST(CommandFollowing, GroundTruthFollowsItsOwnLabels) {
  // Commands: every kind, durations and three clauses among them.
  SynthOptions options;
  options.meanings = MeaningSet::kCommands;
  options.phrasing = Phrasing::kCommand;
  // 120 samples; 30 under the sanitizers (120 took 95 s there), on which the same bars hold.
  constexpr int kSamples = testing::samples_for_this_build(120);
  CommandFollowing following;
  std::size_t clauses = 0;
  for (std::uint64_t i = 0; i < kSamples; ++i) {
    const SynthSample sample = synth_sample(kSeed, i, 12.5, options);
    following.add(sample.motion.motion, sample.text.stated);
    clauses += sample.text.stated.clauses.size();
  }
  EXPECT_EQ(following.overall().total, static_cast<std::size_t>(kSamples));
  EXPECT_GE(following.overall().accuracy(), 0.97);
  EXPECT_GT(following.two_clauses().total, 0u);
  EXPECT_GT(following.three_clauses().total, 0u);
  EXPECT_GE(following.three_clauses().accuracy(), 0.9);
  EXPECT_EQ(following.kind(LabelKind::kAction).total, clauses);
  for (const LabelKind kind : kLabelKinds) {
    const Tally& tally = following.kind(kind);
    EXPECT_GT(tally.total, 0u) << label_kind_name(kind);
    EXPECT_GE(tally.accuracy(), 0.95) << label_kind_name(kind);
  }
}

TEST(CommandFollowing, AContradictedDirectionFailsOnlyTheDirection) {
  const auto sample = find_sample([](const Meaning& m) {
    return m.clauses.size() == 1 && is_gait(m.clauses[0].action) &&
           m.clauses[0].direction == Direction::kForward && m.clauses[0].speed != Speed::kNone;
  });
  ASSERT_TRUE(sample.has_value());
  Meaning wrong = sample->text.stated;
  wrong.clauses[0].direction = Direction::kBackward;
  const MeaningVerdict verdict = check_meaning_by_kind(sample->motion.motion, wrong);
  EXPECT_FALSE(verdict.satisfied);
  EXPECT_FALSE(verdict.reason.empty());
  ASSERT_EQ(verdict.clauses.size(), 1u);
  const KindVerdicts& kinds = verdict.clauses[0];
  EXPECT_EQ(kinds[static_cast<std::size_t>(LabelKind::kDirection)], std::optional<bool>(false));
  EXPECT_EQ(kinds[static_cast<std::size_t>(LabelKind::kAction)], std::optional<bool>(true));
  EXPECT_EQ(kinds[static_cast<std::size_t>(LabelKind::kSpeed)], std::optional<bool>(true));
  EXPECT_FALSE(kinds[static_cast<std::size_t>(LabelKind::kSide)].has_value());  // not stated
}

TEST(CommandFollowing, AContradictedSideFailsOnlyTheSide) {
  const auto sample = find_sample([](const Meaning& m) {
    return m.clauses.size() == 1 && m.clauses[0].action == Action::kWave &&
           m.clauses[0].side == Side::kLeft;
  });
  ASSERT_TRUE(sample.has_value());
  Meaning wrong = sample->text.stated;
  wrong.clauses[0].side = Side::kRight;
  const KindVerdicts kinds = check_meaning_by_kind(sample->motion.motion, wrong).clauses.at(0);
  EXPECT_EQ(kinds[static_cast<std::size_t>(LabelKind::kSide)], std::optional<bool>(false));
  EXPECT_EQ(kinds[static_cast<std::size_t>(LabelKind::kAction)], std::optional<bool>(true));
}

TEST(CommandFollowing, AMotionStandingStillDoesNotWalk) {
  const auto sample = find_sample([](const Meaning& m) {
    return m.clauses.size() == 1 && m.clauses[0].action == Action::kWalk;
  });
  ASSERT_TRUE(sample.has_value());
  Motion frozen = sample->motion.motion;
  for (int f = 1; f < frozen.frame_count(); ++f)
    frozen.positions().row(f) = frozen.positions().row(0);
  CommandFollowing following;
  following.add(frozen, sample->text.stated);
  EXPECT_EQ(following.overall().passed, 0u);
  EXPECT_EQ(following.kind(LabelKind::kAction).passed, 0u);
  EXPECT_EQ(following.kind(LabelKind::kAction).total, 1u);
  EXPECT_TRUE(std::isnan(following.kind(LabelKind::kSide).accuracy()));  // no clause states a side
}

TEST(CommandFollowing, TwoClausesAreJudgedOnTheirOwnParts) {
  const auto sample = find_sample([](const Meaning& m) { return m.clauses.size() == 2; });
  ASSERT_TRUE(sample.has_value());
  const MeaningVerdict verdict = check_meaning_by_kind(sample->motion.motion, sample->text.stated);
  ASSERT_EQ(verdict.clauses.size(), 2u);
  for (const KindVerdicts& clause : verdict.clauses) {
    for (const auto& kind : clause) {
      if (kind.has_value()) {
        EXPECT_TRUE(*kind);
      }
    }
  }
  // The clauses in the other order: the motion does them in its own order, so the actions fail
  // unless both clauses share one action.
  Meaning swapped = sample->text.stated;
  std::swap(swapped.clauses[0], swapped.clauses[1]);
  if (swapped.clauses[0].action != swapped.clauses[1].action) {
    EXPECT_FALSE(check_meaning_by_kind(sample->motion.motion, swapped).satisfied);
  }
  // The two-clause tally counts samples of two clauses only.
  CommandFollowing following;
  following.add(sample->motion.motion, sample->text.stated);
  if (swapped.clauses[0].action != swapped.clauses[1].action)
    following.add(sample->motion.motion, swapped);
  const auto one = find_sample([](const Meaning& m) { return m.clauses.size() == 1; });
  ASSERT_TRUE(one.has_value());
  following.add(one->motion.motion, one->text.stated);
  const bool both = swapped.clauses[0].action != swapped.clauses[1].action;
  EXPECT_EQ(following.two_clauses().total, both ? 2u : 1u);
  EXPECT_EQ(following.two_clauses().passed, 1u);
  EXPECT_EQ(following.overall().total, both ? 3u : 2u);
}

TEST(CommandFollowing, HeldOutCombinationsAreTalliedBySample) {
  const auto holds = [](HeldOutCombination wanted) {
    return [wanted](const Meaning& m) { return shows_combination(m, wanted); };
  };
  const auto hop_right = find_sample(holds(HeldOutCombination::kHopRight));
  const auto plain = find_sample([](const Meaning& m) { return !is_held_out_combination(m); });
  ASSERT_TRUE(hop_right && plain);
  CommandFollowing following;
  following.add(hop_right->motion.motion, hop_right->text.stated);
  following.add(plain->motion.motion, plain->text.stated);
  Meaning mirrored = hop_right->text.stated;  // the motion hops on the right leg, not the left
  for (Clause& c : mirrored.clauses) {
    if (c.action == Action::kHop) c.side = Side::kLeft;
  }
  following.add(hop_right->motion.motion, mirrored);
  EXPECT_EQ(following.held_out(HeldOutCombination::kHopRight).total, 1u);
  EXPECT_EQ(following.held_out(HeldOutCombination::kHopRight).passed, 1u);
  EXPECT_EQ(following.held_out(HeldOutCombination::kKickLeft).total, 0u);
  EXPECT_EQ(following.held_out(HeldOutCombination::kJogBackward).total, 0u);
  EXPECT_EQ(following.overall().total, 3u);
  const auto one = [](Clause c) { return Meaning{.clauses = {c}}; };
  const Clause kick_left{.action = Action::kKick, .side = Side::kLeft};
  const Clause kick_right{.action = Action::kKick, .side = Side::kRight};
  const Clause walk{.action = Action::kWalk, .direction = Direction::kForward};
  EXPECT_TRUE(shows_combination(one({.action = Action::kJog, .direction = Direction::kBackward}),
                                HeldOutCombination::kJogBackward));
  EXPECT_TRUE(shows_combination(one({.action = Action::kRun, .direction = Direction::kBackward}),
                                HeldOutCombination::kRunBackward));
  EXPECT_FALSE(shows_combination(one({.action = Action::kRun, .direction = Direction::kForward}),
                                 HeldOutCombination::kRunBackward));
  EXPECT_TRUE(shows_combination(one(kick_left), HeldOutCombination::kKickLeft));
  EXPECT_FALSE(shows_combination(one(kick_right), HeldOutCombination::kKickLeft));
  // An order: a kick followed by walking is held out, walking followed by a kick is not.
  EXPECT_TRUE(
      shows_combination(Meaning{.clauses = {kick_right, walk}}, HeldOutCombination::kKickThenWalk));
  EXPECT_FALSE(
      shows_combination(Meaning{.clauses = {walk, kick_right}}, HeldOutCombination::kKickThenWalk));
  EXPECT_FALSE(is_held_out_combination(Meaning{.clauses = {walk, kick_right}}));
  EXPECT_TRUE(is_held_out_combination(Meaning{.clauses = {kick_right, walk}}));
  EXPECT_EQ(held_out_combination_name(HeldOutCombination::kHopRight), "hop right");
}

TEST(CommandFollowing, ReducedClausesKeepTheActionAndOneKind) {
  Clause walk{
      .action = Action::kWalk, .direction = Direction::kLeft, .speed = Speed::kFast, .count = 4};
  EXPECT_TRUE(clause_states(walk, LabelKind::kCount));
  EXPECT_FALSE(clause_states(walk, LabelKind::kSide));
  const Clause speed = reduced_clause(walk, LabelKind::kSpeed);
  EXPECT_EQ(speed.action, Action::kWalk);
  EXPECT_EQ(speed.speed, Speed::kFast);
  EXPECT_EQ(speed.direction, Direction::kNone);
  EXPECT_EQ(speed.count, 0);
  Clause circle{.action = Action::kCircle, .angle_deg = 90, .rotation = Rotation::kClockwise};
  EXPECT_TRUE(clause_states(circle, LabelKind::kTurn));
  EXPECT_EQ(reduced_clause(circle, LabelKind::kAction).angle_deg,
            90);  // unstated, it would mean 360
  EXPECT_EQ(reduced_clause(circle, LabelKind::kAction).rotation, Rotation::kNone);
  EXPECT_EQ(reduced_clause(circle, LabelKind::kTurn).rotation, Rotation::kClockwise);
  const Clause wipe{.action = Action::kWipe,
                    .count = 3,
                    .side = Side::kLeft,
                    .duration_s = 4,
                    .manner = Manner::kCircles};
  EXPECT_TRUE(clause_states(wipe, LabelKind::kManner));
  EXPECT_FALSE(clause_states(walk, LabelKind::kManner));
  EXPECT_EQ(reduced_clause(wipe, LabelKind::kManner),
            (Clause{.action = Action::kWipe, .manner = Manner::kCircles}));
  EXPECT_EQ(reduced_clause(wipe, LabelKind::kCount), (Clause{.action = Action::kWipe, .count = 3}));
  EXPECT_EQ(reduced_clause(wipe, LabelKind::kAction), Clause{.action = Action::kWipe});
  const Clause look{.action = Action::kLook, .direction = Direction::kUp};
  EXPECT_EQ(reduced_clause(look, LabelKind::kDirection).direction, Direction::kUp);
  EXPECT_EQ(label_kind_name(LabelKind::kManner), "manner");
}

TEST(CommandFollowing, EachClauseIsTalliedUnderItsAction) {
  const auto two = find_sample([](const Meaning& m) {
    return m.clauses.size() == 2 && m.clauses[0].action != m.clauses[1].action;
  });
  const auto walk = find_sample([](const Meaning& m) {
    return m.clauses.size() == 1 && m.clauses[0].action == Action::kWalk;
  });
  ASSERT_TRUE(two && walk);
  CommandFollowing following;
  following.add(two->motion.motion, two->text.stated);
  for (const Clause& c : two->text.stated.clauses) {
    EXPECT_EQ(following.action(c.action).total, 1u) << action_name(c.action);
    EXPECT_EQ(following.action(c.action).passed, 1u) << action_name(c.action);
  }
  // A walking motion claps no hands, whatever else it does.
  following.add(walk->motion.motion, Meaning{{Clause{.action = Action::kClap, .count = 2}}});
  EXPECT_EQ(following.action(Action::kClap).total, 1u);
  EXPECT_EQ(following.action(Action::kClap).passed, 0u);
  std::size_t passed = 0, total = 0;
  for (int a = 0; a < kActionCount; ++a) {
    passed += following.action(static_cast<Action>(a)).passed;
    total += following.action(static_cast<Action>(a)).total;
  }
  EXPECT_EQ(total, following.kind(LabelKind::kAction).total);
  EXPECT_EQ(passed, following.kind(LabelKind::kAction).passed);
  EXPECT_EQ(total, 3u);
}

// As stated: a clause counts only when every check of what it states passes. A walk said to
// take 40 steps is a walk (its action passes) but not as stated (its count fails).
TEST(CommandFollowing, AClauseAsStatedPassesOnlyWhenEveryStatedCheckDoes) {
  const auto walk = find_sample([](const Meaning& m) {
    return m.clauses.size() == 1 && m.clauses[0].action == Action::kWalk;
  });
  ASSERT_TRUE(walk);
  CommandFollowing following;
  following.add(walk->motion.motion, walk->text.stated);
  EXPECT_EQ(following.action_as_stated(Action::kWalk).passed, 1u);
  Meaning miscounted = walk->text.stated;
  miscounted.clauses[0].count = 40;
  following.add(walk->motion.motion, miscounted);
  EXPECT_EQ(following.action(Action::kWalk).passed, 2u);
  EXPECT_EQ(following.action_as_stated(Action::kWalk).total, 2u);
  EXPECT_EQ(following.action_as_stated(Action::kWalk).passed, 1u);
}

}  // namespace
}  // namespace jl2p::eval
