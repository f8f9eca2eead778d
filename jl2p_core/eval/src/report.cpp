// The tables and CSV files of an EvaluationReport (declared in evaluate.hpp).
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "jl2p/eval/evaluate.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/text.hpp"

namespace jl2p::eval {
namespace {

// A figure of the tables: "n/a" where it does not exist (an empty tally, a single sample).
std::string fixed(double value, int decimals) {
  return std::isfinite(value) ? format_fixed(value, decimals) : "n/a";
}

std::string percent(const Tally& tally) {
  return tally.total == 0 ? "n/a" : fixed(100 * tally.accuracy(), 1) + "%";
}

// A model name as one Markdown table cell.
std::string cell(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c == '\n' ? ' ' : c;
  }
  return escaped;
}

// "Hop right (n=128)" for the name "hop right" and a tally of 128.
std::string count_column(std::string_view name, const Tally& tally) {
  std::string column(name);
  column[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(column[0])));
  return column + " (n=" + std::to_string(tally.total) + ")";
}

void table_header(std::ostream& out, const std::vector<std::string>& columns) {
  out << "|";
  for (const std::string& column : columns) out << " " << column << " |";
  out << "\n|";
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i == 0 ? " --- |" : " ---: |");
  out << "\n";
}

// The PCK thresholds shown in the table: the multiples of 5 mm (all when there are none).
std::vector<std::size_t> shown_thresholds(const std::vector<double>& thresholds) {
  std::vector<std::size_t> shown;
  for (std::size_t i = 0; i < thresholds.size(); ++i) {
    if (std::fmod(thresholds[i], 5.0) == 0) shown.push_back(i);
  }
  if (shown.empty()) {
    for (std::size_t i = 0; i < thresholds.size(); ++i) shown.push_back(i);
  }
  return shown;
}

std::string format_p(double p) {
  if (p == 0) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, p < 1e-3 ? "%.2g" : "%.3f", p);
  return buffer;
}

std::vector<std::string> model_comments(const EvaluationReport& report, const std::string& what) {
  std::vector<std::string> comments = {
      "jl2p eval: " + what,
      "split " + report.split + " of corpus " + report.corpus.string() + ", " +
          std::to_string(report.samples) + " samples, " + format_number(report.fps) + " fps",
  };
  if (!report.command.empty()) comments.push_back("made by: " + report.command);
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    const ModelResult& model = report.models[m];
    comments.push_back("model " + std::to_string(m) + ": " + model.name +
                       (model.path.empty() ? "" : " (" + model.path.string() + ")"));
  }
  return comments;
}

// The Fig. 6 parts not already a Table 1 column (arms, legs).
std::vector<const JointGroup*> over_time_groups() {
  std::vector<const JointGroup*> groups;
  for (const JointGroup& group : table1_groups()) groups.push_back(&group);
  for (const JointGroup& part : figure6_parts()) {
    bool known = false;
    for (const JointGroup* group : groups) known = known || group->column == part.column;
    if (!known) groups.push_back(&part);
  }
  return groups;
}

// The share of samples followed per held-out combination (compositional split), if any sample
// states one.
void write_held_out_table(std::ostream& out, const EvaluationReport& report) {
  std::size_t stated = 0;
  for (const HeldOutCombination c : kHeldOutCombinations)
    stated += report.ground_truth.held_out(c).total;
  if (stated == 0) return;
  out << "\n### Held-out combinations: share of the samples whose sentence states one that are "
         "followed\n\n";
  std::vector<std::string> columns = {"Motion"};
  for (const HeldOutCombination c : kHeldOutCombinations) {
    columns.push_back(count_column(held_out_combination_name(c), report.ground_truth.held_out(c)));
  }
  table_header(out, columns);
  const auto row = [&out](const std::string& name, const CommandFollowing& following) {
    out << "| " << cell(name) << " |";
    for (const HeldOutCombination c : kHeldOutCombinations)
      out << " " << percent(following.held_out(c)) << " |";
    out << "\n";
  };
  row("ground truth", report.ground_truth);
  for (const ModelResult& model : report.models) row(model.name, model.following);
}

