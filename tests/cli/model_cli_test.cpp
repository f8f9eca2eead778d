// `jl2p train` and `jl2p generate` as a user runs them: a model trained on a corpus (procedural
// and a tiny KIT-ML release), motions generated from it, bad input refused with one error line.
#include <gtest/gtest.h>

#include <fstream>

#include "jl2p/model/model_file.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/shared_data.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

using testing::is_one_error_line;
using testing::run_jl2p;

constexpr const char* kTinyConfig =
    "hidden_size: 16\nembedding_dim: 8\nbatch_size: 16\nwindow: 8\nmax_epochs: 3\nthreads: 2\n";

class ModelCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    std::ofstream(*dir_ / "tiny.yaml") << kTinyConfig;
    const auto synth =
        run_jl2p({"-q", "data", "synth", "--out", (*dir_ / "corpus").string(), "--count", "80"});
    ASSERT_EQ(synth.exit_code, 0) << synth.err;
    const auto train = run_jl2p({"-q", "train", "--data", (*dir_ / "corpus").string(), "--config",
                                 (*dir_ / "tiny.yaml").string(), "--out", model().string()});
    ASSERT_EQ(train.exit_code, 0) << train.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path model() { return *dir_ / "tiny.jl2pmodel"; }
  static const testing::TempDir& dir() { return *dir_; }
  static std::filesystem::path dir_path() { return dir_->path(); }

 private:
  static testing::TempDir* dir_;
};
testing::TempDir* ModelCli::dir_ = nullptr;

TEST_F(ModelCli, TrainWritesALoadableModelAndRemovesItsCheckpoint) {
  const model::TrainedModel loaded = model::TrainedModel::load(model());
  EXPECT_EQ(loaded.config().hidden_size, 16);
  EXPECT_EQ(loaded.window, 8);
  EXPECT_NE(loaded.training_json.find("jl2p train --data"), std::string::npos)
      << loaded.training_json;
  EXPECT_FALSE(std::filesystem::exists(model().string() + ".ckpt"));

  // Refused before any training: the existing model is untouched.
  const std::string before = read_file(model());
  const auto again = run_jl2p({"-q", "train", "--data", (dir() / "corpus").string(), "--config",
                               (dir() / "tiny.yaml").string(), "--out", model().string()});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(again)) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(read_file(model()), before);

  // An output folder that does not exist is refused before an epoch is trained, not after.
  const auto nowhere = run_jl2p({"-q", "train", "--data", (dir() / "corpus").string(), "--config",
                                 (dir() / "tiny.yaml").string(), "--out",
                                 (dir() / "no-such" / "m.jl2pmodel").string()});
  EXPECT_EQ(nowhere.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(nowhere)) << nowhere.err;
  EXPECT_NE(nowhere.err.find("no-such' does not exist"), std::string::npos) << nowhere.err;
  EXPECT_EQ(nowhere.err.find("epoch"), std::string::npos) << nowhere.err;
}

// train reads corpus.json with the reader `data stats` uses: a manifest one refuses, both refuse.
TEST_F(ModelCli, TrainRefusesTheCorpusManifestsStatsRefuses) {
  testing::TempDir dir;
  std::filesystem::copy(dir_path() / "corpus", dir / "corpus",
                        std::filesystem::copy_options::recursive);
  std::ofstream(dir / "corpus" / "corpus.json", std::ios::trunc)
      << R"({"format": "something-else", "splits": {}})";
  const auto stats = run_jl2p({"data", "stats", (dir / "corpus").string()});
  const auto train =
      run_jl2p({"-q", "train", "--data", (dir / "corpus").string(), "--config",
                (dir_path() / "tiny.yaml").string(), "--out", (dir / "m.jl2pmodel").string()});
  for (const auto* r : {&stats, &train}) {
    EXPECT_EQ(r->exit_code, 2) << r->err;
    EXPECT_TRUE(is_one_error_line(*r)) << r->err;
    EXPECT_NE(r->err.find("corpus.json: not a jl2p corpus manifest"), std::string::npos) << r->err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "m.jl2pmodel"));
}

