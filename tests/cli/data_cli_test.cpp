// `jl2p data ...` as a user runs it: corpora written, statistics printed, bad input refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <random>

#include "jl2p/corpus/procedural.hpp"
#include "jl2p/data/dataset.hpp"
#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/shared_data.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

using testing::is_one_error_line;
using testing::run_jl2p;

TEST(DataCli, EverySubcommandHasHelp) {
  for (const std::string command : {"synth", "import-kit", "import-humanml3d", "stats"}) {
    const auto result = run_jl2p({"data", command, "--help"});
    EXPECT_EQ(result.exit_code, 0) << command;
    EXPECT_NE(result.out.find("Usage"), std::string::npos) << command;
  }
}

TEST(DataCli, SynthWritesACorpusThatStatsDescribes) {
  testing::TempDir dir;
  const auto out = (dir / "corpus").string();
  const auto made = run_jl2p({"-q", "data", "synth", "--out", out, "--count", "60", "--seed", "3"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  for (const char* file : {"corpus.json", "annotations.json", "train.jl2pds", "test.jl2pds",
                           "normaliser.jl2pnorm", "splits/train.txt"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "corpus" / file)) << file;
  }
  const DatasetSplit train = DatasetSplit::load(dir / "corpus/train.jl2pds");
  EXPECT_GT(train.motions.size(), 30u);
  EXPECT_DOUBLE_EQ(train.fps, 12.5);

  const auto stats = run_jl2p({"data", "stats", out});
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  EXPECT_NE(stats.out.find("train"), std::string::npos) << stats.out;
  EXPECT_NE(stats.out.find("vocabulary: "), std::string::npos) << stats.out;
  EXPECT_NE(stats.out.find("root_ty"), std::string::npos) << stats.out;

  // Again without --force: refused, nothing changed; with --force: replaced.
  const std::string before = read_file(dir / "corpus/corpus.json");
  const auto again = run_jl2p({"-q", "data", "synth", "--out", out, "--count", "10"});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(again.err)) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(read_file(dir / "corpus/corpus.json"), before);
  EXPECT_EQ(run_jl2p({"-q", "data", "synth", "--out", out, "--count", "10", "--force"}).exit_code,
            0);
  EXPECT_NE(read_file(dir / "corpus/corpus.json"), before);
}