// Which of a CommandFollowing's per-action tallies a table shows: the action's check alone,
// or every stated check.
using ActionTally = const Tally& (CommandFollowing::*)(Action) const;

// A per-action table: `title`; per action the split's clauses do (by `tally`), its ground
// truth's clauses and share and each model's share, then the cells `more_cells` writes (each
// one " value |") under the `more_columns` headers.
void write_per_action_table(std::ostream& out, const EvaluationReport& report,
                            const std::string& title, ActionTally tally,
                            const std::vector<std::string>& more_columns,
                            const std::function<void(Action)>& more_cells) {
  out << "\n### " << title << "\n\n";
  std::vector<std::string> columns = {"Action", "Clauses", "ground truth"};
  for (const ModelResult& model : report.models) columns.push_back(cell(model.name));
  columns.insert(columns.end(), more_columns.begin(), more_columns.end());
  table_header(out, columns);
  for (int a = 0; a < kActionCount; ++a) {
    const auto action = static_cast<Action>(a);
    const Tally& truth = (report.ground_truth.*tally)(action);
    if (truth.total == 0) continue;
    out << "| " << action_name(action) << " | " << truth.total << " | " << percent(truth) << " |";
    for (const ModelResult& model : report.models)
      out << " " << percent((model.following.*tally)(action)) << " |";
    more_cells(action);
    out << "\n";
  }
}

// Per action the split's clauses do: the share of them whose action check passes, for the
// ground truth and each model (the models' n is the ground truth's: the same samples); for a
// model shown on a robot, the clauses of the samples the robot can show, the model's share of
// them and the robot's.
void write_action_table(std::ostream& out, const EvaluationReport& report) {
  std::vector<std::string> robot_columns;
  for (const ModelResult& model : report.models) {
    if (!model.robot) continue;
    const std::string& robot = model.robot->robot;
    robot_columns.push_back(cell(robot + " clauses"));
    robot_columns.push_back(cell(model.name + ", " + robot + "'s clauses"));
    robot_columns.push_back(cell(model.name + " on " + robot));
  }
  write_per_action_table(
      out, report,
      "Command following per action: share of the clauses of each action whose action check "
      "passes",
      &CommandFollowing::action, robot_columns, [&](Action action) {
        for (const ModelResult& model : report.models) {
          if (!model.robot) continue;
          const RobotFollowing& r = *model.robot;
          out << " " << r.model.action(action).total << " | " << percent(r.model.action(action))
              << " | " << percent(r.on_robot.action(action)) << " |";
        }
      });
}

// Per action the split's clauses do: the share of them whose every stated check passes (the
// action, and its count, side, duration, ... where stated), for the ground truth and each model.
void write_action_as_stated_table(std::ostream& out, const EvaluationReport& report) {
  write_per_action_table(out, report,
                         "Command following per action, as stated: share of the clauses of each "
                         "action whose every check (action, count, side, duration, ...) passes",
                         &CommandFollowing::action_as_stated, {}, [](Action) {});
}

// What plan models understood: the share of sentences whose whole meaning was read exactly, of
// clause counts read right, of clauses right per field (among sentences with the right count),
// and of sentences refused; so a failure is placed in the parse or in the motion.
void write_plan_table(std::ostream& out, const EvaluationReport& report) {
  bool any = false;
  for (const ModelResult& model : report.models) any = any || model.parse.has_value();
  if (!any) return;
  out << "\n### The plan: what the parser read, against the labels\n\n";
  std::vector<std::string> columns = {"Model", "meaning exact", "clause count"};
  for (const char* field : model::kParseFieldNames) columns.emplace_back(field);
  columns.emplace_back("refused");
  table_header(out, columns);
  const auto share = [](std::size_t part, std::size_t whole) {
    return whole == 0 ? std::string("-") : fixed(100.0 * double(part) / double(whole), 1) + "%";
  };
  for (const ModelResult& model : report.models) {
    if (!model.parse) continue;
    const model::ParseAccuracy& p = *model.parse;
    out << "| " << cell(model.name) << " | " << share(p.exact, p.sentences) << " | "
        << share(p.clause_count, p.sentences) << " |";
    for (const std::size_t right : p.fields) out << " " << share(right, p.clauses) << " |";
    out << " " << share(model.refused, p.sentences) << " |\n";
  }
}

