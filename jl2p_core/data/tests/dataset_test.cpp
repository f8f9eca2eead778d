#include "jl2p/data/dataset.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "jl2p/corpus/corpus.hpp"
#include "jl2p/corpus/synth.hpp"
#include "jl2p/motion/normaliser.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/text/tokenizer.hpp"
#include "jl2p/util/binary_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

DatasetSplit small_split() {
  DatasetSplit split;
  split.name = "train";
  split.fps = 12.5;
  split.facing_sigma_frames = 2.5;
  split.vocabulary = text::Vocabulary::build({{"a", "person", "walks"}, {"a", "person", "waves"}});
  FeatureMatrix a = FeatureMatrix::Random(5, kFeatureDim) * 100;
  FeatureMatrix b = FeatureMatrix::Random(3, kFeatureDim);
  Meaning meaning;
  meaning.clauses.push_back(
      {Action::kWave, Direction::kNone, Speed::kNone, 3, Side::kLeft, 0, Rotation::kNone});
  meaning.clauses.push_back({Action::kWipe, Direction::kNone, Speed::kNone, 2, Side::kRight, 0,
                             Rotation::kNone, 0, Manner::kCircles});
  split.add_motion("m0", a, std::nullopt);
  split.add_motion("m1", b, meaning);
  Performance performance;
  performance.meaning = meaning;
  performance.meaning.clauses[0].duration_s = 2.25;
  performance.meaning.clauses.push_back(
      {Action::kStand, Direction::kNone, Speed::kNone, 0, Side::kNone, 0, Rotation::kNone, 1.5});
  performance.frames = {{0, 1}, {1, 2}, {2, 3}};
  split.motions[1].performance = performance;
  split.sentences.push_back({"A person walks.", 0, 0.0, 0.32,
                             split.vocabulary.encode(text::tokenize("A person walks."))});
  split.sentences.push_back({"A person waves twice.", 1, 0.0, 0.16,
                             split.vocabulary.encode(text::tokenize("A person waves twice."))});
  return split;
}

TEST(Dataset, SavesAndLoadsEverythingExactly) {
  testing::TempDir dir;
  const DatasetSplit split = small_split();
  split.save(dir / "train.jl2pds", Overwrite::kRefuse);
  const DatasetSplit back = DatasetSplit::load(dir / "train.jl2pds");
  EXPECT_EQ(back.name, "train");
  EXPECT_DOUBLE_EQ(back.fps, 12.5);
  EXPECT_DOUBLE_EQ(back.facing_sigma_frames, 2.5);
  EXPECT_EQ(back.vocabulary.words(), split.vocabulary.words());
  ASSERT_EQ(back.motions.size(), 2u);
  EXPECT_EQ(back.motions[1].first_frame, 5u);
  EXPECT_EQ(back.motions[1].frame_count, 3u);
  EXPECT_FALSE(back.motions[0].meaning.has_value());
  EXPECT_EQ(back.motions[1].meaning, split.motions[1].meaning);
  EXPECT_FALSE(back.motions[0].performance.has_value());
  EXPECT_EQ(back.motions[1].performance, split.motions[1].performance);
  EXPECT_EQ(back.features, split.features);
  EXPECT_EQ(back.motion_features(1), split.motion_features(1));
  ASSERT_EQ(back.sentences.size(), 2u);
  EXPECT_EQ(back.sentences[1].text, "A person waves twice.");
  EXPECT_EQ(back.sentences[1].tokens, split.sentences[1].tokens);
  EXPECT_EQ(back.sentences[1].tokens.back(),
            text::Vocabulary::kUnk);  // "twice" is not in the vocabulary
}

// A version 1 file (before durations and performances) written field by field as its format
// had it: it still loads, with no performance and no durations.
TEST(Dataset, VersionOneFilesStillLoad) {
  testing::TempDir dir;
  BinaryWriter writer;
  writer.put_string("test");
  writer.put<double>(12.5);
  writer.put<double>(2.5);
  writer.put<std::uint32_t>(kFeatureDim);
  text::Vocabulary::build({{"a", "person", "waves"}}).write(writer);
  writer.put<std::uint64_t>(1);
  writer.put_string("m0");
  writer.put<std::uint32_t>(2);
  writer.put<std::uint8_t>(1);
  writer.put<std::uint64_t>(1);
  for (const std::uint8_t byte : {8, 0, 0, 2, 0}) writer.put<std::uint8_t>(byte);  // wave right
  writer.put<std::int32_t>(3);
  writer.put<double>(0);
  writer.put_array<float>(std::vector<float>(2 * kFeatureDim, 0.5f));
  writer.put<std::uint64_t>(0);
  writer.write_file(dir / "v1.jl2pds", "JL2PDSET", 1, Overwrite::kRefuse);
  const DatasetSplit back = DatasetSplit::load(dir / "v1.jl2pds");
  ASSERT_EQ(back.motions.size(), 1u);
  ASSERT_TRUE(back.motions[0].meaning.has_value());
  EXPECT_EQ(describe(*back.motions[0].meaning), "wave count=3 side=right");
  EXPECT_FALSE(back.motions[0].performance.has_value());
}

