// The KIT-ML-style phrasing of the procedural corpus (Phrasing::kKit): the same meanings and
// motions as the procedural phrasing, labels that the words and the motion both bear out, and
// the surface of typed text.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "jl2p/checker/checker.hpp"
#include "jl2p/corpus/synth.hpp"
#include "jl2p/text/tokenizer.hpp"
// The generators' private helpers (with_typo), tested here directly.
#include "../src/phrasing.hpp"

namespace jl2p {
namespace {

using Words = std::vector<std::string>;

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
    require(clause.count == 0 || has_any(tokens, count_words(clause.count)), "count");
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
  }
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
  }
  EXPECT_EQ(labels_missing_from_words(text.sentence, text.stated), "")
      << "'" << text.sentence << "' " << describe(text.stated);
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
    const Description text = describe_meaning(sample_full_meaning(rng), rng,
                                              i % 2 == 0 ? Phrasing::kKit : Phrasing::kProcedural);
    const std::string typed = phrasing::with_typo(text.sentence, rng);
    changed += typed != text.sentence;
    EXPECT_EQ(labels_missing_from_words(typed, text.stated), "")
        << "'" << text.sentence << "' typed '" << typed << "'";
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(changed, 0.7 * kCount);  // most sentences have a word free to mistype (78%)
}

TEST(KitPhrasing, ProgressiveSentencesUseTheIngForm) {
  std::mt19937_64 rng(8);
  int progressive = 0, ing = 0;
  for (int i = 0; i < 4000; ++i) {
    const Description text = describe_meaning(sample_full_meaning(rng), rng, Phrasing::kKit);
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
    const Meaning full = sample_full_meaning(rng);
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
  // The first three sentences of `jl2p data synth --seed 1` before the option was added.
  EXPECT_EQ(synth_sample(1, 0, 12.5, {.variation = Variation::kCanonical}).text.sentence,
            "A man walks 4 steps ahead.");
  EXPECT_EQ(synth_sample(1, 1, 12.5, {.variation = Variation::kCanonical}).text.sentence,
            "Someone leaps ahead.");
  EXPECT_EQ(synth_sample(1, 2, 12.5, {.variation = Variation::kCanonical}).text.sentence,
            "He turns a hundred and eighty degrees right.");
}

}  // namespace
}  // namespace jl2p