// --keep-decoder is checked before any training: a missing file, a run that is not of the plan
// model, and --resume with it are each one error line, exit 2, and no model file.
TEST_F(ModelCli, AKeptDecoderThatCannotBeKeptIsOneErrorLine) {
  testing::TempDir dir;
  const std::string out = (dir / "m.jl2pmodel").string();
  const std::vector<std::string> train = {"-q",       "train",
                                          "--data",   (dir_path() / "corpus").string(),
                                          "--config", (dir_path() / "tiny.yaml").string(),
                                          "--out",    out};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = train;
    args.insert(args.end(), extra.begin(), extra.end());
    return run_jl2p(args);
  };
  const auto missing = with({"--keep-decoder", (dir / "none.jl2pmodel").string()});
  const auto not_plan = with({"--keep-decoder", model().string()});
  const auto resumed = with({"--keep-decoder", model().string(), "--resume"});
  for (const auto* r : {&missing, &not_plan, &resumed}) {
    EXPECT_EQ(r->exit_code, 2) << r->err;
    EXPECT_TRUE(is_one_error_line(*r)) << r->err;
  }
  EXPECT_NE(missing.err.find("none.jl2pmodel"), std::string::npos) << missing.err;
  EXPECT_NE(not_plan.err.find("only a plan run keeps a decoder"), std::string::npos)
      << not_plan.err;
  EXPECT_NE(resumed.err.find("--keep-decoder: cannot be combined with --resume"), std::string::npos)
      << resumed.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(ModelCli, AblationFlagsTrainTheirVariants) {
  for (const std::vector<std::string>& flags : std::vector<std::vector<std::string>>{
           {"--no-curriculum"}, {"--loss", "l2"}, {"--no-joint"}, {"--baseline", "lin"}}) {
    const std::filesystem::path out =
        dir() / ("ablation_" + flags.front().substr(2) + ".jl2pmodel");
    std::vector<std::string> args = {"-q",           "train",
                                     "--data",       (dir() / "corpus").string(),
                                     "--config",     (dir() / "tiny.yaml").string(),
                                     "--out",        out.string(),
                                     "--max-epochs", "2"};
    args.insert(args.end(), flags.begin(), flags.end());
    const auto result = run_jl2p(args);
    EXPECT_EQ(result.exit_code, 0) << flags.front() << ": " << result.err;
    EXPECT_TRUE(std::filesystem::exists(out)) << flags.front();
  }
  const auto both =
      run_jl2p({"-q", "train", "--data", (dir() / "corpus").string(), "--out",
                (dir() / "never.jl2pmodel").string(), "--no-joint", "--baseline", "lin"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(both)) << both.err;
  EXPECT_FALSE(std::filesystem::exists(dir() / "never.jl2pmodel"));
}

TEST_F(ModelCli, TrainWritesASequenceModelThatPlansItsOwnDuration) {
  std::ofstream(dir() / "sequence.yaml")
      << "hidden_size: 16\nembedding_dim: 8\nbatch_size: 16\nmax_epochs: 3\nthreads: 2\n"
      << "model: sequence\nwindow: 64\nstages: [8, 64]\nmax_stage_epochs: 1\n";
  const auto model_path = dir() / "sequence.jl2pmodel";
  const auto train = run_jl2p({"-q", "train", "--data", (dir() / "corpus").string(), "--config",
                               (dir() / "sequence.yaml").string(), "--out", model_path.string()});
  ASSERT_EQ(train.exit_code, 0) << train.err;
  EXPECT_EQ(model::TrainedModel::load(model_path).kind, model::ModelKind::kSequence);
  const auto own = run_jl2p({"generate", "a person walks forward", "--model", model_path.string(),
                             "--out", (dir() / "own.csv").string()});
  ASSERT_EQ(own.exit_code, 0) << own.err;
  EXPECT_NE(own.err.find("sentence 1: the command takes "), std::string::npos) << own.err;
  const auto set =
      run_jl2p({"-q", "generate", "a person walks forward", "--model", model_path.string(),
                "--seconds", "3", "--out", (dir() / "set.csv").string()});
  ASSERT_EQ(set.exit_code, 0) << set.err;
  EXPECT_EQ(read_motion_file(dir() / "set.csv").frame_count(), 38);  // ceil(3 * 12.5)
  for (const char* bad : {"0", "-1", "nan", "601"}) {
    const auto refused = run_jl2p({"generate", "a person walks", "--model", model_path.string(),
                                   "--seconds", bad, "--out", (dir() / "bad.csv").string()});
    EXPECT_EQ(refused.exit_code, 2) << bad;
    EXPECT_NE(refused.err.find("--seconds"), std::string::npos) << refused.err;
    EXPECT_FALSE(std::filesystem::exists(dir() / "bad.csv"));
  }
}

TEST_F(ModelCli, GenerateWritesOneMotionPerSentence) {
  const auto one =
      run_jl2p({"-q", "generate", "a person walks forward", "--model", model().string(),
                "--seconds", "4", "--out", (dir() / "walk.csv").string()});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const Motion walk = read_motion_file(dir() / "walk.csv");
  EXPECT_EQ(walk.frame_count(), 50);
  EXPECT_DOUBLE_EQ(walk.fps(), 12.5);

  const auto two =
      run_jl2p({"-q", "generate", "a person jumps", "a person waves", "--model", model().string(),
                "--seconds", "2", "--out", (dir() / "motion_{n}.bvh").string()});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(read_motion_file(dir() / "motion_1.bvh").frame_count(), 25);
  EXPECT_TRUE(std::filesystem::exists(dir() / "motion_2.bvh"));
  // What is written has rigid bones, so the BVH's rotations reproduce it (no warning that it
  // does only within some millimetres), and the CSV of the same sentence is the BVH's motion.
  const auto bvh = run_jl2p({"generate", "a person walks forward", "--model", model().string(),
                             "--seconds", "4", "--out", (dir() / "walk.bvh").string()});
  ASSERT_EQ(bvh.exit_code, 0) << bvh.err;
  EXPECT_EQ(bvh.err.find("reproduces the motion only within"), std::string::npos) << bvh.err;
  const Motion from_bvh = read_motion_file(dir() / "walk.bvh");
  ASSERT_EQ(from_bvh.frame_count(), walk.frame_count());
  double worst = 0.0;
  for (int f = 0; f < walk.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j)
      worst = std::max(worst, (from_bvh.joint(f, j) - walk.joint(f, j)).norm());
  }
  EXPECT_LT(worst, 0.01);  // mm: the BVH's decimal digits
}

