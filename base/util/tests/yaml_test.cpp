#include "jl2p/util/yaml.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"

namespace jl2p {
namespace {

using testing::input_error_of;

constexpr const char* kRobot =
    "name: arm\n"
    "joints:\n"
    "  - name: shoulder\n"
    "    limits: {lower: -1.5, upper: 1.5, velocity: 2.0}\n"
    "  - name: elbow\n"
    "    limits:\n"
    "      lower: -2\n"
    "      upper: fast\n";

TEST(Yaml, ReadsValuesAlongKeyPaths) {
  const auto root = YamlNode::load_string(kRobot, "arm.yaml");
  EXPECT_EQ(root.get<std::string>("name"), "arm");
  const auto joints = root["joints"];
  ASSERT_EQ(joints.size(), 2u);
  EXPECT_DOUBLE_EQ(joints.at(0)["limits"].get<double>("velocity"), 2.0);
  EXPECT_EQ(joints.at(1)["limits"].key_path(), "joints[1].limits");
  EXPECT_DOUBLE_EQ(joints.at(1)["limits"].get_or<double>("velocity", 9.0), 9.0);
}

TEST(Yaml, WrongTypeNamesFileLineColumnAndKey) {
  const auto root = YamlNode::load_string(kRobot, "arm.yaml");
  const std::string message =
      input_error_of([&] { root["joints"].at(1)["limits"].get<double>("upper"); });
  EXPECT_EQ(message, "arm.yaml:8:14: joints[1].limits.upper: expected a number, got 'fast'");
}

TEST(Yaml, MissingKeyNamesTheParentAndTheKey) {
  const auto root = YamlNode::load_string(kRobot, "arm.yaml");
  const std::string message =
      input_error_of([&] { root["joints"].at(0)["limits"].get<double>("acceleration"); });
  EXPECT_EQ(message, "arm.yaml:4:13: joints[0].limits: missing required key 'acceleration'");
}

TEST(Yaml, UnknownKeyIsReportedWithTheAllowedOnes) {
  const auto root = YamlNode::load_string("name: a\nveloctiy: 3\n", "r.yaml");
  const std::string message = input_error_of([&] { root.expect_keys({"name", "velocity"}); });
  EXPECT_EQ(message,
            "r.yaml:2:1: veloctiy: unknown key 'veloctiy' (expected one of: name, velocity)");
}

// A repeated key is an error at its second occurrence, in any map of the document (yaml-cpp
// keeps both and answers with the first, so the second would be dropped without a word).
TEST(Yaml, ARepeatedKeyIsAnErrorWhereItRepeats) {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      YamlNode::load_string(text, "hw.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of("rate_hz: 100\nbackend: sim\nrate_hz: 200\n"),
            "hw.yaml:3:1: rate_hz: key 'rate_hz' appears twice (first at line 1)");
  EXPECT_EQ(error_of("executor: {rate_hz: 100, rate_hz: 200}\n"),
            "hw.yaml:1:26: executor.rate_hz: key 'rate_hz' appears twice (first at line 1)");
  EXPECT_EQ(error_of("joints:\n  - {name: a}\n  - name: b\n    limits: {lower: 0, lower: 1}\n"),
            "hw.yaml:4:24: joints[1].limits.lower: key 'lower' appears twice (first at line 4)");
  EXPECT_EQ(error_of("a: {x: 1}\nb: {x: 2}\n"), "");  // the same key in two maps is fine

  // A key that is not a plain value (found by fuzz_yaml: yaml-cpp threw its own exception).
  EXPECT_EQ(error_of("? [a, b]\n: 1\n"),
            "hw.yaml:1:3: a key must be a plain word, not a list, a map or nothing");
  EXPECT_EQ(error_of("joints:\n  ? \n  : 1\n"),
            "hw.yaml:3:3: joints: a key must be a plain word, not a list, a map or nothing");
}

// A NUL byte (yaml-cpp would read on past it) makes a file not text: refused with its line.
TEST(Yaml, ANulByteIsRefusedWithItsLine) {
  const std::string text = std::string("a: 1\nname: ab") + '\0' + "c\n";
  EXPECT_EQ(input_error_of([&] { (void)YamlNode::load_string(text, "n.yaml"); }),
            "n.yaml:2: a NUL byte: not a text file");
}

TEST(Yaml, NanAndInfinityAreRejected) {
  const auto root = YamlNode::load_string("a: .nan\nb: -.inf\n", "n.yaml");
  EXPECT_NE(input_error_of([&] {
              root.get<double>("a");
            }).find("n.yaml:1:4: a: expected a finite number"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { root.get<double>("b"); }).find("n.yaml:2:4: b:"),
            std::string::npos);
}

TEST(Yaml, IntegersAndBooleansAreChecked) {
  const auto root = YamlNode::load_string("id: 1.5\nok: maybe\nn: 7\nlist: [1, 2, x]\n", "t.yaml");
  EXPECT_EQ(root.get<int>("n"), 7);
  EXPECT_EQ(input_error_of([&] { root.get<int>("id"); }),
            "t.yaml:1:5: id: expected an integer, got '1.5'");
  EXPECT_EQ(input_error_of([&] { root.get<bool>("ok"); }),
            "t.yaml:2:5: ok: expected true or false, got 'maybe'");
  EXPECT_EQ(input_error_of([&] { root.get<std::vector<int>>("list"); }),
            "t.yaml:4:14: list[2]: expected an integer, got 'x'");
}

TEST(Yaml, SyntaxErrorNamesLineAndColumn) {
  const std::string message = input_error_of(
      [] { YamlNode::load_string("joints:\n  - name: a\n   bad: [1, 2\n", "broken.yaml"); });
  EXPECT_EQ(message.rfind("broken.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("invalid YAML"), std::string::npos) << message;
}

TEST(Yaml, MissingFileIsNamed) {
  const std::string message =
      input_error_of([] { YamlNode::load_file("/nonexistent/robot.yaml"); });
  EXPECT_EQ(message, "/nonexistent/robot.yaml: no such file");
}

TEST(Yaml, LoadsFromAFile) {
  testing::TempDir dir;
  std::ofstream(dir / "hw.yaml") << "backend: sim\nrate_hz: 200\n";
  const auto root = YamlNode::load_file(dir / "hw.yaml");
  EXPECT_EQ(root.get<std::string>("backend"), "sim");
  EXPECT_EQ(root.get<int>("rate_hz"), 200);
  EXPECT_EQ(input_error_of([&] {
              root.get<std::string>("port");
            }).find((dir / "hw.yaml").string() + ":1:1"),
            0u);
}

// A few hundred bytes of nested aliases stand for 10^10 values: refused at once, naming the file,
// while ordinary anchors and aliases still work.
TEST(Yaml, NestedAliasesAreRefusedAtOnceAndPlainAliasesStillWork) {
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char level = 'b'; level <= 'k'; ++level) {
    const char prev = static_cast<char>(level - 1);
    bomb += std::string(1, level) + ": &" + level + " [";
    for (int i = 0; i < 10; ++i) bomb += std::string(i ? ", *" : "*") + prev;
    bomb += "]\n";
  }
  ASSERT_LT(bomb.size(), 1000u);
  const std::string error = input_error_of([&] { YamlNode::load_string(bomb, "hw.yaml"); });
  EXPECT_NE(error.find("hw.yaml: holds more than 1000000 values once its aliases"),
            std::string::npos)
      << error;
  const YamlNode shared =
      YamlNode::load_string("limits: &l {velocity: 2.0}\na: *l\nb: *l\n", "robot.yaml");
  EXPECT_EQ(shared["b"].get<double>("velocity"), 2.0);
}

}  // namespace
}  // namespace jl2p
