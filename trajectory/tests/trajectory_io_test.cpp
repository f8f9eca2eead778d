#include "jl2p/trajectory/trajectory_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "jl2p/testing/input_error.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Three joints (two revolute, one prismatic), four steps, awkward values that must survive.
JointTrajectory sample_trajectory() {
  JointTrajectory t;
  t.joint_names = {"torso_yaw", "lift", "elbow"};
  t.joint_kinds = {JointKind::kRevolute, JointKind::kPrismatic, JointKind::kRevolute};
  t.times_s = {0.0, 0.01, 0.02, 0.1 / 3.0};
  t.positions.resize(4, 3);
  t.positions << 0.0, 0.1, -1.0 / 3.0,   //
      0.125, 0.2, std::numbers::pi / 7,  //
      -2.5e-7, 0.35, 1.5,                //
      1.0, 0.4, -1.5;
  t.velocities = t.positions * 3.0 + Eigen::MatrixXd::Constant(4, 3, 0.5);
  t.accelerations = t.positions * -7.0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  t.limits = {{-1.5, 1.5, 2.0, 8.0}, {0.0, 0.5, 0.25, 1.0}, {-2.0, 2.0, kInf, kInf}};
  return t;
}

std::string csv_text(const JointTrajectory& t, const TrajectoryFileOptions& options) {
  std::ostringstream out;
  write_trajectory_csv(out, t, options);
  return out.str();
}

std::string json_text(const JointTrajectory& t, const TrajectoryFileOptions& options) {
  std::ostringstream out;
  write_trajectory_json(out, t, options);
  return out.str();
}

void expect_same(const JointTrajectory& a, const JointTrajectory& b, double tolerance,
                 bool derivatives, bool limits) {
  EXPECT_EQ(a.joint_names, b.joint_names);
  ASSERT_EQ(a.times_s.size(), b.times_s.size());
  for (std::size_t k = 0; k < a.times_s.size(); ++k) EXPECT_EQ(a.times_s[k], b.times_s[k]);
  EXPECT_LE((a.positions - b.positions).cwiseAbs().maxCoeff(), tolerance);
  EXPECT_EQ(a.joint_kinds, b.joint_kinds);
  if (derivatives) {
    ASSERT_EQ(b.velocities.rows(), a.velocities.rows());
    ASSERT_EQ(b.accelerations.rows(), a.accelerations.rows());
    EXPECT_LE((a.velocities - b.velocities).cwiseAbs().maxCoeff(), tolerance);
    EXPECT_LE((a.accelerations - b.accelerations).cwiseAbs().maxCoeff(), tolerance);
  }
  if (limits) {
    ASSERT_EQ(a.limits.size(), b.limits.size());
    for (std::size_t j = 0; j < a.limits.size(); ++j) {
      for (auto member : {&JointLimits::lower, &JointLimits::upper, &JointLimits::velocity,
                          &JointLimits::acceleration}) {
        const double x = a.limits[j].*member;
        const double y = b.limits[j].*member;
        if (std::isinf(x)) {
          EXPECT_EQ(x, y);
        } else {
          EXPECT_NEAR(x, y, tolerance);
        }
      }
    }
  }
}

TEST(TrajectoryCsv, WritesTheDocumentedLayout) {
  JointTrajectory t = sample_trajectory();
  const std::string text = csv_text(t, {AngleUnit::kRadians, true, false});
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "# jl2p joint trajectory, format 1");
  std::getline(lines, line);
  // The units of the columns the file has: positions and velocities here.
  EXPECT_EQ(line, "# units: time s; revolute joints rad, rad/s; prismatic joints m, m/s");
  std::getline(lines, line);
  EXPECT_EQ(line, "# prismatic joints: lift");
  std::getline(lines, line);
  EXPECT_EQ(line, "time_s,torso_yaw,lift,elbow,torso_yaw_velocity,lift_velocity,elbow_velocity");
  std::getline(lines, line);
  EXPECT_EQ(line, "0,0,0.1,-0.3333333333333333,0.5,0.8,-0.5");
}