// The APE per Table-1 body part of each model, and each model's t-test against the first.
void write_ape_table(std::ostream& out, const EvaluationReport& report) {
  const auto& groups = table1_groups();
  out << "### APE in mm (split " << report.split << ", " << report.samples << " samples)\n\n";
  std::vector<std::string> columns = {"Model"};
  for (const JointGroup& group : groups) columns.push_back(group.name);
  table_header(out, columns);
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    const ModelResult& model = report.models[m];
    out << "| " << cell(model.name) << " |";
    for (std::size_t g = 0; g < groups.size(); ++g) {
      out << " " << fixed(model.errors.ape_mm(groups[g]), 1);
      if (g == 0 && m < report.tests.size() && report.tests[m])
        out << significance_mark(report.tests[m]->p_value);
      out << " |";
    }
    out << "\n";
  }
  if (report.models.size() > 1) {
    out << "\nTwo-tailed paired t-test of each model's per-sample mean APE against "
        << report.models.front().name << ": *** p < 0.001, ** p < 0.01, * p < 0.05.";
    for (std::size_t m = 1; m < report.models.size(); ++m) {
      if (m >= report.tests.size() || !report.tests[m]) continue;
      const PairedTTest& test = *report.tests[m];
      out << " " << report.models[m].name << ": t = " << fixed(test.t, 2) << ", "
          << fixed(test.dof, 0) << " dof, p = " << format_p(test.p_value) << ".";
    }
    out << "\n";
  }
}

// Each model's PCK at the shown thresholds, if the models have thresholds.
void write_pck_table(std::ostream& out, const EvaluationReport& report) {
  if (report.models.empty() || report.models.front().errors.pck_thresholds_mm().empty()) return;
  const std::vector<double>& thresholds = report.models.front().errors.pck_thresholds_mm();
  const std::vector<std::size_t> shown = shown_thresholds(thresholds);
  out << "\n### PCK: share of joint positions within sigma mm of the ground truth\n\n";
  std::vector<std::string> columns = {"Model"};
  for (const std::size_t i : shown)
    columns.push_back(fixed(thresholds[i], thresholds[i] == std::round(thresholds[i]) ? 0 : 1) +
                      " mm");
  table_header(out, columns);
  for (const ModelResult& model : report.models) {
    const std::vector<double> pck = model.errors.pck();
    out << "| " << cell(model.name) << " |";
    for (const std::size_t i : shown) out << " " << fixed(pck[i], 3) << " |";
    out << "\n";
  }
}

// For each model shown on a robot: the share of the samples the robot can show that it follows,
// beside the model's own motions' share.
void write_robot_summary(std::ostream& out, const EvaluationReport& report) {
  for (const ModelResult& model : report.models) {
    if (!model.robot || model.robot->model.overall().total == 0) continue;
    const RobotFollowing& r = *model.robot;
    const double own = r.model.overall().accuracy();
    out << "\n"
        << r.robot << " follows " << percent(r.on_robot.overall()) << " of " << model.name << "'s "
        << r.model.overall().total << " samples it can show; " << model.name << "'s own motions "
        << percent(r.model.overall())
        << (own > 0.0 ? " (the robot's share of the model's: " +
                            fixed(100.0 * r.on_robot.overall().accuracy() / own, 1) + "%)"
                      : std::string())
        << ".\n";
  }
}

