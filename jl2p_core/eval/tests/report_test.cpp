// The Markdown tables and CSV files of an evaluation, on results with known errors.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/eval/evaluate.hpp"
#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p::eval {
namespace {

Motion shifted(const Motion& motion, double x_mm) {
  Motion moved = motion;
  for (int f = 0; f < moved.frame_count(); ++f) {
    for (int j = 0; j < kit::kJointCount; ++j)
      moved.set_joint(f, j, motion.joint(f, j) + Eigen::Vector3d(x_mm, 0, 0));
  }
  return moved;
}

// Model A is 10 mm off on every sample; model B 12, 14, 13, 15, 11 mm: differences
// d = (2, 4, 3, 5, 1), mean 3, sample variance 2.5, t = 3 / sqrt(2.5 / 5) = 4.243 with 4 dof,
// p = 0.0132 (dof-4 closed form, see eval_t_test_test.cpp): marked "*".
EvaluationReport known_report() {
  EvaluationReport report;
  report.split = "test";
  report.corpus = "corpus";
  report.samples = 5;
  report.command = "jl2p eval --model a.jl2pmodel --model b.jl2pmodel";
  report.models.resize(2);
  report.models[0].name = "A";
  report.models[1].name = "B";
  const double b_offsets[5] = {12, 14, 13, 15, 11};
  for (int s = 0; s < 5; ++s) {
    const SynthSample sample = synth_sample(5, static_cast<std::uint64_t>(s), 12.5);
    const Motion& truth = sample.motion.motion;
    report.models[0].errors.add(truth, shifted(truth, 10), "A");
    report.models[1].errors.add(truth, shifted(truth, b_offsets[s]), "B");
    report.ground_truth.add(truth, sample.text.stated);
    report.models[0].following.add(truth, sample.text.stated);
    report.models[1].following.add(shifted(truth, 0), sample.text.stated);
  }
  compute_significance(report);
  return report;
}

TEST(EvaluationReport, SignificanceIsAgainstTheFirstModel) {
  const EvaluationReport report = known_report();
  ASSERT_EQ(report.tests.size(), 2u);
  EXPECT_FALSE(report.tests[0].has_value());
  ASSERT_TRUE(report.tests[1].has_value());
  EXPECT_NEAR(report.tests[1]->mean_difference, 3, 1e-9);
  EXPECT_NEAR(report.tests[1]->t, 3 / std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(report.tests[1]->p_value, 0.013236, 1e-5);
}

TEST(EvaluationReport, MarkdownHasTable1LayoutWithMarks) {
  const std::string markdown = markdown_report(known_report());
  EXPECT_NE(markdown.find("| Model | Mean | Mean w/o Root | Root | Torso | Head | LArm | RArm | "
                          "LHip | RHip | LFoot | RFoot |"),
            std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("| A | 10.0 | 10.0 | 10.0 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| B | 13.0* | 13.0 |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| Model | 35 mm | 40 mm | 45 mm | 50 mm | 55 mm |"), std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("| A | 1.000 | 1.000 |"), std::string::npos)
      << markdown;  // every joint 10 mm off
  EXPECT_NE(markdown.find("| ground truth |"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("Overall (n=5)"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("Manner (n="), std::string::npos) << markdown;
  // Per action: a row for each action the samples do, by name, with its clauses.
  const EvaluationReport report = known_report();
  EXPECT_NE(markdown.find("| Action | Clauses | ground truth | A | B |"), std::string::npos)
      << markdown;
  for (int a = 0; a < kActionCount; ++a) {
    const auto action = static_cast<Action>(a);
    const std::size_t clauses = report.ground_truth.action(action).total;
    const std::string row =
        "| " + std::string(action_name(action)) + " | " + std::to_string(clauses) + " | ";
    EXPECT_EQ(markdown.find(row) != std::string::npos, clauses > 0) << row << "\n" << markdown;
  }
}

// The robot's rows are rows of the main following table: right after the models', before the
// per-action table (whose columns differ).
TEST(EvaluationReport, RobotRowsStayInTheFollowingTable) {
  EvaluationReport report = known_report();
  RobotFollowing robot;
  robot.robot = "upper_body_11dof";
  robot.model = report.models[0].following;
  robot.on_robot = report.models[0].following;
  report.models[0].robot = robot;
  const std::string markdown = markdown_report(report);
  const std::size_t model_row = markdown.find("| B |", markdown.find("| ground truth |"));
  const std::size_t robot_row = markdown.find("| A on upper_body_11dof (n=5) |");
  const std::size_t action_table = markdown.find("| Action | Clauses |");
  ASSERT_NE(robot_row, std::string::npos) << markdown;
  ASSERT_NE(action_table, std::string::npos) << markdown;
  EXPECT_LT(model_row, robot_row) << markdown;
  EXPECT_LT(robot_row, action_table) << markdown;
  // No blank line between the models' rows and the robot's: one table.
  EXPECT_EQ(markdown.substr(model_row, robot_row - model_row).find("\n\n"), std::string::npos)
      << markdown;
}

// Per action, a model shown on a robot adds three columns: the clauses of the samples the robot
// can show, the model's share of them and the robot's; an action the robot shows no clause of
// reads 0, n/a, n/a.
TEST(EvaluationReport, ThePerActionTableHasTheRobotsColumns) {
  EvaluationReport report = known_report();
  RobotFollowing robot;
  robot.robot = "upper_body_11dof";
  // The robot "shows" the first two samples: the model's own motion passes, the robot's (the
  // first frame held) does not move at all.
  for (int s = 0; s < 2; ++s) {
    const SynthSample sample = synth_sample(5, static_cast<std::uint64_t>(s), 12.5);
    const Motion& truth = sample.motion.motion;
    Motion held(truth.frame_count(), truth.fps());
    for (int f = 0; f < held.frame_count(); ++f) {
      for (int j = 0; j < kit::kJointCount; ++j) held.set_joint(f, j, truth.joint(0, j));
    }
    robot.model.add(truth, sample.text.stated);
    robot.on_robot.add(held, sample.text.stated);
  }
  report.models[0].robot = robot;
  const std::string markdown = markdown_report(report);
  EXPECT_NE(markdown.find("| Action | Clauses | ground truth | A | B | upper_body_11dof clauses | "
                          "A, upper_body_11dof's clauses | A on upper_body_11dof |"),
            std::string::npos)
      << markdown;
  int shown_actions = 0;
  for (int a = 0; a < kActionCount; ++a) {
    const auto action = static_cast<Action>(a);
    if (report.ground_truth.action(action).total == 0) continue;
    const std::size_t row = markdown.find("| " + std::string(action_name(action)) + " | ");
    ASSERT_NE(row, std::string::npos) << action_name(action) << "\n" << markdown;
    const std::string line = markdown.substr(row, markdown.find('\n', row) - row);
    const Tally& model = robot.model.action(action);
    if (model.total == 0) {
      EXPECT_TRUE(line.ends_with(" | 0 | n/a | n/a |")) << line;
      continue;
    }
    ++shown_actions;
    EXPECT_TRUE(line.ends_with(" | " + std::to_string(model.total) + " | 100.0% | " +
                               format_fixed(100 * robot.on_robot.action(action).accuracy(), 1) +
                               "% |"))
        << line;
  }
  EXPECT_GT(shown_actions, 0) << markdown;
}

// The as-stated table: a model whose motions do every action but not every count it states
// (each sample's counts asked 40 times over) passes the per-action table and fails this one.
TEST(EvaluationReport, TheAsStatedTableCountsAClauseOnlyWhenEveryStatedCheckPasses) {
  EvaluationReport report = known_report();
  report.ground_truth = report.models[0].following = report.models[1].following = {};
  std::set<Action> miscounted;
  for (int s = 0; s < 40 && miscounted.empty(); ++s) {
    const SynthSample sample = synth_sample(5, static_cast<std::uint64_t>(s), 12.5);
    Meaning asked = sample.text.stated;
    for (Clause& c : asked.clauses) {
      if (c.count == 0) continue;
      c.count *= 40;
      miscounted.insert(c.action);
    }
    report.ground_truth.add(sample.motion.motion, sample.text.stated);
    report.models[0].following.add(sample.motion.motion, sample.text.stated);
    report.models[1].following.add(sample.motion.motion, asked);
  }
  ASSERT_FALSE(miscounted.empty());
  const std::string markdown = markdown_report(report);
  const std::size_t table = markdown.find("### Command following per action, as stated");
  ASSERT_NE(table, std::string::npos) << markdown;
  for (const Action action : miscounted) {
    const Tally& b = report.models[1].following.action_as_stated(action);
    EXPECT_LT(b.passed, b.total) << action_name(action);
    EXPECT_EQ(report.models[1].following.action(action).passed,
              report.models[1].following.action(action).total)
        << action_name(action);
    const std::size_t row = markdown.find("| " + std::string(action_name(action)) + " | ", table);
    ASSERT_NE(row, std::string::npos) << markdown;
    const std::string line = markdown.substr(row, markdown.find('\n', row) - row);
    EXPECT_TRUE(line.ends_with(" | 100.0% | " + format_fixed(100 * b.accuracy(), 1) + "% |"))
        << line;
  }
}

TEST(EvaluationReport, CsvFilesHoldEveryNumberAndAreNotReplacedWithoutForce) {
  const EvaluationReport report = known_report();
  testing::TempDir dir;
  const auto written = write_report_csv(report, dir / "out", Overwrite::kRefuse);
  EXPECT_EQ(written.size(), report_csv_files().size());

  const NumericTable ape = read_numeric_csv(dir / "out/ape.csv");
  ASSERT_EQ(ape.rows.size(), 2u);
  EXPECT_NEAR(ape.rows[0][ape.column_index("mean")], 10, 1e-9);
  EXPECT_NEAR(ape.rows[1][ape.column_index("left_foot")], 13, 1e-9);
  EXPECT_EQ(ape.rows[1][ape.column_index("samples")], 5);
  EXPECT_NE(ape.comments.back().find("model 1: B"), std::string::npos);

  const NumericTable joints = read_numeric_csv(dir / "out/ape_per_joint.csv");
  EXPECT_NEAR(joints.rows[1][joints.column_index("RMrot")], 13, 1e-9);
  const NumericTable pck = read_numeric_csv(dir / "out/pck.csv");
  EXPECT_EQ(pck.rows.size(), 2 * default_pck_thresholds_mm().size());
  const NumericTable over_time = read_numeric_csv(dir / "out/ape_over_time.csv");
  EXPECT_TRUE(over_time.has_column("arms") && over_time.has_column("legs") &&
              over_time.has_column("mean"));
  EXPECT_NEAR(over_time.rows[1][over_time.column_index("time_s")], 1 / 12.5, 1e-12);
  EXPECT_NEAR(over_time.rows[0][over_time.column_index("root")], 10, 1e-9);
  const NumericTable per_sample = read_numeric_csv(dir / "out/per_sample_ape.csv");
  ASSERT_EQ(per_sample.rows.size(), 10u);
  EXPECT_NEAR(per_sample.rows[6][per_sample.column_index("mean")], 14, 1e-9);  // model B, sample 1
  const NumericTable t_test = read_numeric_csv(dir / "out/t_test.csv");
  ASSERT_EQ(t_test.rows.size(), 1u);
  EXPECT_NEAR(t_test.rows[0][t_test.column_index("p_value")], report.tests[1]->p_value, 1e-15);
  const NumericTable following = read_numeric_csv(dir / "out/command_following.csv");
  ASSERT_EQ(following.rows.size(), 3u);
  EXPECT_EQ(following.rows[0][following.column_index("model")], -1);
  EXPECT_EQ(following.rows[0][following.column_index("overall_total")], 5);
  for (const char* column : {"jog_backward_total", "run_backward_passed", "hop_right_passed",
                             "kick_left_accuracy", "kick_then_walk_total", "manner_total"})
    EXPECT_TRUE(following.has_column(column)) << column;
  // The per-action tallies add up to the action kind's.
  double action_clauses = 0;
  for (int a = 0; a < kActionCount; ++a) {
    const std::string name = "action_" + std::string(action_name(static_cast<Action>(a)));
    action_clauses += following.rows[0][following.column_index(name + "_total")];
    EXPECT_TRUE(following.has_column(name + "_accuracy")) << name;
  }
  EXPECT_EQ(action_clauses, following.rows[0][following.column_index("action_total")]);
  // ... and so do the as-stated ones (the same clauses, every stated check).
  double stated_clauses = 0;
  for (int a = 0; a < kActionCount; ++a) {
    const std::string name = "stated_" + std::string(action_name(static_cast<Action>(a)));
    stated_clauses += following.rows[0][following.column_index(name + "_total")];
  }
  EXPECT_EQ(stated_clauses, action_clauses);
  EXPECT_GT(action_clauses, 0);

  const std::string before = read_file(dir / "out/ape.csv");
  EXPECT_THROW(write_report_csv(known_report(), dir / "out", Overwrite::kRefuse), InputError);
  EXPECT_EQ(read_file(dir / "out/ape.csv"), before);
  EXPECT_NO_THROW(write_report_csv(report, dir / "out", Overwrite::kReplace));
}

}  // namespace
}  // namespace jl2p::eval
