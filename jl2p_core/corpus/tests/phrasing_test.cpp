// The KIT-ML-style phrasing of the procedural corpus (Phrasing::kKit): the same meanings and
// motions as the procedural phrasing, labels that the words and the motion both bear out, and
// the surface of typed text.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <random>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/checker/checker.hpp"
#include "jl2p/corpus/synth.hpp"
#include "jl2p/data/clause_defaults.hpp"
#include "jl2p/text/tokenizer.hpp"
// The generators' private helpers (with_typo), tested here directly.
#include "../src/phrasing.hpp"

namespace jl2p {
namespace {

using Words = std::vector<std::string>;

std::string join_words(const Words& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
  return text;
}

bool has_any(const Words& tokens, const Words& wanted) {
  return std::any_of(wanted.begin(), wanted.end(), [&](const std::string& w) {
    return std::find(tokens.begin(), tokens.end(), w) != tokens.end();
  });
}

// Words that state each attribute in either phrasing (the tokeniser lower-cases and splits
// hyphens: "counter-clockwise" -> "counter", "clockwise").
Words count_words(int n) {
  static const Words kSpelt = {"zero", "one",   "two",   "three", "four", "five",
                               "six",  "seven", "eight", "nine",  "ten"};
  Words words = {std::to_string(n)};
  if (n <= 10) words.push_back(kSpelt[static_cast<std::size_t>(n)]);
  if (n == 1) words.insert(words.end(), {"once", "single"});
  if (n == 2) words.push_back("twice");
  return words;
}

Words direction_words(Direction direction) {
  switch (direction) {
    case Direction::kForward: return {"forward", "forwards", "ahead", "front"};
    case Direction::kBackward: return {"backward", "backwards", "reverse", "back"};
    case Direction::kLeft: return {"left", "leftwards"};
    case Direction::kRight: return {"right", "rightwards"};
    case Direction::kInPlace: return {"place", "spot", "up"};
    case Direction::kUp:
      return {"up",       "upward",  "upwards", "above", "over",
              "overhead", "ceiling", "sky",     "air",   "high"};
    case Direction::kDown: return {"down", "downward", "downwards", "floor", "ground", "feet"};
    case Direction::kOut: return {"out", "sides", "side", "sideways", "wide"};
    default: return {};
  }
}

Words manner_words(Manner manner) {
  switch (manner) {
    case Manner::kFloor:
      return {"floor", "ground", "fours", "crawling", "lying", "lies", "lie", "laying"};
    case Manner::kTable: return {"table"};
    case Manner::kBackAndForth: return {"forth", "fro", "side"};
    case Manner::kCircles: return {"circles", "circle", "circular"};
    case Manner::kOverarm: return {"overarm", "overhand"};
    case Manner::kUnderarm: return {"underarm", "underhand"};
    case Manner::kKnees: return {"knees", "kneeling"};
    default: return {};
  }
}

Words speed_words(Speed speed) {
  switch (speed) {
    case Speed::kSlow: return {"slow", "slowly", "leisurely", "strolls", "strolling", "stroll"};
    case Speed::kFast:
      return {"fast", "quickly", "briskly",   "rapidly", "hastily",
              "high", "sprints", "sprinting", "sprint",  "full"};
    case Speed::kNormal: return {"normal", "moderate", "medium", "usual"};
    default: return {};
  }
}

Words angle_words(double angle) {
  if (angle == 90) return {"90", "ninety", "quarter", "90degree"};
  if (angle == 180) return {"180", "hundred", "around", "back", "half", "semicircle", "180degree"};
  return {"full", "whole", "complete"};
}

// The attributes a label states that the sentence's words do not ("count; side"), or "".
std::string labels_missing_from_words(const std::string& sentence, const Meaning& stated) {
  const Words tokens = text::tokenize(sentence);
  std::string missing;
  const auto require = [&](bool present, const char* what) {
    if (!present) missing += std::string(missing.empty() ? "" : "; ") + what;
  };
  for (const Clause& clause : stated.clauses) {
    // "a punch", "a nod": a count of one said by the article.
    const bool said_by_article =
        clause.count == 1 && (sentence.find("a punch") != std::string::npos ||
                              sentence.find("a nod") != std::string::npos);
    require(clause.count == 0 || has_any(tokens, count_words(clause.count)) || said_by_article,
            "count");
    require(
        clause.direction == Direction::kNone || has_any(tokens, direction_words(clause.direction)),
        "direction");
    require(clause.speed == Speed::kNone || has_any(tokens, speed_words(clause.speed)), "speed");
    require(clause.angle_deg == 0 || has_any(tokens, angle_words(clause.angle_deg)), "angle");
    require(clause.side != Side::kLeft || has_any(tokens, {"left"}), "side");
    require(clause.side != Side::kRight || has_any(tokens, {"right"}), "side");
    require(clause.side != Side::kBoth || has_any(tokens, {"both", "arms", "hands"}), "side");
    const Words counter = {"counter", "counterclockwise", "anticlockwise", "anti"};
    require(clause.rotation != Rotation::kClockwise ||
                (has_any(tokens, {"clockwise", "clock", "right"}) &&
                 (stated.clauses.size() > 1 || !has_any(tokens, counter))),
            "rotation");
    require(clause.rotation != Rotation::kCounterClockwise || has_any(tokens, counter) ||
                has_any(tokens, {"left"}),
            "rotation");
    require(clause.duration_s == 0 || has_any(tokens, {"seconds", "second", "secs", "sec", "s"}),
            "duration");
    require(clause.manner == Manner::kNone || has_any(tokens, manner_words(clause.manner)),
            "manner");
  }
  return missing;
}

bool takes_side(Action action) {
  return action == Action::kPoint || action == Action::kReach || action == Action::kWipe ||
         action == Action::kThrow || action == Action::kPunch;
}
bool takes_direction(Action action) {
  return action == Action::kPoint || action == Action::kReach || action == Action::kStretch ||
         action == Action::kLook;
}
bool takes_count(Action action) {
  return action == Action::kWipe || action == Action::kPunch || action == Action::kClap ||
         action == Action::kNod;
}

// The attributes the words of a one-clause sentence of an arm, trunk or head action say that
// its label leaves unstated ("direction; count"), or "": the words say nothing the label lacks.
// "go ahead and" (a polite opening) says no direction.
std::string words_missing_from_labels(std::string sentence, const Clause& stated,
                                      double duration_s) {
  for (const std::string_view opening : {"go ahead and ", "Go ahead and "}) {
    if (sentence.starts_with(opening)) sentence = sentence.substr(opening.size());
  }
  const Words tokens = text::tokenize(sentence);
  std::string missing;
  const auto require = [&](bool said, bool labelled, const char* what) {
    if (said && !labelled) missing += std::string(missing.empty() ? "" : "; ") + what;
  };
  const Action action = stated.action;
  // A stand up has no side: the hand it leans on ("gets up using the left hand") is none.
  const auto says_side = [&](const std::string& word) {
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      const bool helping_hand =
          action == Action::kStandUp && i + 1 < tokens.size() && tokens[i + 1] == "hand";
      if (tokens[i] == word && !helping_hand) return true;
    }
    return false;
  };
  for (const auto& [side, word] :
       {std::pair{Side::kLeft, "left"}, std::pair{Side::kRight, "right"}}) {
    const Direction lateral = side == Side::kLeft ? Direction::kLeft : Direction::kRight;
    require(says_side(word), stated.side == side || stated.direction == lateral, word);
  }
  if (takes_side(action)) require(has_any(tokens, {"both"}), stated.side == Side::kBoth, "both");
  if (takes_direction(action)) {
    const std::array<std::pair<Direction, Words>, 4> kSaid = {
        {{Direction::kUp, {"up", "upwards", "upward", "above", "ceiling", "sky", "air"}},
         {Direction::kDown, {"down", "downwards", "floor", "ground", "feet"}},
         {Direction::kForward, {"forward", "forwards", "ahead", "front"}},
         {Direction::kOut, {"sides", "sideways", "wide"}}}};
    for (const auto& [direction, words] : kSaid)
      require(has_any(tokens, words), stated.direction == direction, "direction");
  }
  for (int m = 1; m < kMannerCount; ++m) {
    const Manner manner = static_cast<Manner>(m);
    const bool kind =
        action == Action::kWipe      ? manner == Manner::kBackAndForth || manner == Manner::kCircles
        : action == Action::kThrow   ? manner == Manner::kOverarm || manner == Manner::kUnderarm
        : action == Action::kStandUp ? manner == Manner::kKnees || manner == Manner::kFloor
                                     : (action == Action::kPickUp || action == Action::kLift) &&
                                           (manner == Manner::kFloor || manner == Manner::kTable);
    Words words = manner_words(manner);
    std::erase(words, "side");  // "from side to side", but also "the left side"
    if (kind) require(has_any(tokens, words), stated.manner == manner, "manner");
  }
  Words numbers = {"once", "twice", "single"};
  for (int n = 1; n <= 20; ++n) {
    const Words words = count_words(n);
    numbers.insert(numbers.end(), words.begin(), words.end());
  }
  // A duration's number is no count.
  if (duration_s == 0) require(has_any(tokens, numbers), stated.count > 0, "count");
  require(has_any(tokens, {"seconds", "second", "secs", "sec", "s"}), stated.duration_s > 0,
          "duration");
  return missing;
}

TEST(KitPhrasing, KeepsTheMeaningSubjectAndMotionAndTheCheckerAgrees) {
  for (std::uint64_t i = 0; i < 150; ++i) {
    const SynthSample procedural = synth_sample(31, i, 12.5, {.variation = Variation::kCanonical});
    const SynthSample kit =
        synth_sample(31, i, 12.5, {.variation = Variation::kCanonical, .phrasing = Phrasing::kKit});
    EXPECT_EQ(kit.full, procedural.full);
    EXPECT_EQ(kit.height_mm, procedural.height_mm);
    EXPECT_TRUE(kit.motion.motion.positions() == procedural.motion.motion.positions()) << kit.id;
    ASSERT_EQ(kit.text.stated.clauses.size(), kit.full.clauses.size()) << kit.text.sentence;
    const CheckResult check = check_meaning(kit.motion.motion, kit.text.stated);
    EXPECT_TRUE(check.satisfied) << kit.id << " '" << kit.text.sentence << "': " << check.reason;
  }
}

// What is stated is the truth (a label never contradicts the motion), and the words say it.
void expect_stated_is_true_and_said(const Meaning& full, const Description& text) {
  ASSERT_EQ(text.stated.clauses.size(), full.clauses.size()) << text.sentence;
  for (std::size_t c = 0; c < full.clauses.size(); ++c) {
    const Clause& stated = text.stated.clauses[c];
    const Clause& truth = full.clauses[c];
    EXPECT_EQ(stated.action, truth.action) << text.sentence;
    EXPECT_TRUE(stated.count == 0 || stated.count == truth.count) << text.sentence;
    EXPECT_TRUE(stated.direction == Direction::kNone || stated.direction == truth.direction)
        << text.sentence;
    EXPECT_TRUE(stated.speed == Speed::kNone || stated.speed == truth.speed) << text.sentence;
    EXPECT_TRUE(stated.side == Side::kNone || stated.side == truth.side) << text.sentence;
    EXPECT_TRUE(stated.angle_deg == 0 || stated.angle_deg == truth.angle_deg) << text.sentence;
    EXPECT_TRUE(stated.rotation == Rotation::kNone || stated.rotation == truth.rotation)
        << text.sentence;
    EXPECT_TRUE(stated.duration_s == 0 || stated.duration_s == truth.duration_s) << text.sentence;
    EXPECT_TRUE(stated.manner == Manner::kNone || stated.manner == truth.manner) << text.sentence;
    // An arm or head action's direction goes unsaid only when it is the one the animation and
    // the checker give an unsaid direction.
    if (phrasing::is_arm_trunk_or_head_action(truth.action) &&
        stated.direction == Direction::kNone) {
      EXPECT_EQ(completed_clause(stated).direction, truth.direction) << text.sentence;
    }
  }
  EXPECT_EQ(labels_missing_from_words(text.sentence, text.stated), "")
      << "'" << text.sentence << "' " << describe(text.stated);
  if (full.clauses.size() == 1 && phrasing::is_arm_trunk_or_head_action(full.clauses[0].action)) {
    EXPECT_EQ(words_missing_from_labels(text.sentence, text.stated.clauses[0],
                                        full.clauses[0].duration_s),
              "")
        << "'" << text.sentence << "' " << describe(text.stated);
  }
}

// In both phrasings.
TEST(KitPhrasing, EveryStatedAttributeIsInTheWordsAndNothingIsStatedThatIsNotSo) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 8000; ++i) {
    const Meaning full = sample_full_meaning(rng);
    const Description text =
        describe_meaning(full, rng, i % 2 == 0 ? Phrasing::kKit : Phrasing::kProcedural);
    expect_stated_is_true_and_said(full, text);
    if (::testing::Test::HasFailure()) return;  // one sentence's failures are enough to read
  }
}