TEST_F(ModelCli, GenerateFindsTheShippedModelFromAnyFolder) {
  // No --model, run from a folder without models/: the shipped model of the source tree.
  const auto r =
      testing::run_process({"/usr/bin/env", "-C", dir().path().string(), JL2P_CLI_PATH, "-q",
                            "generate", "a person waves with the right hand", "--out", "wave.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The shipped plan model makes the command as long as its plan (said on stderr).
  const int frames = read_motion_file(dir() / "wave.csv").frame_count();
  EXPECT_GT(frames, 25);
  EXPECT_LT(frames, 250);
  const auto timed = testing::run_process(
      {"/usr/bin/env", "-C", dir().path().string(), JL2P_CLI_PATH, "generate",
       "a person waves with the right hand", "--out", "wave4.csv", "--seconds", "4"});
  ASSERT_EQ(timed.exit_code, 0) << timed.err;
  EXPECT_EQ(read_motion_file(dir() / "wave4.csv").frame_count(), 50);
  EXPECT_NE(timed.err.find("understood: wave right hand"), std::string::npos) << timed.err;
  EXPECT_NE(timed.err.find(": planned over 4 s (the plan takes about "), std::string::npos)
      << timed.err;
}

// "Stand up" begins seated: the shipped plan model starts it from the seated pose it recorded
// and ends it standing; "sit down" the other way round.
TEST_F(ModelCli, StandingUpStartsSeatedAndSittingDownEndsSeated) {
  const auto root_heights = [&](const char* sentence, const char* file) {
    const auto r = run_jl2p({"generate", sentence, "--out", (dir() / file).string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const Motion motion = read_motion_file(dir() / file);
    return std::pair(motion.joint(0, kit::kRoot).y(),
                     motion.joint(motion.frame_count() - 1, kit::kRoot).y());
  };
  const auto [up_first, up_last] = root_heights("stand up", "up.csv");
  EXPECT_LT(up_first, 0.8 * up_last) << "the first frame is not seated";
  const auto [down_first, down_last] = root_heights("sit down", "down.csv");
  EXPECT_LT(down_last, 0.8 * down_first) << "the last frame is not seated";
}

TEST_F(ModelCli, BadGenerateInputIsOneErrorLineAndNoFile) {
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::string m = model().string();
  const std::string out = (dir() / "bad.csv").string();
  std::ofstream(dir() / "broken.jl2pmodel") << "JL2PMODL but not really a model";
  const std::vector<Case> cases = {
      {{"generate", "   ", "--model", m, "--out", out}, "sentence 1"},
      {{"generate", "a person walks", "--model", (dir() / "missing.jl2pmodel").string(), "--out",
        out},
       "missing.jl2pmodel"},
      {{"generate", "a person walks", "--model", (dir() / "broken.jl2pmodel").string(), "--out",
        out},
       "broken.jl2pmodel"},
      {{"generate", "a person walks", "--model", m, "--out", (dir() / "bad.txt").string()},
       "bad.txt"},
      {{"generate", "a", "b", "--model", m, "--out", out}, "{n}"},
      {{"generate", "a person walks", "--model", m, "--seconds", "-1", "--out", out}, "--seconds"},
  };
  for (const Case& c : cases) {
    const auto result = run_jl2p(c.args);
    EXPECT_EQ(result.exit_code, 2) << c.expected << ": " << result.err;
    EXPECT_TRUE(is_one_error_line(result)) << result.err;
    EXPECT_NE(result.err.find(c.expected), std::string::npos) << result.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(dir() / "bad.txt"));
}

TEST(ModelCliKit, TrainsOnATinyKitReleaseMadeFromTheRealMotion) {
  JL2P_REQUIRE_SHARED_DATA(data);
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "release");
  std::filesystem::create_directories(dir / "splits");
  const std::vector<std::string> ids = {"00001", "00002", "00003", "00004", "00005"};
  for (const std::string& id : ids) {
    std::filesystem::copy_file(data / "kit-ml/00001_mmm.xml", dir / "release" / (id + "_mmm.xml"));
    std::ofstream(dir / "release" / (id + "_annotations.json"))
        << R"(["A person is walking forwards."])";
    std::ofstream(dir / "release" / (id + "_meta.json")) << "{}";
  }
  std::ofstream(dir / "splits/train.txt") << "00001\n00002\n00003\n";
  std::ofstream(dir / "splits/val.txt") << "00004\n";
  std::ofstream(dir / "splits/test.txt") << "00005\n";
  std::ofstream(dir / "tiny.yaml") << kTinyConfig;
  const auto imported = run_jl2p({"-q", "data", "import-kit", (dir / "release").string(), "--out",
                                  (dir / "kit").string(), "--model",
                                  (data / "kit-ml/mmm_reference_model.xml").string(), "--splits",
                                  (dir / "splits").string()});
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  const auto trained =
      run_jl2p({"-q", "train", "--data", (dir / "kit").string(), "--config",
                (dir / "tiny.yaml").string(), "--out", (dir / "kit.jl2pmodel").string()});
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  const auto generated =
      run_jl2p({"-q", "generate", "a person is walking forwards", "--model",
                (dir / "kit.jl2pmodel").string(), "--out", (dir / "walk.json").string()});
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  EXPECT_EQ(read_motion_file(dir / "walk.json").frame_count(), 50);
}

}  // namespace
}  // namespace jl2p
