#include "jl2p/text/word_vectors.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>

#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::text {
namespace {

// A word2vec binary file of 3-d vectors: word i has the vector (i, i + 0.5, -i).
std::string word2vec_binary(const std::vector<std::string>& words, bool newline_after_vectors) {
  std::string out = std::to_string(words.size()) + " 3\n";
  for (std::size_t i = 0; i < words.size(); ++i) {
    out += words[i] + " ";
    const float v[3] = {static_cast<float>(i), static_cast<float>(i) + 0.5f,
                        -static_cast<float>(i)};
    out.append(reinterpret_cast<const char*>(v), sizeof(v));
    if (newline_after_vectors) out += "\n";
  }
  return out;
}

void write_plain(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

void write_gzip(const std::filesystem::path& path, const std::string& bytes) {
  gzFile file = gzopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(gzwrite(file, bytes.data(), static_cast<unsigned>(bytes.size())),
            static_cast<int>(bytes.size()));
  gzclose(file);
}

std::string error_loading(const std::filesystem::path& path) {
  try {
    load_word_vectors(path, {"walk"});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::vector<std::string> kFileWords = {"Walk", "walk", "Jump", "the", "wave"};

TEST(LoadWordVectors, ReadsWord2VecBinaryPlainAndGzippedKeepingOnlyWantedWords) {
  testing::TempDir dir;
  write_plain(dir / "v.bin", word2vec_binary(kFileWords, false));
  write_gzip(dir / "v.bin.gz", word2vec_binary(kFileWords, true));
  for (const char* name : {"v.bin", "v.bin.gz"}) {
    const WordVectors v = load_word_vectors(dir / name, {"walk", "jump", "run"});
    EXPECT_EQ(v.dim, 3u) << name;
    EXPECT_EQ(v.words_in_file, 5u) << name;
    ASSERT_EQ(v.vectors.size(), 2u) << name;
    // "walk" exists exactly (word 1) and wins over "Walk" (word 0); "jump" only as "Jump".
    EXPECT_EQ(v.vectors.at("walk"), (std::vector<float>{1, 1.5f, -1})) << name;
    EXPECT_EQ(v.vectors.at("jump"), (std::vector<float>{2, 2.5f, -2})) << name;
  }
}

TEST(LoadWordVectors, ReadsFastTextAndGloveText) {
  testing::TempDir dir;
  write_plain(dir / "v.vec", "2 2\nwalk 0.5 -1 \nWave 2 3e-1\n");
  write_gzip(dir / "glove.txt.gz", "walk 0.25 1 2\r\nwave 1 2 3\r\n");
  const WordVectors fasttext = load_word_vectors(dir / "v.vec", {"walk", "wave"});
  EXPECT_EQ(fasttext.dim, 2u);
  EXPECT_EQ(fasttext.vectors.at("walk"), (std::vector<float>{0.5f, -1}));
  EXPECT_EQ(fasttext.vectors.at("wave"), (std::vector<float>{2, 0.3f}));
  const WordVectors glove = load_word_vectors(dir / "glove.txt.gz", {"walk"});
  EXPECT_EQ(glove.dim, 3u);
  EXPECT_EQ(glove.words_in_file, 2u);
  EXPECT_EQ(glove.vectors.at("walk"), (std::vector<float>{0.25f, 1, 2}));
}

TEST(LoadWordVectors, MalformedFilesAreClearErrors) {
  testing::TempDir dir;
  std::string truncated = word2vec_binary(kFileWords, false);
  truncated.resize(truncated.size() - 5);
  write_plain(dir / "t.bin", truncated);
  EXPECT_NE(error_loading(dir / "t.bin").find("ends after 4 of the 5 words"), std::string::npos);
  write_plain(dir / "h.bin", "not a header\n");
  EXPECT_NE(error_loading(dir / "h.bin").find("h.bin:1: expected the word2vec header"),
            std::string::npos);
  write_plain(dir / "short.vec", "2 3\nwalk 1 2 3\nwave 1 2\n");
  EXPECT_NE(error_loading(dir / "short.vec").find("short.vec:3: has 2 values"), std::string::npos);
  write_plain(dir / "nan.txt", "walk 1 x 3\n");
  EXPECT_NE(error_loading(dir / "nan.txt").find("nan.txt:1: value 2 \"x\" is not a number"),
            std::string::npos);
  write_plain(dir / "count.vec", "3 1\nwalk 1\n");
  EXPECT_NE(error_loading(dir / "count.vec").find("has 1 words, its header announces 3"),
            std::string::npos);
  EXPECT_NE(error_loading(dir / "missing.bin").find("missing.bin: no such file"),
            std::string::npos);
}

TEST(FillEmbeddingTable, UsesExactThenBaseFormVectorsAndOneFixedUnknownVector) {
  const Vocabulary vocabulary = Vocabulary::build({{"walk", "walking", "jump", "zzz", "qqq"}});
  const std::unordered_set<std::string> wanted = words_to_load(vocabulary);
  EXPECT_TRUE(wanted.contains("walking"));
  EXPECT_TRUE(wanted.contains("walk"));
  WordVectors vectors;
  vectors.dim = 2;
  vectors.vectors = {{"walk", {1, 2}}, {"jump", {3, 4}}};
  Eigen::MatrixXf table(2, static_cast<Eigen::Index>(vocabulary.size()));
  const EmbeddingCoverage coverage = fill_embedding_table(vocabulary, vectors, table, 5);
  EXPECT_EQ(coverage.exact, 2u);
  EXPECT_EQ(coverage.base_form, 1u);
  EXPECT_EQ(coverage.unknown, (std::vector<std::string>{"qqq", "zzz"}));
  EXPECT_NEAR(coverage.covered_fraction(), 0.6, 1e-12);
  EXPECT_EQ(coverage.summary(),
            "vocabulary coverage: 60.0% (2 exact, 1 by base form, 2 unknown: qqq, zzz)");
  EXPECT_EQ(table.col(Vocabulary::kPad).norm(), 0.0f);
  EXPECT_EQ(table.col(vocabulary.find("walking")), Eigen::Vector2f(1, 2));
  EXPECT_EQ(table.col(vocabulary.find("jump")), Eigen::Vector2f(3, 4));
  EXPECT_EQ(table.col(vocabulary.find("zzz")), table.col(Vocabulary::kUnk));
  EXPECT_EQ(table.col(vocabulary.find("qqq")), table.col(Vocabulary::kUnk));
  EXPECT_GT(table.col(Vocabulary::kUnk).norm(), 0.0f);
  EXPECT_LE(table.col(Vocabulary::kUnk).cwiseAbs().maxCoeff(), 0.25f);
  Eigen::MatrixXf wrong(3, table.cols());
  EXPECT_THROW(fill_embedding_table(vocabulary, vectors, wrong, 5), InputError);
}

}  // namespace
}  // namespace jl2p::text