// The commands' meanings (durations, in place, three clauses) in every phrasing; no count of
// zero is ever said, and a command is in the imperative (no third-person subject).
TEST(CommandPhrasing, EveryStatedAttributeIsInTheWordsAndNothingIsStatedThatIsNotSo) {
  std::mt19937_64 rng(8);
  int durations = 0, three = 0;
  for (int i = 0; i < 8000; ++i) {
    const Meaning full = sample_command_meaning(rng);
    const Phrasing phrasing = std::array{Phrasing::kCommand, Phrasing::kKit, Phrasing::kProcedural,
                                         Phrasing::kMixed}[static_cast<std::size_t>(i % 4)];
    const Description text = describe_meaning(full, rng, phrasing);
    expect_stated_is_true_and_said(full, text);
    // Its mirror image (the training augmentation) says the mirrored meaning.
    expect_stated_is_true_and_said(mirrored(full),
                                   {mirrored_sentence(text.sentence), mirrored(text.stated)});
    const Words tokens = text::tokenize(text.sentence);
    EXPECT_FALSE(has_any(tokens, {"0", "zero"})) << text.sentence;
    if (phrasing == Phrasing::kCommand) {
      EXPECT_FALSE(has_any(tokens, {"person", "he", "she", "his", "her", "man", "woman"}))
          << text.sentence;
    }
    for (const Clause& clause : text.stated.clauses) durations += clause.duration_s > 0;
    three += text.stated.clauses.size() == 3;
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(durations, 800);
  EXPECT_GT(three, 500);
}

TEST(Mirroring, SwapsSideAndRotationWordsKeepingCaseAndEverythingElse) {
  EXPECT_EQ(mirrored_sentence("Wave your LEFT hand, then turn right."),
            "Wave your RIGHT hand, then turn left.");
  EXPECT_EQ(mirrored_sentence("walk a counter-clockwise circle; Anticlockwise, then clockwise"),
            "walk a clockwise circle; Clockwise, then counterclockwise");
  EXPECT_EQ(mirrored_sentence("counter clockwise, leftwards, upright, a counter, clock wise"),
            "clockwise, rightwards, upright, a counter, counterclockwise");
  EXPECT_EQ(mirrored_sentence(mirrored_sentence("sidestep to the right twice")),
            "sidestep to the right twice");
  const Meaning meaning = parse_description(
      "circle rot=clockwise angle=360; hop side=left count=2; walk dir=right", "test");
  EXPECT_EQ(
      mirrored(meaning),
      parse_description(
          "circle rot=counterclockwise angle=360; hop side=right count=2; walk dir=left", "test"));
  EXPECT_EQ(mirrored(mirrored(meaning)), meaning);
}

// Every sentence of both phrasings given a typo: the words that state something survive it.
TEST(KitPhrasing, ATypoNeverTouchesAWordThatStatesSomething) {
  std::mt19937_64 rng(10);
  int changed = 0;
  constexpr int kCount = 6000;
  for (int i = 0; i < kCount; ++i) {
    const Meaning full = sample_full_meaning(rng);
    const Description text =
        describe_meaning(full, rng, i % 2 == 0 ? Phrasing::kKit : Phrasing::kProcedural);
    const std::string typed = phrasing::with_typo(text.sentence, full, rng);
    changed += typed != text.sentence;
    EXPECT_EQ(labels_missing_from_words(typed, text.stated), "")
        << "'" << text.sentence << "' typed '" << typed << "'";
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(changed, 0.7 * kCount);  // most sentences have a word free to mistype (78%)
}

// The whole-body actions' sentences (ArmTrunkAndHeadPhrasing has the others').
TEST(KitPhrasing, ProgressiveSentencesUseTheIngForm) {
  std::mt19937_64 rng(8);
  int progressive = 0, ing = 0;
  for (int i = 0; i < 4000; ++i) {
    const Meaning full = sample_full_meaning(rng, kTwoClauseShare, ActionSet::kWholeBody);
    const Description text = describe_meaning(full, rng, Phrasing::kKit);
    const Words tokens = text::tokenize(text.sentence);
    for (std::size_t t = 0; t + 2 < tokens.size(); ++t) {
      if (tokens[t] != "is") continue;
      ++progressive;
      // "is first walking", "is slowly walking", "is side-stepping"
      const bool skip =
          tokens[t + 1] == "first" || tokens[t + 1] == "side" || tokens[t + 1].ends_with("ly");
      const std::string& verb = skip ? tokens[t + 2] : tokens[t + 1];
      EXPECT_FALSE(verb.ends_with("s")) << text.sentence;  // never "is walks"
      ing += verb.ends_with("ing") ? 1 : 0;                // typos aside
    }
  }
  EXPECT_GT(progressive, 400);
  EXPECT_GT(ing, 0.95 * progressive);
}

TEST(KitPhrasing, HasTheSurfaceAndOrdersOfTypedText) {
  std::mt19937_64 rng(9);
  constexpr int kCount = 5000;
  int lower_case = 0, no_full_stop = 0, before = 0, after = 0;
  std::set<std::string> kit_words, procedural_words;
  for (int i = 0; i < kCount; ++i) {
    // The whole-body actions, whose wordings are listed below ("180degree" is a turn's).
    const Meaning full = sample_full_meaning(rng, kTwoClauseShare, ActionSet::kWholeBody);
    const std::string sentence = describe_meaning(full, rng, Phrasing::kKit).sentence;
    lower_case += std::islower(static_cast<unsigned char>(sentence[0])) ? 1 : 0;
    no_full_stop += sentence.back() != '.' ? 1 : 0;
    const Words tokens = text::tokenize(sentence);
    before += has_any(tokens, {"before"}) ? 1 : 0;
    after += tokens.front() == "after" ? 1 : 0;
    kit_words.insert(tokens.begin(), tokens.end());
    const Words plain = text::tokenize(describe_meaning(full, rng).sentence);
    procedural_words.insert(plain.begin(), plain.end());
  }
  EXPECT_NEAR(lower_case / double(kCount), 0.3, 0.05);
  EXPECT_NEAR(no_full_stop / double(kCount), 0.3, 0.05);
  EXPECT_GT(before, 20);
  EXPECT_GT(after, 20);
  // The KIT-ML wordings are there, and the typos make words no template has.
  for (const char* word : {"performs", "somebody", "counter", "180degree", "medium", "few"})
    EXPECT_TRUE(kit_words.count(word)) << word;
  EXPECT_GT(kit_words.size(), procedural_words.size() + 100);
}

TEST(SynthOptions, TheTwoClauseShareIsTheShareOfTwoClauseMeanings) {
  for (const double share : {0.0, 0.5, 1.0}) {
    int two = 0;
    for (std::uint64_t i = 0; i < 400; ++i)
      two += synth_sample(6, i, 12.5, {.two_clause_share = share}).full.clauses.size() == 2;
    EXPECT_NEAR(two / 400.0, share, 0.06) << share;
  }
}

TEST(KitPhrasing, TheProceduralPhrasingIsUnchangedByTheOption) {
  // Corpora made before the option existed are made again byte for byte.
  for (std::uint64_t i = 0; i < 50; ++i) {
    EXPECT_EQ(synth_sample(4, i, 12.5).text.sentence,
              synth_sample(4, i, 12.5, {.phrasing = Phrasing::kProcedural}).text.sentence);
  }
  // The first three sentences of `jl2p data synth --seed 1` before the option was added (and
  // before the arm, trunk and head actions).
  const SynthOptions old{.variation = Variation::kCanonical, .actions = ActionSet::kWholeBody};
  EXPECT_EQ(synth_sample(1, 0, 12.5, old).text.sentence, "A man walks 4 steps ahead.");
  EXPECT_EQ(synth_sample(1, 1, 12.5, old).text.sentence, "Someone leaps ahead.");
  EXPECT_EQ(synth_sample(1, 2, 12.5, old).text.sentence,
            "He turns a hundred and eighty degrees right.");
}

// ---- the arm, trunk and head actions ----

constexpr std::array<Action, 14> kArmTrunkAndHeadActions = {
    Action::kPoint, Action::kReach,   Action::kPickUp, Action::kLift,    Action::kWipe,
    Action::kThrow, Action::kPunch,   Action::kClap,   Action::kStretch, Action::kBend,
    Action::kSit,   Action::kStandUp, Action::kNod,    Action::kLook};

// Every arm, trunk and head action with each value of each attribute it takes (a duration
// instead of a count, as the commands' meanings have it).
std::vector<Clause> every_arm_trunk_and_head_clause() {
  std::vector<Clause> clauses;
  for (const Action action : kArmTrunkAndHeadActions) {
    std::vector<Side> sides = {Side::kNone};
    if (takes_side(action)) sides = {Side::kLeft, Side::kRight};
    if (action == Action::kReach || action == Action::kPunch) sides.push_back(Side::kBoth);
    std::vector<Direction> directions = {Direction::kNone};
    if (action == Action::kPoint)
      directions = {Direction::kForward, Direction::kLeft, Direction::kRight, Direction::kUp,
                    Direction::kDown};
    if (action == Action::kReach)
      directions = {Direction::kForward, Direction::kUp, Direction::kDown};
    if (action == Action::kStretch) directions = {Direction::kUp, Direction::kOut};
    if (action == Action::kLook)
      directions = {Direction::kLeft, Direction::kRight, Direction::kUp, Direction::kDown};
    std::vector<Manner> manners = {Manner::kNone};
    if (action == Action::kPickUp || action == Action::kLift)
      manners = {Manner::kFloor, Manner::kTable};
    if (action == Action::kWipe) manners = {Manner::kBackAndForth, Manner::kCircles};
    if (action == Action::kThrow) manners = {Manner::kOverarm, Manner::kUnderarm};
    std::vector<std::pair<int, double>> amounts = {{takes_count(action) ? 3 : 0, 0.0}};
    if (action == Action::kPunch || action == Action::kNod) amounts.push_back({1, 0});
    if (takes_duration(action)) amounts.push_back({0, 3.5});
    for (const Side side : sides)
      for (const Direction direction : directions)
        for (const Manner manner : manners)
          for (const auto& [count, seconds] : amounts)
            clauses.push_back({.action = action,
                               .direction = direction,
                               .count = count,
                               .side = side,
                               .duration_s = seconds,
                               .manner = manner});
  }
  return clauses;
}

// In all three phrasings: the words state what the label says and nothing it does not, and
// every attribute of every action is said by some sentence.
TEST(ArmTrunkAndHeadPhrasing, SaysEveryAttributeAndOnlyWhatTheLabelStates) {
  std::mt19937_64 rng(12);
  for (const Clause& clause : every_arm_trunk_and_head_clause()) {
    for (const Phrasing phrasing : {Phrasing::kProcedural, Phrasing::kKit, Phrasing::kCommand}) {
      Clause said;  // every attribute some sentence stated
      for (int i = 0; i < 40; ++i) {
        const Meaning full{{clause}};
        const Description text = describe_meaning(full, rng, phrasing);
        expect_stated_is_true_and_said(full, text);
        if (::testing::Test::HasFailure()) return;
        const Clause& stated = text.stated.clauses[0];
        if (stated.side != Side::kNone) said.side = stated.side;
        if (stated.direction != Direction::kNone) said.direction = stated.direction;
        if (stated.manner != Manner::kNone) said.manner = stated.manner;
        if (stated.count != 0) said.count = stated.count;
        if (stated.duration_s != 0) said.duration_s = stated.duration_s;
      }
      said.action = clause.action;
      EXPECT_EQ(describe({{said}}), describe({{clause}})) << static_cast<int>(phrasing);
    }
  }
}

// Sentences of these actions, in -ing forms too ("A person is wiping ..."), and after "is".
TEST(ArmTrunkAndHeadPhrasing, ProgressiveSentencesUseTheIngForm) {
  std::mt19937_64 rng(13);
  int progressive = 0, ing = 0;
  for (const Clause& clause : every_arm_trunk_and_head_clause()) {
    for (int i = 0; i < 30; ++i) {
      const Phrasing phrasing = i % 2 ? Phrasing::kKit : Phrasing::kProcedural;
      const Words tokens = text::tokenize(describe_meaning({{clause}}, rng, phrasing).sentence);
      for (std::size_t t = 0; t + 1 < tokens.size(); ++t) {
        if (tokens[t] != "is") continue;
        ++progressive;
        EXPECT_FALSE(tokens[t + 1].ends_with("s")) << join_words(tokens);  // never "is points"
        ing += tokens[t + 1].ends_with("ing") ? 1 : 0;                     // typos aside
      }
    }
  }
  EXPECT_GT(progressive, 300);
  EXPECT_GT(ing, 0.98 * progressive);
}

// A whole-body corpus is one made before these actions: none drawn, the same meanings.
TEST(ActionSets, WholeBodyMeaningsDrawNoArmTrunkOrHeadAction) {
  std::mt19937_64 rng(14);
  for (int i = 0; i < 20000; ++i) {
    for (const Meaning& meaning : {sample_full_meaning(rng, 0.5, ActionSet::kWholeBody),
                                   sample_command_meaning(rng, ActionSet::kWholeBody)}) {
      for (const Clause& clause : meaning.clauses) {
        ASSERT_FALSE(phrasing::is_arm_trunk_or_head_action(clause.action)) << describe(meaning);
      }
    }
  }
  // The first sentences of `jl2p data synth --seed 5 --meanings commands --phrasing mixed`
  // before these actions existed.
  const SynthOptions old{.phrasing = Phrasing::kMixed,
                         .meanings = MeaningSet::kCommands,
                         .actions = ActionSet::kWholeBody};
  EXPECT_EQ(synth_sample(5, 0, 12.5, old).text.sentence, "Running ahead at a slow pace.");
  EXPECT_EQ(synth_sample(5, 1, 12.5, old).text.sentence,
            "go ahead and walk in forward direction at medium speed for five seconds");
  EXPECT_EQ(synth_sample(5, 2, 12.5, old).text.sentence,
            "run some steps straight forward quite fast for 4 seconds");
}

// 20000 meanings of the commands' set or the classic one (two clauses in `two_clause_share`).
std::vector<Meaning> sampled_meanings(std::uint64_t seed, bool commands, double two_clause_share) {
  std::mt19937_64 rng(seed);
  std::vector<Meaning> meanings;
  for (int i = 0; i < 20000; ++i) {
    meanings.push_back(commands ? sample_command_meaning(rng)
                                : sample_full_meaning(rng, two_clause_share));
  }
  return meanings;
}

// Seated (after a sit, until stand_up) only stand_up or an action done seated; stand_up only
// first, seated or after a kneel; a sit that has a clause after it is mostly followed by
// stand_up, a kneel half the time; a first stand up rises from the knees 35% of the time, from
// the floor 25%. (And
// alternating punches are at least two.)
TEST(ActionSets, SittingAndStandingUpFollowTheSequencingRules) {
  for (const bool commands : {false, true}) {
    int sits_followed = 0, stood_up = 0, first_stand_ups = 0, from_knees = 0, from_floor = 0;
    int kneels_followed = 0, stood_from_kneel = 0;
    for (const Meaning& meaning : sampled_meanings(17, commands, 0.5)) {
      EXPECT_EQ(posture_problem(meaning), "") << describe(meaning);
      bool seated = false;
      for (std::size_t c = 0; c < meaning.clauses.size(); ++c) {
        const Action action = meaning.clauses[c].action;
        const bool after_kneel = c > 0 && meaning.clauses[c - 1].action == Action::kKneel;
        if (action == Action::kStandUp) {
          EXPECT_TRUE(c == 0 || seated || after_kneel) << describe(meaning);
          first_stand_ups += c == 0;
          from_knees += c == 0 && meaning.clauses[c].manner == Manner::kKnees;
          from_floor += c == 0 && meaning.clauses[c].manner == Manner::kFloor;
        } else if (seated) {
          EXPECT_TRUE(can_be_done_seated(action)) << describe(meaning);
        }
        if (action == Action::kPunch && meaning.clauses[c].side == Side::kBoth) {
          EXPECT_GE(meaning.clauses[c].count, 2) << describe(meaning);  // one with each fist
        }
        if (c > 0 && meaning.clauses[c - 1].action == Action::kSit) {
          ++sits_followed;
          stood_up += action == Action::kStandUp;
        }
        if (after_kneel) {
          ++kneels_followed;
          stood_from_kneel += action == Action::kStandUp;
        }
        if (action == Action::kSit) seated = true;
        if (action == Action::kStandUp) seated = false;
      }
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(sits_followed, 100) << commands;
    EXPECT_NEAR(stood_up / double(sits_followed), 0.75, 0.08) << commands;
    EXPECT_GT(first_stand_ups, 200)
        << commands;  // a lone stand up starts seated, kneeling or lying
    EXPECT_NEAR(from_knees / double(first_stand_ups), 0.35, 0.08) << commands;
    EXPECT_NEAR(from_floor / double(first_stand_ups), 0.25, 0.08) << commands;
    EXPECT_GT(kneels_followed, 50) << commands;
    EXPECT_NEAR(stood_from_kneel / double(kneels_followed), 0.5, 0.1) << commands;
  }
}

// A kneel and then a stand up, in every phrasing: the stand up is worded plainly about half the
// time ("stands up again", "get back up"), its source left to the kneel before it, and the kneel
// that stays down is never worded as getting up; a lone kneel never says it stands up either
// (that wording is of the two clauses). The labels keep both clauses.
TEST(KneelPhrasing, AStandUpAfterAKneelIsSometimesWordedPlainly) {
  const Meaning kneel_then_stand = parse_description("kneel; stand_up from=knees", "test");
  const Meaning lone_kneel = parse_description("kneel", "test");
  std::mt19937_64 rng(23);
  for (const Phrasing phrasing : {Phrasing::kProcedural, Phrasing::kKit, Phrasing::kCommand}) {
    int plain = 0;
    const int sentences = 400;
    for (int i = 0; i < sentences; ++i) {
      const Description text = describe_meaning(kneel_then_stand, rng, phrasing);
      ASSERT_EQ(text.stated.clauses.size(), 2u) << text.sentence;
      EXPECT_EQ(text.stated.clauses[0].action, Action::kKneel) << text.sentence;
      EXPECT_EQ(text.stated.clauses[1].action, Action::kStandUp) << text.sentence;
      plain += text.stated.clauses[1].manner == Manner::kNone;
      EXPECT_EQ(with_stand_up_sources(text.stated).clauses[1].manner, Manner::kKnees)
          << text.sentence;
      const Words alone = text::tokenize(describe_meaning(lone_kneel, rng, phrasing).sentence);
      EXPECT_FALSE(has_any(alone, {"up", "stands", "standing", "stand", "rises"}))
          << join_words(alone);
    }
    EXPECT_NEAR(plain / double(sentences), 0.5, 0.12) << static_cast<int>(phrasing);
  }
  // The corpora of the whole-body actions, which have no stand up, still say a kneel's rise.
  int rises = 0;
  for (int i = 0; i < 400; ++i) {
    const Words alone = text::tokenize(
        describe_meaning(lone_kneel, rng, Phrasing::kKit, ActionSet::kWholeBody).sentence);
    rises += has_any(alone, {"up"});
  }
  EXPECT_GT(rises, 0);
}

// A first clause's stand up, in KIT-ML's wording, says where it starts in its subject in about
// three sentences in ten, in a sentence of one clause or of several ("A kneeling person gets up
// and then walks forward", "A sitting person is standing up"), and a stand up says how it is
// helped a quarter of the time it is worded so; the labels keep every clause and its source.
TEST(KitPhrasing, AStandUpSaysWhereItStartsInItsSubjectAndHowItIsHelped) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"stand_up from=knees", {"kneeling", "knees", "kneeled"}},
      {"stand_up", {"sitting", "seated"}},
      {"stand_up from=floor; walk dir=forward", {"crawling", "fours", "lying"}}};
  std::mt19937_64 rng(29);
  for (const auto& [description, start_words] : cases) {
    const Meaning meaning = parse_description(description, "test");
    int said_in_subject = 0, helped = 0;
    const int sentences = 600;
    for (int i = 0; i < sentences; ++i) {
      const Description text = describe_meaning(meaning, rng, Phrasing::kKit);
      ASSERT_EQ(text.stated.clauses.size(), meaning.clauses.size()) << text.sentence;
      EXPECT_EQ(text.stated.clauses[0].action, Action::kStandUp) << text.sentence;
      const Words tokens = text::tokenize(text.sentence);
      // "A kneeling person stands up": the start word before the verb of rising.
      const auto verb = std::find_if(tokens.begin(), tokens.end(), [](const std::string& w) {
        return w == "stands" || w == "gets" || w == "rises" || w == "standing" || w == "getting" ||
               w == "rising";
      });
      if (std::any_of(tokens.begin(), verb, [&](const std::string& w) {
            return std::find(start_words.begin(), start_words.end(), w) != start_words.end();
          })) {
        ++said_in_subject;
        EXPECT_EQ(text.stated.clauses[0].manner, meaning.clauses[0].manner) << text.sentence;
      }
      helped += has_any(tokens, {"using", "support", "help", "supporting", "pushing", "leaning"});
    }
    EXPECT_NEAR(said_in_subject / double(sentences), 0.3, 0.08) << description;
    // A quarter of the stand ups said in the subject (0.3) or in KIT-ML's words (0.7 x 0.6).
    EXPECT_NEAR(helped / double(sentences), 0.25 * (0.3 + 0.7 * 0.6), 0.05) << description;
  }
}

// Both sets draw every arm, trunk and head action, each in at least 2% of the clauses and all
// in about 35%; the whole-body actions keep their shares relative to one another (walking is
// still 28 in 98 of them, within 10%).
TEST(ActionSets, EveryArmTrunkAndHeadActionIsInBothMeaningSets) {
  for (const bool commands : {false, true}) {
    std::map<Action, int> clauses;
    int total = 0;
    for (const Meaning& meaning : sampled_meanings(16, commands, kTwoClauseShare)) {
      for (const Clause& clause : meaning.clauses) ++clauses[clause.action];
      total += static_cast<int>(meaning.clauses.size());
    }
    int arm_trunk_and_head = 0;
    for (const Action action : kArmTrunkAndHeadActions) {
      EXPECT_GT(clauses[action], 0.02 * total) << action_name(action) << " " << commands;
      arm_trunk_and_head += clauses[action];
    }
    EXPECT_NEAR(arm_trunk_and_head / double(total), 0.35, 0.03) << commands;
    EXPECT_NEAR(clauses[Action::kWalk] / double(total - arm_trunk_and_head), 28.0 / 98, 0.028)
        << commands;
  }
}

}  // namespace
}  // namespace jl2p