TEST(DataCli, SynthInKitPhrasingSaysSoAndRefusesAnUnknownPhrasing) {
  testing::TempDir dir;
  const auto out = (dir / "kit").string();
  const auto made = run_jl2p(
      {"-q", "data", "synth", "--out", out, "--count", "40", "--seed", "3", "--phrasing", "kit"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  EXPECT_NE(read_file(dir / "kit/corpus.json").find("kit phrasing"), std::string::npos);

  const auto bad =
      run_jl2p({"-q", "data", "synth", "--out", (dir / "x").string(), "--phrasing", "shakespeare"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(bad.err)) << bad.err;
  EXPECT_NE(bad.err.find("--phrasing"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
}

TEST(DataCli, ImportKitTurnsTheRealReleaseFileIntoACorpus) {
  JL2P_REQUIRE_SHARED_DATA(data);
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "release");
  std::filesystem::copy_file(data / "kit-ml/00001_mmm.xml", dir / "release/00001_mmm.xml");
  std::ofstream(dir / "release/00001_annotations.json") << R"(["A person is walking forwards."])";
  std::ofstream(dir / "release/00001_meta.json") << "{}";
  const auto result = run_jl2p({"-q", "data", "import-kit", (dir / "release").string(), "--out",
                                (dir / "kit").string(), "--model",
                                (data / "kit-ml/mmm_reference_model.xml").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const DatasetSplit train = DatasetSplit::load(dir / "kit/train.jl2pds");
  ASSERT_EQ(train.motions.size(), 1u);
  EXPECT_EQ(train.motions[0].frame_count, 48u);  // 378 frames at 100 Hz -> every 8th
  ASSERT_EQ(train.sentences.size(), 1u);
  EXPECT_EQ(train.sentences[0].text, "A person is walking forwards.");
  EXPECT_EQ(train.vocabulary.word(train.sentences[0].tokens.back()), "forwards");

  const auto no_model = run_jl2p(
      {"-q", "data", "import-kit", (dir / "release").string(), "--out", (dir / "kit2").string()});
  EXPECT_EQ(no_model.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(no_model.err)) << no_model.err;
  EXPECT_NE(no_model.err.find("--model"), std::string::npos) << no_model.err;
}

// A HumanML3D-style new_joints/ID.npy of a motion: float32, (frames, 21, 3), millimetres.
void write_humanml3d_npy(const std::filesystem::path& path, const Motion& motion) {
  const std::string shape = "(" + std::to_string(motion.frame_count()) + ", 21, 3)";
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': " + shape + ", }";
  header.append(63 - (10 + header.size()) % 64, ' ');  // the data starts at a multiple of 64
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const auto length = static_cast<std::uint16_t>(header.size());
  out.put(static_cast<char>(length & 0xFF)).put(static_cast<char>(length >> 8));
  out << header;
  for (int f = 0; f < motion.frame_count(); ++f) {
    for (int j = 0; j < 21; ++j) {
      for (int a = 0; a < 3; ++a) {
        const auto v = static_cast<float>(motion.joint(f, j)[a]);
        out.write(reinterpret_cast<const char*>(&v), sizeof v);
      }
    }
  }
}

// An id a split file lists with no motion file is said on standard error, not dropped in
// silence; the motions that are there are imported.
TEST(DataCli, ImportHumanml3dWarnsOfSplitIdsWithoutFiles) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "h3d/new_joints");
  std::filesystem::create_directories(dir / "h3d/texts");
  std::mt19937_64 rng(5);
  Meaning meaning;
  Clause walk;
  walk.action = Action::kWalk;
  meaning.clauses = {walk};
  for (const char* id : {"000001", "000002"}) {
    write_humanml3d_npy(dir / "h3d/new_joints" / (std::string(id) + ".npy"),
                        animate(meaning, make_body(1700, rng), 20.0, rng).motion);
    std::ofstream(dir / "h3d/texts" / (std::string(id) + ".txt"))
        << "a person walks forward.#a/DET person/NOUN#0.0#0.0\n";
  }
  std::ofstream(dir / "h3d/train.txt") << "000001\n000009\n";
  std::ofstream(dir / "h3d/val.txt") << "000002\n";
  const auto r = run_jl2p({"-q", "data", "import-humanml3d", (dir / "h3d").string(), "--source-fps",
                           "20", "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1 ids of the split files have no motion in new_joints/ and are left out "
                       "(first: 000009 (train.txt))"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(DatasetSplit::load(dir / "out/train.jl2pds").motions.size(), 1u);
}

TEST(DataCli, BadInputIsOneErrorLineAndNoCorpus) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "broken/new_joints");
  std::filesystem::create_directories(dir / "broken/texts");
  std::ofstream(dir / "broken/new_joints/000001.npy") << "not numpy";
  std::ofstream(dir / "broken/texts/000001.txt") << "a person walks.#a/DET#0.0#0.0\n";
  const auto result = run_jl2p({"-q", "data", "import-humanml3d", (dir / "broken").string(),
                                "--out", (dir / "out").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err)) << result.err;
  EXPECT_NE(result.err.find("000001.npy: not a .npy file"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));  // no folder left behind

  const auto stats = run_jl2p({"data", "stats", (dir / "nothing").string()});
  EXPECT_EQ(stats.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(stats.err)) << stats.err;
  // Options out of range (NaN and infinities included) are refused where they are parsed: one
  // line naming the option and the range, no folder.
  const std::vector<std::vector<std::string>> bad = {
      {"synth", "--count", "0"},
      {"synth", "--two-clauses", "1.5"},
      {"synth", "--two-clauses", "nan"},
      {"synth", "--facing-sigma", "nan"},
      {"synth", "--facing-sigma", "-nan"},
      {"synth", "--facing-sigma", "1e300"},
      {"synth", "--fps", "2000"},
      {"synth", "--fps", "1e5"},
      {"synth", "--fps", "inf"},
      {"import-humanml3d", (dir / "broken").string(), "--source-fps", "1e-300"},
      {"import-humanml3d", (dir / "broken").string(), "--facing-sigma", "nan"}};
  for (const auto& options : bad) {
    std::vector<std::string> args = {"data"};
    args.insert(args.end(), options.begin(), options.end());
    args.insert(args.end(), {"--out", (dir / "x").string()});
    const auto r = run_jl2p(args);
    EXPECT_EQ(r.exit_code, 2) << options[2];
    EXPECT_TRUE(is_one_error_line(r.err)) << r.err;
    EXPECT_NE(r.err.find(options[options.size() - 2] + ": must be a"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x"));
  }
}

// A corpus command that fails while writing (here a folder stands where annotations.json goes;
// a full disk does the same) removes what it wrote: no normaliser without a corpus.json, and a
// rerun works.
TEST(DataCli, AFailedWriteLeavesNoPartialCorpus) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "out/annotations.json");
  const auto failed =
      run_jl2p({"-q", "data", "synth", "--out", (dir / "out").string(), "--count", "20"});
  EXPECT_EQ(failed.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(failed.err)) << failed.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out/normaliser.jl2pnorm"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/splits"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/corpus.json"));
  std::filesystem::remove(dir / "out/annotations.json");
  const auto again =
      run_jl2p({"-q", "data", "synth", "--out", (dir / "out").string(), "--count", "20"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/corpus.json"));
}

}  // namespace
}  // namespace jl2p