// The command-following tables (overall, per clause count and label kind; held-out
// combinations; the plan; on robots), if the ground truth was checked at all.
void write_following_tables(std::ostream& out, const EvaluationReport& report) {
  if (report.ground_truth.overall().total == 0) return;
  out << "\n### Command following: share of checks passed (n = samples or clauses checked)\n\n";
  std::vector<std::string> columns = {
      "Motion", "Overall (n=" + std::to_string(report.ground_truth.overall().total) + ")",
      "Two clauses (n=" + std::to_string(report.ground_truth.two_clauses().total) + ")",
      "Three clauses (n=" + std::to_string(report.ground_truth.three_clauses().total) + ")"};
  for (const LabelKind kind : kLabelKinds) {
    columns.push_back(count_column(label_kind_name(kind), report.ground_truth.kind(kind)));
  }
  table_header(out, columns);
  const auto row = [&out](const std::string& name, const CommandFollowing& following) {
    out << "| " << cell(name) << " | " << percent(following.overall()) << " | "
        << percent(following.two_clauses()) << " | " << percent(following.three_clauses()) << " |";
    for (const LabelKind kind : kLabelKinds) out << " " << percent(following.kind(kind)) << " |";
    out << "\n";
  };
  row("ground truth", report.ground_truth);
  for (const ModelResult& model : report.models) row(model.name, model.following);
  // The robot rows belong to this table: before the tables that follow it.
  for (const ModelResult& model : report.models) {
    if (!model.robot) continue;
    const RobotFollowing& r = *model.robot;
    const std::string n = std::to_string(r.model.overall().total);
    row(model.name + ", the " + n + " samples " + r.robot + " can show", r.model);
    row(model.name + " on " + r.robot + " (n=" + n + ")", r.on_robot);
  }
  write_action_table(out, report);
  write_action_as_stated_table(out, report);
  write_held_out_table(out, report);
  write_plan_table(out, report);
  write_robot_summary(out, report);
}

}  // namespace

std::string markdown_report(const EvaluationReport& report) {
  std::ostringstream out;
  write_ape_table(out, report);
  write_pck_table(out, report);
  write_following_tables(out, report);
  return out.str();
}

namespace {

// Columns per Table-1 body part after `columns`.
std::vector<std::string> with_groups(std::vector<std::string> columns) {
  for (const JointGroup& group : table1_groups()) columns.push_back(group.column);
  return columns;
}

void write_ape(const EvaluationReport& report, std::ostream& out) {
  CsvWriter csv(out, with_groups({"model", "samples"}),
                model_comments(report,
                               "APE per Table-1 body part, mm (mean over samples of each "
                               "sample's mean over frames)"));
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    const PositionErrors& errors = report.models[m].errors;
    std::vector<double> row = {static_cast<double>(m), static_cast<double>(errors.sample_count())};
    for (const JointGroup& group : table1_groups()) row.push_back(errors.ape_mm(group));
    csv.row(row);
  }
}

void write_ape_per_joint(const EvaluationReport& report, std::ostream& out) {
  std::vector<std::string> columns = {"model"};
  for (const std::string_view joint : kit::kJointNames) columns.emplace_back(joint);
  CsvWriter csv(out, std::move(columns), model_comments(report, "APE per KIT joint, mm"));
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    std::vector<double> row = {static_cast<double>(m)};
    for (int j = 0; j < kit::kJointCount; ++j)
      row.push_back(report.models[m].errors.ape_mm({"", "", {j}}));
    csv.row(row);
  }
}

void write_pck(const EvaluationReport& report, std::ostream& out) {
  CsvWriter csv(out, {"model", "threshold_mm", "pck"},
                model_comments(report,
                               "PCK: share of (joint, frame) pairs within threshold_mm of "
                               "the ground truth (absolute mm, all 21 joints)"));
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    const PositionErrors& errors = report.models[m].errors;
    const std::vector<double> pck = errors.pck();
    for (std::size_t i = 0; i < pck.size(); ++i) {
      csv.row(std::vector<double>{static_cast<double>(m), errors.pck_thresholds_mm()[i], pck[i]});
    }
  }
}

