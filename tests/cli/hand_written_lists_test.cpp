// The hand-written command lists (tests/data/commands) measure how well jl2p follows commands
// nobody's templates produced; they are worth that only while nothing learns from them. No
// source of the program, its training or its corpus may name them: only the benchmark scripts
// and the documentation do. And `jl2p eval-commands` reads them as written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/temp_dir.hpp"

namespace jl2p {
namespace {

const std::filesystem::path kSource = JL2P_SOURCE_DIR;

TEST(HandWrittenLists, NoProgramTrainingOrCorpusSourceNamesThem) {
  std::string offenders;
  for (const char* folder : {"base", "jl2p_core", "trajectory", "retarget", "hw", "viz", "run",
                             "nodes", "config", "launch", "scripts", "cmake"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kSource / folder)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      for (const char* list : {"operator_commands", "out_of_scope_commands", "arm_head_commands"}) {
        if (text.str().find(list) != std::string::npos)
          offenders += entry.path().string() + " names " + list + "\n";
      }
    }
  }
  EXPECT_EQ(offenders, "");
}

TEST(HandWrittenLists, EvalCommandsReadsThemAndABadListIsOneErrorLine) {
  const auto dir = kSource / "tests/data/commands";
  const testing::ProcessResult help = testing::run_jl2p({"eval-commands", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  const testing::ProcessResult bad = testing::run_jl2p(
      {"eval-commands", "--model", (kSource / "models/jl2p_procedural.jl2pmodel").string(),
       "--commands", (dir / "README.md").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("README.md:3: expected SENTENCE<TAB>MEANING"), std::string::npos)
      << bad.err;
}

// A list of sentences of a kind: each sentence's action understood and shown, per kind; bad
// lists and missing lists are one error line.
TEST(HandWrittenLists, EvalCommandsShowsTheActionOfSentencesOfAKind) {
  const testing::TempDir dir;
  const auto kinds = dir.path() / "kinds.tsv";
  std::ofstream(kinds) << "kind\tid\tsentence\n# a comment\n"
                          "wave\t00001\tA person waves with the right hand.\n";
  const std::string model = (kSource / "models/plan_procedural.jl2pmodel").string();
  const testing::ProcessResult shown =
      testing::run_jl2p({"eval-commands", "--model", model, "--kinds", kinds.string()});
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("| plan_procedural | wave | 1 | 100.0% | 100.0% (1/1) |"),
            std::string::npos)
      << shown.out;
  const auto unknown = dir.path() / "unknown.tsv";
  std::ofstream(unknown) << "shake_head\t00002\tsomeone shakes his head\n";
  const testing::ProcessResult no_action =
      testing::run_jl2p({"eval-commands", "--model", model, "--kinds", unknown.string()});
  EXPECT_EQ(no_action.exit_code, 2);
  EXPECT_NE(no_action.err.find("unknown.tsv:1: unknown kind 'shake_head': not an action"),
            std::string::npos)
      << no_action.err;
  const auto bad = dir.path() / "bad.tsv";
  std::ofstream(bad) << "wave\tA person waves.\n";
  const testing::ProcessResult refused =
      testing::run_jl2p({"eval-commands", "--model", model, "--kinds", bad.string()});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("bad.tsv:1: expected KIND<TAB>ID<TAB>SENTENCE"), std::string::npos)
      << refused.err;
  const testing::ProcessResult neither = testing::run_jl2p({"eval-commands", "--model", model});
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_NE(neither.err.find("give --commands, --kinds or both"), std::string::npos) << neither.err;
  const testing::ProcessResult lone_refuse = testing::run_jl2p(
      {"eval-commands", "--model", model, "--kinds", kinds.string(), "--refuse", kinds.string()});
  EXPECT_EQ(lone_refuse.exit_code, 2);
  EXPECT_NE(lone_refuse.err.find("--refuse: needs --commands"), std::string::npos)
      << lone_refuse.err;
}

}  // namespace
}  // namespace jl2p
