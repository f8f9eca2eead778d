// The hand-written command lists (tests/data/commands) measure how well jl2p follows commands
// nobody's templates produced; they are worth that only while nothing learns from them. No
// source of the program, its training or its corpus may name them: only the benchmark scripts
// and the documentation do. And `jl2p eval-commands` reads them as written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "jl2p/testing/cli.hpp"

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

}  // namespace
}  // namespace jl2p
