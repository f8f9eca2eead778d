#include "jl2p/text/vocabulary.hpp"

#include <gtest/gtest.h>

#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::text {
namespace {

using Words = std::vector<std::string>;

Vocabulary sample_vocabulary() {
  return Vocabulary::build({{"a", "person", "walks", "forward"},
                            {"a", "person", "waves"},
                            {"walk", "jog", "wave", "carry", "slow", "a"}});
}

TEST(Vocabulary, PadAndUnkFirstThenMostFrequentWithAlphabeticalTies) {
  const Vocabulary v = sample_vocabulary();
  EXPECT_EQ(v.word(Vocabulary::kPad), "<pad>");
  EXPECT_EQ(v.word(Vocabulary::kUnk), "<unk>");
  EXPECT_EQ(v.word(2), "a");       // 3 times
  EXPECT_EQ(v.word(3), "person");  // twice
  EXPECT_EQ(v.word(4), "carry");   // once, alphabetical
  EXPECT_EQ(v.size(), 12u);
  const Vocabulary frequent = Vocabulary::build({{"a", "b"}, {"a"}}, /*min_count=*/2);
  EXPECT_EQ(frequent.words(), (Words{"<pad>", "<unk>", "a"}));
}

TEST(Vocabulary, UnknownWordsFallBackToTheirBaseFormThenUnk) {
  const Vocabulary v = sample_vocabulary();
  EXPECT_EQ(v.lookup("walks"), v.find("walks"));  // exact match wins
  EXPECT_EQ(v.lookup("walking"), v.find("walk"));
  EXPECT_EQ(v.lookup("walked"), v.find("walk"));
  EXPECT_EQ(v.lookup("jogging"), v.find("jog"));
  EXPECT_EQ(v.lookup("waving"), v.find("wave"));
  EXPECT_EQ(v.lookup("waved"), v.find("wave"));
  EXPECT_EQ(v.lookup("carries"), v.find("carry"));
  EXPECT_EQ(v.lookup("slowly"), v.find("slow"));
  EXPECT_EQ(v.lookup("somersault"), Vocabulary::kUnk);
  EXPECT_EQ(v.encode(Words{"a", "person", "jogging"}),
            (std::vector<std::int32_t>{v.find("a"), v.find("person"), v.find("jog")}));
}

TEST(Vocabulary, RoundTripsThroughABinaryFile) {
  testing::TempDir dir;
  const Vocabulary v = sample_vocabulary();
  BinaryWriter writer;
  v.write(writer);
  writer.write_file(dir / "v.bin", "JL2PTEST", 1, Overwrite::kRefuse);
  BinaryReader reader = BinaryReader::open(dir / "v.bin", "JL2PTEST", 1);
  const Vocabulary loaded = Vocabulary::read(reader);
  reader.expect_end();
  EXPECT_EQ(loaded.words(), v.words());
  EXPECT_EQ(loaded.lookup("walking"), v.find("walk"));
}

TEST(Vocabulary, RejectsMalformedWordLists) {
  EXPECT_THROW(Vocabulary::from_words({"<unk>", "<pad>", "a"}, "v"), InputError);
  EXPECT_THROW(Vocabulary::from_words({"<pad>", "<unk>", "a", "a"}, "v"), InputError);
  EXPECT_THROW(Vocabulary::from_words({"<pad>", "<unk>", ""}, "v"), InputError);
}

TEST(BaseForms, StripsCommonEnglishInflections) {
  EXPECT_EQ(base_forms("stepped"), (Words{"stepp", "step", "steppe"}));
  EXPECT_EQ(base_forms("crouches"), (Words{"crouch", "crouche"}));
  EXPECT_TRUE(base_forms("walk").empty());
  EXPECT_TRUE(base_forms("press").empty());
  EXPECT_TRUE(base_forms("sing").empty());  // too short to be "s" + "ing"
}

}  // namespace
}  // namespace jl2p::text
