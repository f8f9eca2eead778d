// `jl2p eval` and `jl2p ablate` as a user runs them: tables on stdout, CSV files, the Table 1
// analog, and one-line errors for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

using testing::is_one_error_line;
using testing::run_jl2p;

// A tiny corpus and a model trained on it for one epoch (seconds, not a useful model: the
// tests check what eval reports, not how good the model is).
class EvalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir;
    const auto corpus = run_jl2p({"-q", "data", "synth", "--count", "40", "--seed", "4", "--out",
                                  (*dir_ / "corpus").string()});
    ASSERT_EQ(corpus.exit_code, 0) << corpus.err;
    std::ofstream(*dir_ / "tiny.yaml")
        << "hidden_size: 8\nembedding_dim: 4\nbatch_size: 8\nwindow: 4\nmax_epochs: 1\n"
           "max_train_samples: 16\nthreads: 1\n";
    const auto trained = run_jl2p({"-q", "train", "--data", (*dir_ / "corpus").string(), "--config",
                                   (*dir_ / "tiny.yaml").string(), "--out", model().string()});
    ASSERT_EQ(trained.exit_code, 0) << trained.err;
  }
  static void TearDownTestSuite() { delete dir_; }

  static std::filesystem::path model() { return *dir_ / "tiny.jl2pmodel"; }
  static std::string corpus() { return (*dir_ / "corpus").string(); }
  static testing::TempDir* dir_;
};
testing::TempDir* EvalCli::dir_ = nullptr;

// command_following_per_sample.tsv: one row per model and sample with a meaning, its passes
// adding up to command_following.csv's overall tally, a reason exactly on the failures.
void expect_per_sample_verdicts_match_the_tallies(const std::filesystem::path& dir) {
  const NumericTable tallies = read_numeric_csv(dir / "command_following.csv");
  std::istringstream tsv(read_file(dir / "command_following_per_sample.tsv"));
  std::string line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(tsv, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string field; std::getline(cells, field, '\t');) fields.push_back(field);
    if (line.back() == '\t') fields.emplace_back();  // an empty last field (no reason)
    rows.push_back(fields);
  }
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front(), (std::vector<std::string>{"model", "sample", "passed", "seconds",
                                                    "truth_seconds", "sentence", "reason"}));
  for (const auto& tally : tallies.rows) {
    const double model = tally[tallies.column_index("model")];
    if (model < 0) continue;  // the ground truth has no per-sample rows
    double passed = 0, total = 0;
    for (std::size_t r = 1; r < rows.size(); ++r) {
      ASSERT_EQ(rows[r].size(), 7u) << r;
      if (std::stod(rows[r][0]) != model) continue;
      ++total;
      passed += rows[r][2] == "1";
      EXPECT_GT(std::stod(rows[r][3]), 0) << "row " << r << ": the motion's duration";
      EXPECT_GT(std::stod(rows[r][4]), 0) << "row " << r << ": the ground truth's duration";
      EXPECT_FALSE(rows[r][5].empty()) << "row " << r << " has no sentence";
      EXPECT_EQ(rows[r][2] == "1", rows[r][6].empty())
          << "row " << r << ": a reason exactly when it failed";
    }
    EXPECT_EQ(total, tally[tallies.column_index("overall_total")]) << "model " << model;
    EXPECT_EQ(passed, tally[tallies.column_index("overall_passed")]) << "model " << model;
  }
}