TEST(TrajectoryCsv, RadiansRoundTripExactly) {
  const JointTrajectory t = sample_trajectory();
  const auto back = parse_trajectory_csv(csv_text(t, {AngleUnit::kRadians, true, true}), "t.csv");
  expect_same(t, back, 0.0, true, false);
  EXPECT_TRUE(back.limits.empty());  // CSV carries no limits
}

TEST(TrajectoryCsv, DegreesConvertRevoluteJointsOnlyAndReadBackAsRadians) {
  const JointTrajectory t = sample_trajectory();
  const std::string text = csv_text(t, {AngleUnit::kDegrees, true, false});
  EXPECT_THAT(text, HasSubstr("revolute joints deg, deg/s; prismatic joints m, m/s"));
  // Step 1 in the file: torso_yaw 0.125 rad in degrees, lift 0.2 m unchanged.
  const NumericTable table = parse_numeric_csv(text, "t.csv");
  EXPECT_DOUBLE_EQ(table.rows[1][1], 0.125 * 180.0 / std::numbers::pi);
  EXPECT_EQ(table.rows[1][2], 0.2);
  EXPECT_DOUBLE_EQ(table.rows[1][4], (0.125 * 3.0 + 0.5) * 180.0 / std::numbers::pi);
  const auto back = parse_trajectory_csv(text, "t.csv");
  expect_same(t, back, 1e-12, false, false);
  EXPECT_LE((t.velocities - back.velocities).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(back.accelerations.size(), 0);
}

TEST(TrajectoryCsv, PositionsOnlyWithoutCommentsAreRadiansAndRevolute) {
  const auto t = parse_trajectory_csv("time_s,a,b\n0,1,2\n0.5,3,4\n", "plain.csv");
  EXPECT_EQ(t.joint_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(t.joint_kinds.empty());
  EXPECT_EQ(t.velocities.size(), 0);
  EXPECT_EQ(t.positions(1, 1), 4.0);
  // Columns that are not derivatives of the ones before are joints too.
  const auto u = parse_trajectory_csv("time_s,a,b_velocity\n0,1,2\n", "odd.csv");
  EXPECT_EQ(u.joint_names, (std::vector<std::string>{"a", "b_velocity"}));
}

std::string csv_error(const std::string& text) {
  return testing::input_error_of([&] { parse_trajectory_csv(text, "bad.csv"); });
}

TEST(TrajectoryCsv, BadFilesGiveOneClearError) {
  EXPECT_EQ(csv_error("t,a\n0,1\n"), "bad.csv: the first column must be 'time_s', got 't'");
  EXPECT_EQ(csv_error("time_s\n0\n"), "bad.csv: no joint columns after 'time_s'");
  EXPECT_EQ(csv_error("time_s,a\n0,x\n"), "bad.csv:2:3: column 'a': 'x' is not a finite number");
  EXPECT_EQ(csv_error("time_s,a\n0.1,1\n"), "bad.csv: time must start at 0 s");
  EXPECT_EQ(csv_error("time_s,a\n0,1\n0,2\n"), "bad.csv: time at step 1 is not after step 0");
  EXPECT_EQ(csv_error("time_s,a\n"), "bad.csv: trajectory has no time steps");
  EXPECT_EQ(csv_error("# jl2p joint trajectory, format 2\ntime_s,a\n0,1\n"),
            "bad.csv: trajectory format '2' is not supported (this jl2p reads format 1)");
  EXPECT_EQ(csv_error("# prismatic joints: z\ntime_s,a\n0,1\n"),
            "bad.csv: prismatic joint 'z' named in the comments has no position column");
  EXPECT_EQ(csv_error("# units: deg, rad\ntime_s,a\n0,1\n"),
            "bad.csv: the units comment names both degrees and radians: '# units: deg, rad'");
  // A unit jl2p does not know is refused, not read as radians.
  EXPECT_EQ(csv_error("# units: time s; revolute joints grad\ntime_s,a\n0,1\n"),
            "bad.csv: unknown unit 'grad' in '# units: time s; revolute joints grad' (revolute "
            "joints are in rad or deg, prismatic in m, time in s)");
}

TEST(TrajectoryJson, RoundTripsPositionsDerivativesKindsAndLimits) {
  const JointTrajectory t = sample_trajectory();
  const auto back =
      parse_trajectory_json(json_text(t, {AngleUnit::kRadians, true, true}), "t.json");
  expect_same(t, back, 0.0, true, true);
  const auto deg = parse_trajectory_json(json_text(t, {AngleUnit::kDegrees, true, true}), "t.json");
  expect_same(t, deg, 1e-12, true, true);
}

TEST(TrajectoryJson, StatesUnitsAndWritesInfiniteLimitsAsNull) {
  const std::string text = json_text(sample_trajectory(), {AngleUnit::kDegrees, false, false});
  const auto doc = nlohmann::json::parse(text);
  EXPECT_EQ(doc["units"]["revolute"], "deg");
  EXPECT_EQ(doc["units"]["prismatic"], "m");
  EXPECT_EQ(doc["joints"][1]["type"], "prismatic");
  EXPECT_TRUE(doc["joints"][2]["limits"]["velocity"].is_null());
  EXPECT_DOUBLE_EQ(doc["joints"][0]["limits"]["upper"].get<double>(),
                   1.5 * 180.0 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(doc["joints"][1]["limits"]["upper"].get<double>(), 0.5);
  EXPECT_FALSE(doc.contains("velocities"));
}

std::string json_error(const std::string& text) {
  return testing::input_error_of([&] { parse_trajectory_json(text, "bad.json"); });
}

TEST(TrajectoryJson, BadFilesNameTheField) {
  const std::string head =
      R"({"format": "jl2p joint trajectory", "version": 1, "units": {"time": "s", "revolute": "rad", "prismatic": "m"}, )";
  EXPECT_EQ(
      json_error(
          head +
          R"("joints": [{"name": "a", "type": "revolute"}], "times_s": [0], "positions": [[1]]})"),
      "");
  EXPECT_THAT(json_error("{"),
              HasSubstr("bad.json: invalid JSON: parse error at line 1, column 2"));
  EXPECT_EQ(
      json_error(
          head +
          R"("joints": [{"name": "a", "type": "hinge"}], "times_s": [0], "positions": [[1]]})"),
      "bad.json: joints[0].type: expected \"revolute\" or \"prismatic\", got \"hinge\"");
  EXPECT_EQ(
      json_error(
          head +
          R"("joints": [{"name": "a", "type": "revolute"}], "times_s": [0], "positions": [["x"]]})"),
      "bad.json: positions[0][0]: expected a number");
  EXPECT_EQ(
      json_error(
          head +
          R"("joints": [{"name": "a", "type": "revolute"}], "times_s": [0, 1], "positions": [[1]]})"),
      "bad.json: positions: has 1 rows, expected one per time (2)");
  EXPECT_EQ(
      json_error(
          head +
          R"("joints": [{"name": "a", "type": "revolute"}], "times_s": [0], "positions": [[1, 2]]})"),
      "bad.json: positions[0]: has 2 values, expected one per joint (1)");
  EXPECT_EQ(
      json_error(
          head +
          R"("joints": [{"name": "a", "type": "revolute", "limits": {"lower": 1, "upper": 0, "velocity": 1, "acceleration": 1}}], "times_s": [0], "positions": [[1]]})"),
      "bad.json: joint 'a': lower limit 1 is above upper limit 0");
  EXPECT_EQ(json_error(head + R"("joints": [], "times_s": [0], "positions": [[]]})"),
            "bad.json: trajectory has no joints");
  EXPECT_EQ(json_error(R"({"format": "jl2p joint trajectory", "version": 7})"),
            "bad.json: version: version 7 is not supported (this jl2p reads version 1)");
  EXPECT_EQ(
      json_error(
          R"({"format": "jl2p joint trajectory", "version": 1, "units": {"time": "s", "revolute": "grad", "prismatic": "m"}})"),
      "bad.json: units.revolute: expected \"rad\" or \"deg\", got \"grad\"");
  EXPECT_EQ(json_error("[1]"), "bad.json: (document): expected a JSON object");
}

TEST(TrajectoryFile, WritesAtomicallyByExtensionAndReadsBack) {
  testing::TempDir dir;
  const JointTrajectory t = sample_trajectory();
  write_trajectory_file(dir / "t.csv", t, {AngleUnit::kDegrees, true, false});
  write_trajectory_file(dir / "t.JSON", t, {AngleUnit::kRadians, true, true});
  expect_same(t, read_trajectory_file(dir / "t.csv"), 1e-12, false, false);
  expect_same(t, read_trajectory_file(dir / "t.JSON"), 0.0, true, true);
  // Existing files are kept unless replacement is asked for.
  const std::string before = read_file(dir / "t.csv");
  EXPECT_THROW(write_trajectory_file(dir / "t.csv", t), InputError);
  EXPECT_EQ(read_file(dir / "t.csv"), before);
  write_trajectory_file(dir / "t.csv", t, {}, Overwrite::kReplace);
  EXPECT_NE(read_file(dir / "t.csv"), before);
}

TEST(TrajectoryFile, ByDefaultCarriesPositionsVelocitiesAndAccelerations) {
  const JointTrajectory t = sample_trajectory();
  const std::string csv = csv_text(t, {});
  EXPECT_THAT(csv, HasSubstr("time_s,torso_yaw,lift,elbow,torso_yaw_velocity,lift_velocity,"
                             "elbow_velocity,torso_yaw_acceleration,lift_acceleration,"
                             "elbow_acceleration\n"));
  expect_same(t, parse_trajectory_csv(csv, "t.csv"), 0.0, true, false);
  const std::string json = json_text(t, {});
  EXPECT_THAT(json, HasSubstr("\"accelerations\""));
  expect_same(t, parse_trajectory_json(json, "t.json"), 0.0, true, true);
  // The short form: positions only.
  const std::string short_csv = csv_text(t, TrajectoryFileOptions::positions_only());
  EXPECT_THAT(short_csv, HasSubstr("time_s,torso_yaw,lift,elbow\n"));
  EXPECT_THAT(short_csv, HasSubstr("# units: time s; revolute joints rad; prismatic joints m\n"));
  EXPECT_THAT(short_csv, Not(HasSubstr("velocity")));
  EXPECT_THAT(json_text(t, TrajectoryFileOptions::positions_only()), Not(HasSubstr("velocities")));
}

TEST(TrajectoryFile, RefusesBadRequestsWithoutCreatingAFile) {
  testing::TempDir dir;
  JointTrajectory t = sample_trajectory();
  EXPECT_THROW(write_trajectory_file(dir / "t.txt", t), InputError);
  t.velocities.resize(0, 0);
  EXPECT_EQ(testing::input_error_of([&] {
              write_trajectory_file(dir / "t.csv", t, {AngleUnit::kRadians, true, false});
            }),
            "trajectory: has no velocities to write");
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
  EXPECT_THAT(testing::input_error_of([&] { read_trajectory_file(dir / "missing.yaml"); }),
              HasSubstr("unknown trajectory file type '.yaml' (expected .csv or .json)"));
  EXPECT_THROW(read_trajectory_file(dir / "missing.csv"), InputError);
}

}  // namespace
}  // namespace jl2p
