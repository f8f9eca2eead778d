// The `jl2p` program as a user runs it: exit codes and the one-line error messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "jl2p/testing/cli.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

using testing::is_one_error_line;
using testing::run_jl2p;

TEST(Cli, HelpListsTheCommandsAndExitsZero) {
  const auto result = run_jl2p({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("version"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("--log-level"), std::string::npos) << result.out;
  EXPECT_TRUE(result.err.empty()) << result.err;
}

TEST(Cli, EveryCommandHasHelp) {
  for (const std::string command : {"version", "data", "train", "generate", "retarget", "hw", "run",
                                    "eval", "ablate", "plot", "render", "robot"}) {
    const auto result = run_jl2p({command, "--help"});
    EXPECT_EQ(result.exit_code, 0) << command;
    EXPECT_NE(result.out.find("Usage"), std::string::npos) << command << ": " << result.out;
  }
}

TEST(Cli, VersionCommandAndFlag) {
  const auto command = run_jl2p({"version"});
  EXPECT_EQ(command.exit_code, 0);
  EXPECT_EQ(command.out.rfind("jl2p ", 0), 0u) << command.out;
  EXPECT_NE(command.out.find("gpio backend:"), std::string::npos) << command.out;
  // Run from its build folder, this jl2p takes its defaults from the source tree.
  EXPECT_NE(command.out.find("shipped files: " + std::string(JL2P_SOURCE_DIR) +
                             " (source tree; the program runs from its build folder "),
            std::string::npos)
      << command.out;
  const auto flag = run_jl2p({"--version"});
  EXPECT_EQ(flag.exit_code, 0);
  EXPECT_EQ(flag.out.rfind("jl2p ", 0), 0u) << flag.out;
}

TEST(Cli, RobotUrdfExportsAShippedRobotAndListsThem) {
  const auto urdf = run_jl2p({"robot", "urdf", "wheeled_arm"});
  ASSERT_EQ(urdf.exit_code, 0) << urdf.err;
  EXPECT_NE(urdf.out.find("<robot name=\"wheeled_arm\">"), std::string::npos) << urdf.out;
  // A mapping file stands for its robot.
  const auto mapped = run_jl2p(
      {"robot", "urdf", std::string(JL2P_SOURCE_DIR) + "/config/robots/so100_arm_mapping.yaml"});
  ASSERT_EQ(mapped.exit_code, 0) << mapped.err;
  EXPECT_NE(mapped.out.find("<robot name=\"so100_arm\">"), std::string::npos);
  const auto list = run_jl2p({"robot", "list"});
  EXPECT_EQ(list.out, "humanoid_20dof\nso100_arm\nupper_body_11dof\nwheeled_arm\n");
  const auto unknown = run_jl2p({"robot", "urdf", "r2d2"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(testing::is_one_error_line(unknown));
  EXPECT_NE(unknown.err.find("unknown robot 'r2d2' (known: humanoid_20dof, so100_arm"),
            std::string::npos)
      << unknown.err;
}

TEST(Cli, NoCommandIsBadUsage) {
  const auto result = run_jl2p({});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
}

TEST(Cli, UnknownCommandIsNamedAndExitsTwo) {
  const auto result = run_jl2p({"fly"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
  EXPECT_NE(result.err.find("unknown command 'fly'"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("jl2p --help"), std::string::npos) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out;
}

TEST(Cli, UnknownGlobalFlagIsNamedAndExitsTwo) {
  const auto result = run_jl2p({"--frobnicate"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
  EXPECT_NE(result.err.find("unknown option '--frobnicate'"), std::string::npos) << result.err;
}

TEST(Cli, UnknownFlagOfACommandPointsAtThatCommandsHelp) {
  const auto result = run_jl2p({"version", "--frobnicate"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
  EXPECT_NE(result.err.find("--frobnicate"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("jl2p version --help"), std::string::npos) << result.err;
}

TEST(Cli, BadLogLevelIsBadUsage) {
  const auto result = run_jl2p({"--log-level", "loud", "version"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(is_one_error_line(result.err));
  EXPECT_NE(result.err.find("loud"), std::string::npos) << result.err;
}

TEST(Cli, GlobalOptionsMayFollowTheCommand) {
  const auto result = run_jl2p({"version", "--log-level", "debug"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
}

// Numbers a user can mistype are refused where they are parsed, naming the option and its range,
// before any file is read: the options checked here used to take -1, NaN or 2^64 silently.
TEST(Cli, OutOfRangeSeedsLimitsAndBudgetsAreOneErrorNamingTheOption) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"eval", "--model", "m.jl2pmodel", "--data", "d", "--limit", "-1"},
       "--limit: must be a whole number in [0, 10000000], got -1"},
      {{"train", "--config", "c.yaml", "--data", "d", "--out", "o.jl2pmodel", "--seed", "-1"},
       "--seed: must be a whole number in [0, 9223372036854775807], got -1"},
      {{"train", "--config", "c.yaml", "--data", "d", "--out", "o.jl2pmodel", "--budget-seconds",
        "nan"},
       "--budget-seconds: must be a number in [0, 2592000] s, got nan"},
      {{"data", "synth", "--count", "5", "--seed", "18446744073709551616", "--out", "x"},
       "--seed: must be a whole number in [0, 9223372036854775807], got 18446744073709551616"},
      {{"ablate", "--data", "d", "--out", "o", "--limit", "1e3"},
       "--limit: must be a whole number in [0, 10000000], got 1e3"},
  };
  for (const auto& [args, message] : cases) {
    const auto result = run_jl2p(args);
    EXPECT_EQ(result.exit_code, 2) << args.front();
    EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
  }
}

// Values no file or option can mean, each refused with exit 2 and one line naming the file (and
// line) or the option, and nothing written: the kinds an adversarial pass found accepted.
TEST(Cli, ImpossibleValuesInFilesAndPathsAreOneErrorNamingTheCulprit) {
  testing::TempDir dir;
  const auto path = [&](const std::string& name) { return (dir / name).string(); };
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
  };
  const std::string source = JL2P_SOURCE_DIR;
  std::string bvh = read_file(source + "/fuzz/corpus/bvh/walk3.bvh");
  bvh.replace(bvh.find("Frame Time: 0.08"), 16, "Frame Time: 1e-30");
  write("fast.bvh", bvh);
  std::string mapping = read_file(source + "/config/robots/upper_body_11dof_mapping.yaml");
  mapping.replace(mapping.find("robot: upper_body_11dof.yaml"), 28,
                  "robot: " + source + "/config/robots/upper_body_11dof.yaml");
  write("unreachable.yaml", mapping + "unreachable: {position_mm: -30}\n");
  std::string far = mapping;
  far.replace(far.find("anchor: {robot: l_shoulder, human: LS}}"), 39,
              "anchor: {robot: l_shoulder, human: LS}, offset: [1e300, 0, 0]}");
  write("far.yaml", far);
  write("wave.csv",
        "# jl2p joint trajectory, format 1\n# units: time s; revolute joints grad\n"
        "time_s,r_elbow\n0,0\n1,0.5\n");
  write("huge.json", R"({"format": "jl2p joint trajectory", "version": 1, "units": {"time": "s",
      "revolute": "rad", "prismatic": "m"}, "joints": [{"name": "r_elbow", "type": "revolute"}],
      "times_s": [0, 1e400], "positions": [[0], [0.5]]})");
  write("slide.json", R"({"format": "jl2p joint trajectory", "version": 1, "units": {"time": "s",
      "revolute": "rad", "prismatic": "m"}, "joints": [{"name": "r_elbow", "type": "prismatic"}],
      "times_s": [0, 1], "positions": [[0], [0.05]]})");
  std::filesystem::create_directory(dir / "twice");
  write("twice/corpus.json", R"({"format": "jl2p-corpus", "version": 1, "fps": 12.5,
      "splits": {"train": {"file": "train.jl2pds"}, "val": {"file": "train.jl2pds"}}})");
  std::filesystem::create_directory(dir / "still");
  write("still/corpus.json", R"({"format": "jl2p-corpus", "version": 1, "fps": 0,
      "splits": {"train": {"file": "train.jl2pds"}}})");
  const std::string long_name(5000, 'a');

  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"retarget", path("fast.bvh"), "--robot", "humanoid_20dof", "--out", path("o.csv")},
       "fast.bvh:130: Frame Time must be 0.0005 to 1 s (1 to 2000 frames per second)"},
      {{"retarget", path("fast.bvh"), "--robot", path("unreachable.yaml"), "--out", path("o.csv")},
       "unreachable.position_mm: must be 1 to 10000 mm, got -30"},
      {{"retarget", path("fast.bvh"), "--robot", path("far.yaml"), "--out", path("o.csv")},
       "targets[0].position.offset[0]: must be -10 to 10 m, got 1e300"},
      {{"run", "--trajectory", path("wave.csv"), "--robot", "upper_body_11dof", "--dry-run"},
       "wave.csv: unknown unit 'grad'"},
      {{"run", "--trajectory", path("huge.json"), "--robot", "upper_body_11dof", "--dry-run"},
       "huge.json: invalid JSON: number overflow parsing '1e400'"},
      {{"run", "--trajectory", path("slide.json"), "--robot", "upper_body_11dof", "--dry-run"},
       "slide.json: joint 'r_elbow' is prismatic in the file but revolute on robot "
       "'upper_body_11dof'"},
      {{"eval", "--model", source + "/models/plan_procedural.jl2pmodel", "--data", path("twice")},
       "corpus.json: splits.val.file: is the file of split 'train' too (train.jl2pds)"},
      {{"eval", "--model", source + "/models/plan_procedural.jl2pmodel", "--data", path("still")},
       "corpus.json: fps: must be 1 to 1000 frames per second, got 0"},
      {{"retarget", path("fast.bvh"), "--robot", long_name, "--out", path("o.csv")},
       "--robot: config/robots/aaaa"},
      {{"generate", "a person waves", "--out", path(long_name + ".csv")},
       "--out: " + dir.path().string()},
  };
  for (const auto& [args, message] : cases) {
    const auto result = run_jl2p(args);
    EXPECT_EQ(result.exit_code, 2) << args.front() << " " << args[1] << ": " << result.err;
    EXPECT_TRUE(is_one_error_line(result)) << result.err;
    EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
    EXPECT_LT(result.err.size(), 400u) << "a message quotes a long path cut short";
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "o.csv"));
}

}  // namespace
}  // namespace jl2p
