// How the plan model reads words: Snowball keys of WordNet base forms, number phrases, WordNet
// substitutions onto the action verbs only, and a missing database named with its package.
#include "jl2p/text/lexicon.hpp"

#include <gtest/gtest.h>

#include <set>

#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::text {
namespace {

const Lexicon& lexicon() {
  return Lexicon::installed();
}

TEST(Lexicon, InflectionsShareOneKeyAndIrregularFormsFindTheirBase) {
  const Lexicon& l = lexicon();
  for (const char* form : {"walk", "walks", "walking", "walked"}) EXPECT_EQ(l.key(form), "walk");
  for (const char* form : {"wave", "waves", "waving", "waved"}) EXPECT_EQ(l.key(form), "wave");
  EXPECT_EQ(l.key("ran"), l.key("run"));
  EXPECT_EQ(l.key("running"), l.key("run"));
  EXPECT_EQ(l.key("knelt"), l.key("kneel"));
  EXPECT_EQ(l.key("stood"), l.key("stand"));
  EXPECT_EQ(l.key("feet"), l.key("foot"));
  EXPECT_EQ(l.key("hopping"), l.key("hop"));
  // A word that is a lemma itself keeps its form, though it is also an inflection of another.
  EXPECT_EQ(l.key("left"), "left");
  EXPECT_NE(l.key("left"), l.key("leave"));
}

std::vector<ReadWord> read_all(const std::string& sentence) {
  return lexicon().read(sentence, "test", 100, [](std::string_view) { return true; });
}

TEST(Lexicon, NumberPhrasesAreOneTokenWithTheirValue) {
  const auto value_of = [](const std::string& sentence) {
    std::vector<double> values;
    for (const ReadWord& w : read_all(sentence)) {
      if (w.is_number()) values.push_back(w.value);
    }
    return values;
  };
  EXPECT_EQ(value_of("walk forward for 2.5 seconds"), std::vector<double>{2.5});
  EXPECT_EQ(value_of("wave twenty five times"), std::vector<double>{25});
  EXPECT_EQ(value_of("turn a hundred and eighty degrees"), std::vector<double>{180});
  EXPECT_EQ(value_of("turn one hundred eighty degrees"), std::vector<double>{180});
  EXPECT_EQ(value_of("wait for two and a half seconds"), std::vector<double>{2.5});
  EXPECT_EQ(value_of("jump twice then hop once"), (std::vector<double>{2, 1}));
  EXPECT_EQ(value_of("take two three steps"), (std::vector<double>{2, 3}));
  EXPECT_EQ(value_of("a person walks"), std::vector<double>{});
  EXPECT_EQ(value_of("wave for a million seconds"), std::vector<double>{1e6});
  EXPECT_EQ(value_of("two thousand and five"), std::vector<double>{2005});
  const std::vector<ReadWord> turn = read_all("Turn 90degree left.");
  ASSERT_EQ(turn.size(), 4u);
  EXPECT_EQ(turn[1].key, "<num:90>");
  EXPECT_EQ(turn[2].key, lexicon().key("degree"));
  EXPECT_EQ(read_all("rotate 180 degrees")[1].key, "<num:180>");
  EXPECT_EQ(read_all("walk 3 steps")[1].key, "<num:int>");
  EXPECT_EQ(read_all("walk for 1.5 s")[2].key, "<num:frac>");
  EXPECT_EQ(read_all("a hundred and eighty")[0].surface, "a hundred and eighty");
}

TEST(Lexicon, ANegativeOrNotANumberIsAnErrorNamingIt) {
  const auto error = [](const char* sentence) {
    try {
      read_all(sentence);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("walk for -3 seconds"), "test: '-3': a count or a duration cannot be negative");
  EXPECT_EQ(error("-2.5 steps"), "test: '-2.5': a count or a duration cannot be negative");
  EXPECT_EQ(error("wave for nan seconds"),
            "test: 'nan' is not a number a count or a duration can take");
  EXPECT_EQ(error("walk twenty-five steps"), "no error");  // a hyphen between words
}

TEST(Lexicon, ContractionsAreSplit) {
  std::vector<std::string> surfaces;
  for (const ReadWord& w : read_all("Don't move, let's wait; the robot's arm")) {
    surfaces.push_back(w.surface);
  }
  EXPECT_EQ(surfaces, (std::vector<std::string>{"do", "not", "move", "let", "us", "wait", "the",
                                                "robot", "arm"}));
}

TEST(Lexicon, UnknownWordsBecomeActionWordsOnlyWhereWordNetLinksThem) {
  const Lexicon& l = lexicon();
  EXPECT_EQ(l.substitute("saunter"), "stroll");
  EXPECT_EQ(l.substitute("strolled"), "stroll");
  EXPECT_EQ(l.substitute("tiptoe"), "walk");
  EXPECT_EQ(l.substitute("spin"), "rotate");
  EXPECT_EQ(l.substitute("hunker"), "squat");
  EXPECT_EQ(l.substitute("beckon"), "wave");
  // The arm, trunk and head actions' senses: synonyms and kinds of their motions.
  EXPECT_EQ(l.substitute("hurl"), "throw");
  EXPECT_EQ(l.substitute("hurled"), "throw");
  EXPECT_EQ(l.substitute("applaud"), "clap");
  EXPECT_EQ(l.substitute("glance"), "look");
  EXPECT_EQ(l.substitute("peer"), "look");
  EXPECT_EQ(l.substitute("stoop"), "bend");
  EXPECT_EQ(l.substitute("perch"), "sit");
  EXPECT_EQ(l.substitute("heft"), "lift");
  EXPECT_EQ(l.substitute("sponge"), "wipe");
  EXPECT_EQ(l.substitute("indicate"), "point");
  EXPECT_EQ(l.substitute("rise"), "stand");  // "stand up": the anchor of a phrasal verb is its verb
  for (const char* other : {"swim", "fly", "climb", "juggle", "drive", "cook", "open", "dance",
                            "sew", "eat", "zzz", "the"}) {
    EXPECT_EQ(l.substitute(other), "") << other;
  }
  // read() substitutes only what the vocabulary lacks, and only onto what it has.
  const std::set<std::string> vocabulary = {l.key("walk"), l.key("forward")};
  const auto known = [&](std::string_view key) { return vocabulary.contains(std::string(key)); };
  const std::vector<ReadWord> words = l.read("tiptoe forward, spin", "test", 10, known);
  ASSERT_EQ(words.size(), 3u);
  EXPECT_EQ(words[0].read_as, "walk");
  EXPECT_EQ(words[0].key, l.key("walk"));
  EXPECT_EQ(words[1].read_as, "");
  EXPECT_EQ(words[2].read_as, "");  // "rotate" is not in this vocabulary
  EXPECT_EQ(words[2].key, l.key("spin"));
}

TEST(Lexicon, AMissingDatabaseIsNamedWithItsPackage) {
  testing::TempDir dir;
  try {
    WordNet wordnet(dir.path());
    FAIL() << "no error";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("data.verb"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wordnet-base"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jl2p::text