TEST(Dataset, DamagedOrInconsistentFilesAreRefused) {
  testing::TempDir dir;
  DatasetSplit split = small_split();
  split.save(dir / "ok.jl2pds", Overwrite::kRefuse);
  // Truncated: the container's size check.
  std::filesystem::copy_file(dir / "ok.jl2pds", dir / "short.jl2pds");
  std::filesystem::resize_file(dir / "short.jl2pds",
                               std::filesystem::file_size(dir / "ok.jl2pds") - 10);
  EXPECT_THROW(DatasetSplit::load(dir / "short.jl2pds"), InputError);
  // A flipped byte: the checksum.
  std::string bytes = read_file(dir / "ok.jl2pds");
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x40);
  std::ofstream(dir / "flipped.jl2pds", std::ios::binary) << bytes;
  EXPECT_THROW(DatasetSplit::load(dir / "flipped.jl2pds"), InputError);
  // Consistent container, inconsistent content: a token outside the vocabulary.
  split.sentences[0].tokens.push_back(99);
  split.save(dir / "token.jl2pds", Overwrite::kRefuse);
  try {
    DatasetSplit::load(dir / "token.jl2pds");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("token id 99 outside the vocabulary"), std::string::npos)
        << e.what();
  }
  split = small_split();
  split.sentences[1].motion = 7;
  split.save(dir / "motion.jl2pds", Overwrite::kRefuse);
  EXPECT_THROW(DatasetSplit::load(dir / "motion.jl2pds"), InputError);
  split = small_split();
  split.features[3] = std::numeric_limits<float>::quiet_NaN();
  split.save(dir / "nan.jl2pds", Overwrite::kRefuse);
  EXPECT_THROW(DatasetSplit::load(dir / "nan.jl2pds"), InputError);
}

TEST(Corpus, SyntheticSplitsAreDisjointSeededAndCompositional) {
  testing::TempDir dir;
  CorpusOptions options;
  write_synthetic_corpus(dir / "a", 240, 5, options, 2, Overwrite::kRefuse);
  std::map<std::string, DatasetSplit> splits;
  std::set<std::string> ids;
  std::size_t total = 0;
  for (const char* name : {"train", "val", "test", "test_compositional"}) {
    splits[name] = DatasetSplit::load(dir / "a" / (std::string(name) + ".jl2pds"));
    for (const auto& m : splits[name].motions) {
      EXPECT_TRUE(ids.insert(m.id).second) << m.id << " in two splits";
      ASSERT_TRUE(m.meaning.has_value());
    }
    total += splits[name].motions.size();
  }
  EXPECT_EQ(total, 240u);
  const double non_compositional =
      static_cast<double>(240 - splits["test_compositional"].motions.size());
  EXPECT_NEAR(static_cast<double>(splits["test"].motions.size()) / non_compositional, 0.2, 0.02);
  EXPECT_NEAR(static_cast<double>(splits["val"].motions.size()) / non_compositional, 0.08, 0.02);
  EXPECT_GT(splits["test_compositional"].motions.size(), 5u);
  // Training data never shows a held-out combination; the compositional split only those.
  for (std::size_t i = 0; i < splits["train"].motions.size(); ++i) {
    const SynthSample sample =
        synth_sample(5, std::stoull(splits["train"].motions[i].id.substr(1)), 12.5);
    EXPECT_FALSE(is_held_out_combination(sample.full)) << sample.text.sentence;
  }
  for (const auto& m : splits["test_compositional"].motions)
    EXPECT_TRUE(is_held_out_combination(*m.meaning) ||
                is_held_out_combination(synth_sample(5, std::stoull(m.id.substr(1)), 12.5).full));
  // One sentence per motion, tokens from the train vocabulary, features as the corpus rate.
  const DatasetSplit& train = splits["train"];
  EXPECT_EQ(train.sentences.size(), train.motions.size());
  EXPECT_DOUBLE_EQ(train.fps, 12.5);
  const FeatureNormaliser normaliser = FeatureNormaliser::load(dir / "a/normaliser.jl2pnorm");
  EXPECT_GT(normaliser.mean()(kFeatureRootHeight), 700.0);  // hip height of 1.55-1.95 m subjects
  EXPECT_LT(normaliser.mean()(kFeatureRootHeight), 1050.0);
  // Same seed, same files; another thread count too.
  write_synthetic_corpus(dir / "b", 240, 5, options, 1, Overwrite::kRefuse);
  EXPECT_EQ(read_file(dir / "a/train.jl2pds"), read_file(dir / "b/train.jl2pds"));
  EXPECT_EQ(read_file(dir / "a/annotations.json"), read_file(dir / "b/annotations.json"));
  EXPECT_THROW(write_synthetic_corpus(dir / "a", 10, 5, options, 1, Overwrite::kRefuse),
               InputError);
}

TEST(Corpus, RandomSplitsFollowTheFractions) {
  std::vector<std::string> ids;
  for (int i = 0; i < 100; ++i) ids.push_back(std::to_string(1000 + i));
  const auto splits = random_splits(ids, 11212, {"train", "val", "test"}, {0.6, 0.2, 0.2});
  EXPECT_EQ(splits.at("train").size(), 60u);
  EXPECT_EQ(splits.at("val").size(), 20u);
  EXPECT_EQ(splits.at("test").size(), 20u);
  EXPECT_EQ(random_splits(ids, 11212, {"train", "val", "test"}, {0.6, 0.2, 0.2}), splits);
  EXPECT_NE(random_splits(ids, 7, {"train", "val", "test"}, {0.6, 0.2, 0.2}), splits);
}

}  // namespace
}  // namespace jl2p
