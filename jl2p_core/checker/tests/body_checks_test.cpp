// Tests of the trunk actions' checks (issue 30): the checker passes every procedural pick up,
// lift, bend, sit and stand up as what it is, alone and in sequences, and refuses it as another
// trunk action or as a squat, bow, kneel or stand.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "jl2p/checker/checker.hpp"
#include "jl2p/corpus/procedural.hpp"
#include "jl2p/motion/features.hpp"

namespace jl2p {
namespace {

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

// Every trunk action with every value of its attributes (from, seconds), alone.
std::vector<Meaning> single_trunk_meanings() {
  std::vector<Meaning> meanings;
  for (const Action action : {Action::kPickUp, Action::kLift})
    for (const Manner from : {Manner::kNone, Manner::kFloor, Manner::kTable})
      meanings.push_back(meaning_of({clause_of(action, from)}));
  for (const Action action : {Action::kBend, Action::kSit})
    for (const double seconds : {0.0, 1.5, 2.0, 3.0, 4.0})
      meanings.push_back(meaning_of({clause_of(action, Manner::kNone, seconds)}));
  meanings.push_back(meaning_of({clause_of(Action::kStandUp)}));
  meanings.push_back(meaning_of({clause_of(Action::kStandUp, Manner::kKnees)}));
  meanings.push_back(meaning_of({clause_of(Action::kStandUp, Manner::kFloor)}));
  return meanings;
}

constexpr std::array<double, 3> kHeights = {1550, 1750, 1950};
constexpr std::array<Variation, 2> kVariations = {Variation::kCanonical, Variation::kVaried};
constexpr int kSeeds = 4;

// The motion of `meaning` for the subject of `height` drawn from `seed`.
Motion animated(const Meaning& meaning, double height, std::uint64_t seed, Variation variation) {
  std::mt19937_64 body_rng(seed * 7 + 1);
  const BodyShape body = make_body(height, body_rng);
  std::mt19937_64 rng(seed);
  return animate(meaning, body, 12.5, rng, variation).motion;
}

// Calls visit(motion, description of the draw) for every height, seed and variation.
template <typename Visit>
void for_each_draw(const Meaning& meaning, Visit visit) {
  for (const Variation variation : kVariations)
    for (const double height : kHeights)
      for (int seed = 0; seed < kSeeds; ++seed) {
        const std::string draw = describe(meaning) + " (" +
                                 (variation == Variation::kCanonical ? "canonical" : "varied") +
                                 ", " + std::to_string(static_cast<int>(height)) + " mm, seed " +
                                 std::to_string(seed) + ")";
        visit(animated(meaning, height, static_cast<std::uint64_t>(seed), variation), draw);
      }
}

// Ground truth: every draw of every trunk action and attribute value passes its own meaning.
TEST(BodyChecks, EveryTrunkActionPassesItsOwnCheck) {
  std::map<std::string, std::pair<int, int>> passed;  // action: passed, tried
  std::string failures;
  for (const Meaning& meaning : single_trunk_meanings()) {
    for_each_draw(meaning, [&](const Motion& motion, const std::string& draw) {
      const CheckResult result = check_meaning(motion, meaning);
      auto& [ok, tried] = passed[std::string(action_name(meaning.clauses[0].action))];
      ok += result.satisfied;
      ++tried;
      if (!result.satisfied && failures.size() < 4000)
        failures += draw + " -> " + result.reason + "\n";
    });
  }
  std::string rates;
  for (const auto& [action, counts] : passed)
    rates +=
        action + " " + std::to_string(counts.first) + "/" + std::to_string(counts.second) + " ";
  for (const auto& [action, counts] : passed) EXPECT_EQ(counts.first, counts.second) << rates;
  EXPECT_TRUE(failures.empty()) << rates << "\n" << failures;
}

// Through the 68-d features and back (as generated motion arrives), the verdict is the same.
TEST(BodyChecks, VerdictsSurviveTheFeatureRoundTrip) {
  std::string failures;
  for (const Meaning& meaning : single_trunk_meanings()) {
    for_each_draw(meaning, [&](const Motion& motion, const std::string& draw) {
      const Motion back = features_to_motion(motion_to_features(motion), motion.fps());
      const CheckResult result = check_meaning(back, meaning);
      if (!result.satisfied) failures += draw + " -> " + result.reason + "\n";
    });
  }
  EXPECT_TRUE(failures.empty()) << failures;
}

// Two- and three-clause meanings with the trunk actions pass, and out of order they do not.
TEST(BodyChecks, SequencesPassInOrderOnly) {
  const Clause wave = [] {
    Clause c = clause_of(Action::kWave);
    c.side = Side::kRight;
    return c;
  }();
  const Clause walk = [] {
    Clause c = clause_of(Action::kWalk);
    c.direction = Direction::kForward;
    return c;
  }();
  const std::vector<std::pair<Meaning, Meaning>> sequences = {
      {meaning_of({clause_of(Action::kSit), clause_of(Action::kStandUp)}),
       meaning_of({clause_of(Action::kStandUp), clause_of(Action::kSit)})},
      {meaning_of({clause_of(Action::kSit, Manner::kNone, 2), wave, clause_of(Action::kStandUp)}),
       meaning_of({clause_of(Action::kStandUp), wave, clause_of(Action::kSit)})},
      {meaning_of({walk, clause_of(Action::kPickUp, Manner::kFloor)}),
       meaning_of({clause_of(Action::kPickUp, Manner::kFloor), walk})},
      {meaning_of({clause_of(Action::kStandUp), walk}),
       meaning_of({walk, clause_of(Action::kStandUp)})},
      {meaning_of(
           {clause_of(Action::kLift, Manner::kTable), clause_of(Action::kBend, Manner::kNone, 2)}),
       meaning_of(
           {clause_of(Action::kBend, Manner::kNone, 2), clause_of(Action::kLift, Manner::kTable)})},
  };
  std::string failures;
  for (const auto& [meaning, swapped] : sequences) {
    for_each_draw(meaning, [&](const Motion& motion, const std::string& draw) {
      const CheckResult result = check_meaning(motion, meaning);
      if (!result.satisfied) failures += draw + " -> " + result.reason + "\n";
      if (check_meaning(motion, swapped).satisfied)
        failures += draw + " passed as " + describe(swapped) + "\n";
    });
  }
  EXPECT_TRUE(failures.empty()) << failures;
}

// Ground truth: a kneel before a stand up stays down and the stand up rises from the knees,
// both passing their checks (and the stand up's from=knees stated or not), and a lone kneel's
// motion is no stand up.
TEST(BodyChecks, AKneelThenAStandUpPassesBothChecks) {
  std::string failures;
  int tried = 0;
  for (const double seconds : {0.0, 2.5})
    for (const Manner from : {Manner::kNone, Manner::kKnees}) {
      const Meaning meaning = meaning_of(
          {clause_of(Action::kKneel, Manner::kNone, seconds), clause_of(Action::kStandUp, from)});
      for_each_draw(meaning, [&](const Motion& motion, const std::string& draw) {
        ++tried;
        const CheckResult result = check_meaning(motion, meaning);
        if (!result.satisfied) failures += draw + ": " + result.reason + "\n";
        const CheckResult walked = check_meaning(
            motion, meaning_of({clause_of(Action::kKneel), clause_of(Action::kWalk)}));
        if (walked.satisfied) failures += draw + " passed as kneel; walk\n";
      });
    }
  const Meaning kneel = meaning_of({clause_of(Action::kKneel)});
  for_each_draw(kneel, [&](const Motion& motion, const std::string& draw) {
    if (check_meaning(motion, meaning_of({clause_of(Action::kStandUp, Manner::kKnees)})).satisfied)
      failures += draw + " passed as stand_up from=knees\n";
  });
  EXPECT_EQ(tried, 96);
  EXPECT_TRUE(failures.empty()) << failures;
}

// What each trunk action's motion is refused as: the other trunk actions (both sources of a
// pick up and a lift) and squat, bow, kneel and stand. The pairs the checks cannot tell apart
// (kAlsoPasses) are left out, and each is seen to pass.
std::vector<Clause> rival_clauses() {
  return {clause_of(Action::kPickUp, Manner::kFloor),
          clause_of(Action::kPickUp, Manner::kTable),
          clause_of(Action::kLift, Manner::kFloor),
          clause_of(Action::kLift, Manner::kTable),
          clause_of(Action::kBend),
          clause_of(Action::kSit),
          clause_of(Action::kStandUp),
          clause_of(Action::kStandUp, Manner::kKnees),
          clause_of(Action::kStandUp, Manner::kFloor),
          clause_of(Action::kSquat),
          clause_of(Action::kBow),
          clause_of(Action::kKneel),
          clause_of(Action::kStand)};
}

// Motion -> label pairs the checks accept (describe() of each): a stand up from the knees or
// the floor goes down on a knee (the kneel check asks a low pelvis and a knee on the floor), and
// one from the floor rises through kneeling.
const std::set<std::pair<std::string, std::string>> kAlsoPasses = {
    {"stand_up from=knees", "kneel"},
    {"stand_up from=floor", "kneel"},
    {"stand_up from=floor", "stand_up from=knees"}};

TEST(BodyChecks, TrunkActionsAreRefusedAsOtherActions) {
  const std::vector<Meaning> motions = {meaning_of({clause_of(Action::kPickUp, Manner::kFloor)}),
                                        meaning_of({clause_of(Action::kPickUp, Manner::kTable)}),
                                        meaning_of({clause_of(Action::kLift, Manner::kFloor)}),
                                        meaning_of({clause_of(Action::kLift, Manner::kTable)}),
                                        meaning_of({clause_of(Action::kBend)}),
                                        meaning_of({clause_of(Action::kSit)}),
                                        meaning_of({clause_of(Action::kStandUp)}),
                                        meaning_of({clause_of(Action::kStandUp, Manner::kKnees)}),
                                        meaning_of({clause_of(Action::kStandUp, Manner::kFloor)})};
  int tried = 0;
  std::string accepted;
  std::set<std::pair<std::string, std::string>> also_passed;  // of kAlsoPasses, seen to pass
  for (const Meaning& meaning : motions) {
    const Clause& done = meaning.clauses[0];
    for_each_draw(meaning, [&](const Motion& motion, const std::string& draw) {
      for (const Clause& rival : rival_clauses()) {
        const Meaning label = meaning_of({rival});
        if (rival == done) continue;
        const std::pair<std::string, std::string> pair = {describe(meaning), describe(label)};
        const CheckResult result = check_meaning(motion, label);
        if (kAlsoPasses.contains(pair)) {
          if (result.satisfied) also_passed.insert(pair);
          continue;
        }
        ++tried;
        if (result.satisfied) accepted += draw + " passed as " + describe(label) + "\n";
      }
    });
  }
  EXPECT_GT(tried, 1000);
  EXPECT_TRUE(accepted.empty()) << accepted;
  // Every pair left out does pass (else it belongs among the refused).
  for (const auto& pair : kAlsoPasses)
    EXPECT_TRUE(also_passed.contains(pair)) << pair.first << " never passed as " << pair.second;
}

// And the old actions are refused as trunk actions.
TEST(BodyChecks, OldActionsAreNotTrunkActions) {
  std::vector<Clause> olds;
  for (const Action old :
       {Action::kStand, Action::kWalk, Action::kJog, Action::kRun, Action::kTurn, Action::kCircle,
        Action::kJump, Action::kHop, Action::kWave, Action::kRaiseArms, Action::kKick,
        Action::kSquat, Action::kKneel, Action::kBow})
    olds.push_back(clause_of(old));
  for (const Side side : {Side::kLeft, Side::kRight, Side::kBoth}) {
    Clause raise = clause_of(Action::kRaiseArms);
    raise.side = side;
    olds.push_back(raise);
  }
  std::string accepted;
  for (const Clause& old : olds) {
    for_each_draw(meaning_of({old}), [&](const Motion& motion, const std::string& draw) {
      for (const Clause& rival : rival_clauses()) {
        const Meaning label = meaning_of({rival});
        const bool trunk = rival.action == Action::kPickUp || rival.action == Action::kLift ||
                           rival.action == Action::kBend || rival.action == Action::kSit ||
                           rival.action == Action::kStandUp;
        if (trunk && check_meaning(motion, label).satisfied)
          accepted += draw + " passed as " + describe(label) + "\n";
      }
    });
  }
  EXPECT_TRUE(accepted.empty()) << accepted;
}

}  // namespace
}  // namespace jl2p
