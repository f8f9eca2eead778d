#include "jl2p/text/tokenizer.hpp"

#include <gtest/gtest.h>

#include "jl2p/util/error.hpp"

namespace jl2p::text {
namespace {

using Words = std::vector<std::string>;

std::string error_of(std::string_view sentence) {
  try {
    tokenize(sentence, "annotation 3");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Tokenize, LowerCasesAndSplitsPunctuationOff) {
  EXPECT_EQ(tokenize("A person walks FORWARDS."), (Words{"a", "person", "walks", "forwards"}));
  EXPECT_EQ(tokenize("  walk,\tthen   wave!\n"), (Words{"walk", "then", "wave"}));
  EXPECT_EQ(tokenize("(slowly) \"jumps\"; turns?"), (Words{"slowly", "jumps", "turns"}));
}

TEST(Tokenize, KeepsDigitsDecimalsAndInnerApostrophes) {
  EXPECT_EQ(tokenize("turns 90 degrees 2 times, 1.5 m."),
            (Words{"turns", "90", "degrees", "2", "times", "1.5", "m"}));
  EXPECT_EQ(tokenize("the person's arm doesn't move"),
            (Words{"the", "person's", "arm", "doesn't", "move"}));
  EXPECT_EQ(tokenize("someone\xE2\x80\x99s 'quoted' word"),  // U+2019 apostrophe
            (Words{"someone's", "quoted", "word"}));
}

TEST(Tokenize, SplitsHyphensDashesAndUnicodeSpaces) {
  EXPECT_EQ(tokenize("left-hand counter-clockwise"),
            (Words{"left", "hand", "counter", "clockwise"}));
  EXPECT_EQ(tokenize("walks\xE2\x80\x94then\xC2\xA0stops"),  // em dash, no-break space
            (Words{"walks", "then", "stops"}));
  EXPECT_EQ(tokenize("caf\xC3\xA9 na\xC3\xAFve"), (Words{"caf\xC3\xA9", "na\xC3\xAFve"}));
}

TEST(Tokenize, RejectsEmptyNonUtf8AndOverlongSentences) {
  EXPECT_NE(error_of("").find("annotation 3: has no words"), std::string::npos);
  EXPECT_NE(error_of(" \t\n ").find("has no words"), std::string::npos);
  EXPECT_NE(error_of("... !?").find("has no words"), std::string::npos);
  EXPECT_NE(error_of("walk \xFF fast").find("byte 5 is not valid UTF-8"), std::string::npos);
  EXPECT_NE(error_of("a \xC0\xAF").find("not valid UTF-8"), std::string::npos);      // overlong
  EXPECT_NE(error_of("a \xED\xA0\x80").find("not valid UTF-8"), std::string::npos);  // surrogate
  EXPECT_NE(error_of("cut \xE2\x80").find("not valid UTF-8"), std::string::npos);    // truncated
  std::string long_sentence;
  for (int i = 0; i < 10000; ++i) long_sentence += "walk ";
  EXPECT_NE(error_of(long_sentence).find("has 10000 words; at most 200"), std::string::npos);
}

}  // namespace
}  // namespace jl2p::text