TEST_F(EvalCli, PrintsTheTablesAndWritesEveryCsvFileOnce) {
  testing::TempDir out;
  const std::vector<std::string> args = {
      "-q",     "eval",   "--model", model().string(), "--model", model().string(),
      "--data", corpus(), "--split", "test",           "--out",   (out / "eval").string()};
  const auto result = run_jl2p(args);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("| Model | Mean | Mean w/o Root | Root | Torso | Head | LArm | RArm | "
                            "LHip | RHip | LFoot | RFoot |"),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("| 35 mm |"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("| ground truth |"), std::string::npos) << result.out;
  for (const char* file : {"ape.csv", "ape_per_joint.csv", "pck.csv", "ape_over_time.csv",
                           "per_sample_ape.csv", "t_test.csv", "command_following.csv",
                           "command_following_per_sample.tsv", "pck.png", "ape_over_time.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out / "eval" / file)) << file;
  }
  expect_per_sample_verdicts_match_the_tallies(out / "eval");
  EXPECT_EQ(read_file(out / "eval/pck.png").substr(1, 3), "PNG");
  const NumericTable ape = read_numeric_csv(out / "eval/ape.csv");
  ASSERT_EQ(ape.rows.size(), 2u);
  // The same model twice: the same numbers, and a t-test of identical samples (t = 0, p = 1).
  for (std::size_t c = 1; c < ape.columns.size(); ++c)
    EXPECT_EQ(ape.rows[0][c], ape.rows[1][c]) << ape.columns[c];
  const NumericTable t_test = read_numeric_csv(out / "eval/t_test.csv");
  ASSERT_EQ(t_test.rows.size(), 1u);
  EXPECT_EQ(t_test.rows[0][t_test.column_index("p_value")], 1);

  // Again: refused without --force, nothing changed; replaced with it.
  const std::string before = read_file(out / "eval/ape.csv");
  const auto again = run_jl2p(args);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(again)) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_TRUE(again.out.empty()) << again.out;
  EXPECT_EQ(read_file(out / "eval/ape.csv"), before);
  std::vector<std::string> forced = args;
  forced.push_back("--force");
  EXPECT_EQ(run_jl2p(forced).exit_code, 0);
}