void write_ape_over_time(const EvaluationReport& report, std::ostream& out) {
  const std::vector<const JointGroup*> groups = over_time_groups();
  std::vector<std::string> columns = {"model", "frame", "time_s", "samples"};
  for (const JointGroup* group : groups) columns.push_back(group->column);
  CsvWriter csv(out, std::move(columns),
                model_comments(report,
                               "APE per body part at each frame index, mm (mean over the "
                               "samples that have that frame)"));
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    const PositionErrors& errors = report.models[m].errors;
    std::vector<std::vector<double>> curves;
    for (const JointGroup* group : groups) curves.push_back(errors.ape_over_time_mm(*group));
    for (std::size_t f = 0; f < errors.samples_per_frame().size(); ++f) {
      std::vector<double> row = {static_cast<double>(m), static_cast<double>(f),
                                 static_cast<double>(f) / report.fps,
                                 static_cast<double>(errors.samples_per_frame()[f])};
      for (const auto& curve : curves) row.push_back(curve[f]);
      csv.row(row);
    }
  }
}

void write_per_sample_ape(const EvaluationReport& report, std::ostream& out) {
  CsvWriter csv(out, with_groups({"model", "sample", "frames"}),
                model_comments(report,
                               "APE per sample and body part, mm (sample = sentence "
                               "index in the split file)"));
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    const auto& samples = report.models[m].errors.samples();
    for (std::size_t s = 0; s < samples.size(); ++s) {
      std::vector<double> row = {static_cast<double>(m), static_cast<double>(s),
                                 static_cast<double>(samples[s].frames)};
      for (const JointGroup& group : table1_groups()) row.push_back(samples[s].ape_mm(group));
      csv.row(row);
    }
  }
}

void write_t_test(const EvaluationReport& report, std::ostream& out) {
  CsvWriter csv(out, {"model", "pairs", "mean_difference_mm", "t", "dof", "p_value"},
                model_comments(report,
                               "two-tailed paired t-test of each model's per-sample mean APE "
                               "against model 0 (mean_difference_mm = model - model 0; models "
                               "with identical differences on every sample, an infinite t, are "
                               "left out)"));
  for (std::size_t m = 0; m < report.tests.size(); ++m) {
    if (!report.tests[m] || !std::isfinite(report.tests[m]->t)) continue;
    const PairedTTest& test = *report.tests[m];
    csv.row(std::vector<double>{static_cast<double>(m), static_cast<double>(test.pairs),
                                test.mean_difference, test.t, test.dof, test.p_value});
  }
}

void write_command_following(const EvaluationReport& report, std::ostream& out) {
  std::vector<std::string> tallies = {"overall", "two_clauses"};
  for (const LabelKind kind : kLabelKinds) tallies.emplace_back(label_kind_name(kind));
  for (const HeldOutCombination c : kHeldOutCombinations) {
    std::string name(held_out_combination_name(c));
    std::replace(name.begin(), name.end(), ' ', '_');
    tallies.push_back(name);
  }
  for (int a = 0; a < kActionCount; ++a)
    tallies.push_back("action_" + std::string(action_name(static_cast<Action>(a))));
  for (int a = 0; a < kActionCount; ++a)
    tallies.push_back("stated_" + std::string(action_name(static_cast<Action>(a))));
  std::vector<std::string> columns = {"model"};
  for (const std::string& tally : tallies) {
    for (const char* field : {"_passed", "_total", "_accuracy"}) columns.push_back(tally + field);
  }
  CsvWriter csv(out, std::move(columns),
                model_comments(report,
                               "command following: overall per sample, two_clauses per sample of "
                               "two clauses, per label kind per clause stating it, jog_backward / "
                               "run_backward / hop_right / kick_left / kick_then_walk per sample "
                               "whose sentence states that held-out combination, action_NAME "
                               "per clause of that action (its action check), stated_NAME the "
                               "same with every check of what the clause states; model -1 = the "
                               "ground truth; accuracy = passed / total (0 when total is 0)"));
  const auto row = [&csv](double model, const CommandFollowing& following) {
    std::vector<double> values = {model};
    const auto add = [&values](const Tally& tally) {
      values.push_back(static_cast<double>(tally.passed));
      values.push_back(static_cast<double>(tally.total));
      values.push_back(tally.total == 0 ? 0.0 : tally.accuracy());
    };
    add(following.overall());
    add(following.two_clauses());
    for (const LabelKind kind : kLabelKinds) add(following.kind(kind));
    for (const HeldOutCombination c : kHeldOutCombinations) add(following.held_out(c));
    for (int a = 0; a < kActionCount; ++a) add(following.action(static_cast<Action>(a)));
    for (int a = 0; a < kActionCount; ++a) add(following.action_as_stated(static_cast<Action>(a)));
    csv.row(values);
  };
  row(-1, report.ground_truth);
  for (std::size_t m = 0; m < report.models.size(); ++m)
    row(static_cast<double>(m), report.models[m].following);
}

void write_command_following_per_sample(const EvaluationReport& report, std::ostream& out) {
  for (const std::string& comment : model_comments(
           report, "command following per sample (sample = index in the split's sentence order)")) {
    out << "# " << comment << "\n";
  }
  out << "model\tsample\tpassed\tseconds\ttruth_seconds\tsentence\treason\n";
  const auto one_line = [](std::string text) {
    std::replace_if(
        text.begin(), text.end(), [](char c) { return c == '\t' || c == '\n' || c == '\r'; }, ' ');
    return text;
  };
  const auto rows = [&](const std::string& model, const std::vector<SampleVerdict>& verdicts) {
    for (const SampleVerdict& verdict : verdicts) {
      const std::string sentence =
          verdict.sample < report.sentences.size() ? report.sentences[verdict.sample] : "";
      out << model << '\t' << verdict.sample << '\t' << (verdict.satisfied ? 1 : 0) << '\t'
          << format_number(verdict.seconds) << '\t' << format_number(verdict.truth_seconds) << '\t'
          << one_line(sentence) << '\t' << one_line(verdict.reason) << '\n';
    }
  };
  for (std::size_t m = 0; m < report.models.size(); ++m)
    rows(std::to_string(m), report.models[m].verdicts);
  // Model M's motions shown on a robot (--robot): model "M@ROBOT".
  for (std::size_t m = 0; m < report.models.size(); ++m) {
    if (report.models[m].robot)
      rows(std::to_string(m) + "@" + report.models[m].robot->robot,
           report.models[m].robot->verdicts);
  }
}

// Every file of the report, in the order they are written.
struct ReportFile {
  const char* name;
  void (*write)(const EvaluationReport& report, std::ostream& out);
};
constexpr std::array<ReportFile, 8> kReportFiles = {{
    {"ape.csv", write_ape},
    {"ape_per_joint.csv", write_ape_per_joint},
    {"pck.csv", write_pck},
    {"ape_over_time.csv", write_ape_over_time},
    {"per_sample_ape.csv", write_per_sample_ape},
    {"t_test.csv", write_t_test},
    {"command_following.csv", write_command_following},
    {"command_following_per_sample.tsv", write_command_following_per_sample},
}};

}  // namespace

const std::vector<std::string>& report_csv_files() {
  static const std::vector<std::string> files = [] {
    std::vector<std::string> names;
    for (const ReportFile& file : kReportFiles) names.emplace_back(file.name);
    return names;
  }();
  return files;
}

std::vector<std::filesystem::path> write_report_csv(const EvaluationReport& report,
                                                    const std::filesystem::path& dir,
                                                    Overwrite overwrite) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw_system_error(dir, "create directory", error.value());
  std::vector<std::filesystem::path> written;
  for (const ReportFile& file : kReportFiles) {
    const std::filesystem::path target = dir / file.name;
    if (overwrite == Overwrite::kRefuse && std::filesystem::exists(target)) {
      refuse_to_overwrite(target);
    }
    written.push_back(target);
  }
  for (const ReportFile& file : kReportFiles) {
    write_file_atomically(dir / file.name, overwrite,
                          [&](std::ostream& out) { file.write(report, out); });
  }
  return written;
}

}  // namespace jl2p::eval