TEST_F(EvalCli, LimitTheCompositionalSplitAndTheReferenceRow) {
  const auto result = run_jl2p({"-q", "eval", "--model", model().string(), "--data", corpus(),
                                "--split", "compositional", "--limit", "2", "--reference"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("split test_compositional, 2 samples"), std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("| first frame held |"), std::string::npos) << result.out;
}

// --robot: the motions shown on a robot, judged beside the model's own on the samples the robot
// can show (the fixed-base upper body cannot walk: fewer samples than the humanoid).
TEST_F(EvalCli, RobotRowsJudgeTheMotionsAsTheRobotShowsThem) {
  const auto humanoid = run_jl2p({"-q", "eval", "--model", model().string(), "--data", corpus(),
                                  "--limit", "6", "--robot", "humanoid_20dof"});
  ASSERT_EQ(humanoid.exit_code, 0) << humanoid.err;
  EXPECT_NE(humanoid.out.find("| tiny, the 6 samples humanoid_20dof can show |"), std::string::npos)
      << humanoid.out;
  EXPECT_NE(humanoid.out.find("| tiny on humanoid_20dof (n=6) |"), std::string::npos)
      << humanoid.out;
  EXPECT_NE(humanoid.out.find("humanoid_20dof follows "), std::string::npos) << humanoid.out;
  const auto upper = run_jl2p({"-q", "eval", "--model", model().string(), "--data", corpus(),
                               "--limit", "6", "--robot", "upper_body_11dof", "--fit", "none"});
  ASSERT_EQ(upper.exit_code, 0) << upper.err;
  EXPECT_NE(upper.out.find("samples upper_body_11dof can show |"), std::string::npos) << upper.out;
  EXPECT_EQ(upper.out.find("the 6 samples upper_body_11dof can show"), std::string::npos)
      << upper.out;
  const auto bad =
      run_jl2p({"eval", "--model", model().string(), "--data", corpus(), "--robot", "nao"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(bad)) << bad.err;
  EXPECT_NE(bad.err.find("--robot: unknown robot 'nao'"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.err.find("evaluating"), std::string::npos) << bad.err;
}

// --out names a folder: a file there is refused before anything is evaluated.
TEST_F(EvalCli, AnOutputThatIsAFileIsRefusedBeforeTheWork) {
  testing::TempDir dir;
  std::ofstream(dir / "taken") << "keep me\n";
  const auto result = run_jl2p(
      {"eval", "--model", model().string(), "--data", corpus(), "--out", (dir / "taken").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result)) << result.err;
  EXPECT_NE(result.err.find("taken: exists and is not a folder"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find("evaluating"), std::string::npos) << result.err;
  EXPECT_TRUE(result.out.empty());
  EXPECT_EQ(read_file(dir / "taken"), "keep me\n");
}

TEST_F(EvalCli, AMissingModelIsOneErrorLineNamingIt) {
  const auto result =
      run_jl2p({"eval", "--model", (*dir_ / "nope.jl2pmodel").string(), "--data", corpus()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result)) << result.err;
  EXPECT_NE(result.err.find("nope.jl2pmodel"), std::string::npos) << result.err;
  EXPECT_TRUE(result.out.empty());
}

TEST_F(EvalCli, ADamagedModelIsOneErrorLine) {
  testing::TempDir dir;
  std::ofstream(dir / "bad.jl2pmodel") << "JL2PMODL but not really a model";
  const auto result =
      run_jl2p({"eval", "--model", (dir / "bad.jl2pmodel").string(), "--data", corpus()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result)) << result.err;
  EXPECT_NE(result.err.find("bad.jl2pmodel"), std::string::npos) << result.err;
}

TEST_F(EvalCli, ABadSplitOrCorpusIsOneErrorLine) {
  const auto split =
      run_jl2p({"eval", "--model", model().string(), "--data", corpus(), "--split", "training"});
  EXPECT_EQ(split.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(split)) << split.err;
  EXPECT_NE(split.err.find("training"), std::string::npos) << split.err;
  const auto no_corpus =
      run_jl2p({"eval", "--model", model().string(), "--data", (*dir_ / "elsewhere").string()});
  EXPECT_EQ(no_corpus.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(no_corpus)) << no_corpus.err;
  EXPECT_NE(no_corpus.err.find("elsewhere: not a corpus folder (no corpus.json"), std::string::npos)
      << no_corpus.err;
  const auto no_model = run_jl2p({"eval", "--data", corpus()});
  EXPECT_EQ(no_model.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(no_model)) << no_model.err;
}

TEST_F(EvalCli, AblateTrainsFiveModelsAndWritesTheTable) {
  testing::TempDir out;
  const std::string dir = (out / "ablation").string();
  const auto result =
      run_jl2p({"-q", "ablate", "--data", corpus(), "--out", dir, "--config",
                (*dir_ / "tiny.yaml").string(), "--budget-seconds", "2", "--limit", "4"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"jl2p", "no_curriculum", "l2_loss", "no_joint", "lin"}) {
    EXPECT_TRUE(std::filesystem::exists(out / "ablation" / (std::string(name) + ".jl2pmodel")))
        << name;
  }
  const std::string table = read_file(out / "ablation/table.md");
  EXPECT_NE(table.find("jl2p ablate --data"), std::string::npos) << table;
  // The APE table: header, separator and one row per model, in this order.
  const std::size_t start = table.find("| Model | Mean |");
  ASSERT_NE(start, std::string::npos) << table;
  std::istringstream lines(table.substr(start));
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line) && line.rfind("|", 0) == 0) rows.push_back(line);
  ASSERT_EQ(rows.size(), 7u) << table;
  const char* names[] = {"| JL2P |", "| JL2P w/o Curriculum |", "| JL2P w/o L1 |",
                         "| JL2P w/o Joint Emb. |", "| Lin et al. |"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(rows[i + 2].rfind(names[i], 0), 0u) << rows[i + 2];
    EXPECT_EQ(std::count(rows[i + 2].begin(), rows[i + 2].end(), '|'), 13)
        << rows[i + 2];  // 12 cells
  }
  EXPECT_EQ(read_numeric_csv(out / "ablation/ape.csv").rows.size(), 5u);
  EXPECT_TRUE(std::filesystem::exists(out / "ablation/pck.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "ablation/ape_over_time.png"));

  // A second run into the same folder is refused before any training.
  const auto again =
      run_jl2p({"-q", "ablate", "--data", corpus(), "--out", dir, "--budget-seconds", "1"});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(again)) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
}

}  // namespace
}  // namespace jl2p
