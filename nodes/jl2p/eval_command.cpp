// `jl2p eval`: trained models on a corpus split: APE (Table 1), PCK, APE over time, paired
// t-tests and command following (jl2p/eval/evaluate.hpp). Tables on stdout, CSV with --out.
#include <iostream>
#include <optional>
#include <set>

#include "command_registry.hpp"
#include "eval_plots.hpp"
#include "jl2p/eval/evaluate.hpp"
#include "jl2p/eval/robot_view.hpp"
#include "jl2p/retarget/robot_catalog.hpp"
#include "jl2p/run/keep_timing.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/viz/plot.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {

const std::vector<std::string>& eval_plot_files() {
  static const std::vector<std::string> files = {"pck.png", "ape_over_time.png"};
  return files;
}

std::vector<std::filesystem::path> write_eval_plots(const eval::EvaluationReport& report,
                                                    const std::filesystem::path& dir,
                                                    Overwrite overwrite) {
  if (report.models.empty()) return {};
  viz::LinePlot pck{
      "PCK (split " + report.split + ", " + std::to_string(report.samples) + " samples)",
      "threshold (mm)",
      "share of joints within the threshold",
      {}};
  for (const eval::ModelResult& model : report.models) {
    pck.series.push_back({model.name, model.errors.pck_thresholds_mm(), model.errors.pck()});
  }
  const eval::ModelResult& first = report.models.front();
  viz::LinePlot over_time{
      "APE over time: " + first.name + " (split " + report.split + ")", "time (s)", "APE (mm)", {}};
  const std::vector<std::size_t>& reached = first.errors.samples_per_frame();
  std::size_t frames = 0;
  while (frames < reached.size() && 10 * reached[frames] >= first.errors.sample_count()) ++frames;
  for (const eval::JointGroup& part : eval::figure6_parts()) {
    viz::Series series{part.name, {}, first.errors.ape_over_time_mm(part)};
    series.y.resize(frames);
    for (std::size_t f = 0; f < frames; ++f)
      series.x.push_back(static_cast<double>(f) / report.fps);
    over_time.series.push_back(std::move(series));
  }
  const std::vector<std::filesystem::path> files = {dir / eval_plot_files()[0],
                                                    dir / eval_plot_files()[1]};
  viz::write_line_plot(files[0], pck, overwrite);
  viz::write_line_plot(files[1], over_time, overwrite);
  return files;
}

namespace {

struct EvalFlags {
  std::vector<std::string> models;
  std::string data, split = "test", out;
  std::size_t limit = 0;
  int threads = 2;
  std::string robot;  // name or mapping .yaml: also judge the motions shown on this robot
  FitFlags fit;       // of the motions retargeted to --robot
  eval::DurationSource durations = eval::DurationSource::kPredicted;  // of sequence models
  bool force = false, reference = false;
};

// The table name of each model: its file name without extension, or the whole path when two
// models share a file name.
std::vector<std::string> model_names(const std::vector<std::string>& paths) {
  std::vector<std::string> names;
  std::multiset<std::string> stems;
  for (const auto& path : paths) stems.insert(std::filesystem::path(path).stem().string());
  for (const auto& path : paths) {
    const std::string stem = std::filesystem::path(path).stem().string();
    names.push_back(stems.count(stem) > 1 ? path : stem);
  }
  return names;
}

void run_eval(const EvalFlags& f) {
  const Overwrite overwrite = f.force ? Overwrite::kReplace : Overwrite::kRefuse;
  // Refuse before the work, not after it.
  if (!f.out.empty()) check_output_folder(f.out);
  if (!f.out.empty() && overwrite == Overwrite::kRefuse) {
    std::vector<std::string> targets = eval::report_csv_files();
    targets.insert(targets.end(), eval_plot_files().begin(), eval_plot_files().end());
    for (const std::string& name : targets) {
      const std::filesystem::path target = std::filesystem::path(f.out) / name;
      if (std::filesystem::exists(target)) refuse_to_overwrite(target);
    }
  }
  // Every model is read before the first is evaluated: a damaged last one fails at once.
  std::vector<model::TrainedModel> models;
  for (const std::string& path : f.models) {
    if (!std::filesystem::exists(path)) throw InputError(path, "no such model file (--model)");
    models.push_back(model::TrainedModel::load(path));
  }
  // The robot is read before the work too; its motions are the generated ones retargeted
  // (from rest, fitted as --fit says, with a plan model's plan telling kAuto which clauses keep
  // their timing) and seen as a person (jl2p/eval/robot_view.hpp).
  std::optional<Mapping> mapping;
  std::optional<eval::RobotView> robot;
  const std::string fit = f.fit.resolved();
  if (!f.robot.empty()) {
    mapping = load_mapping(resolve_robot_mapping(f.robot, "--robot"));
    RetargetOptions options;
    options.fit = parse_fit_mode(fit, "--fit");
    robot = eval::RobotView{
        mapping->ik_model->name(),
        [&mapping, options](const Motion& generated, const model::MotionPlan* plan) {
          RetargetOptions shown = options;
          if (plan != nullptr)
            shown.keep_timing =
                run::keep_timing_spans(*plan, generated.frame_count() / generated.fps());
          return robot_motion_as_person(
              *mapping, retarget_motion(*mapping, generated, "generated motion", shown));
        },
        [&mapping](const Meaning& meaning) { return robot_can_show(*mapping, meaning); },
        robot_shown_parts(*mapping)};
  }
  const eval::EvaluationSet set = eval::load_evaluation_set(f.data, f.split, f.limit);
  std::string command = "jl2p eval";
  for (const auto& path : f.models) command += " --model " + path;
  command += " --data " + f.data + " --split " + f.split +
             (f.limit ? " --limit " + std::to_string(f.limit) : "") +
             (f.reference ? " --reference" : "") +
             (f.robot.empty() ? "" : " --robot " + f.robot + " --fit " + fit) +
             (f.durations == eval::DurationSource::kTruth ? " --duration truth" : "");
  eval::EvaluationReport report = eval::start_report(set, f.data, std::move(command));
  const std::vector<std::string> names = model_names(f.models);
  for (std::size_t m = 0; m < f.models.size(); ++m) {
    log_info("evaluating ", f.models[m], " on ", set.samples.size(), " samples of ",
             set.file.string());
    eval::ModelResult result = eval::evaluate_model(models[m], names[m], set, f.threads,
                                                    robot ? &*robot : nullptr, f.durations);
    result.path = f.models[m];
    report.models.push_back(std::move(result));
  }
  if (f.reference) report.models.push_back(eval::evaluate_first_frame_held(set));
  eval::compute_significance(report);
  if (!f.out.empty()) {
    for (const auto& file : eval::write_report_csv(report, f.out, overwrite))
      log_info("wrote ", file.string());
    for (const auto& file : write_eval_plots(report, f.out, overwrite))
      log_info("wrote ", file.string());
  }
  std::cout << eval::markdown_report(report);
}

}  // namespace

void register_eval_command(CommandRegistry& registry) {
  auto f = std::make_shared<EvalFlags>();
  CLI::App& app = registry.add("eval",
                               "Evaluate trained models on a corpus split: APE (Table 1), PCK, APE "
                               "over time, t-tests, command following",
                               [f] { run_eval(*f); });
  app.add_option(
         "--model", f->models,
         "Model file (.jl2pmodel); repeat for more, the first is the reference of the t-tests")
      ->required();
  app.add_option("--data", f->data, "Corpus folder (jl2p data synth / import-kit)")->required();
  app.add_option("--split", f->split,
                 "Split to evaluate: test, compositional (held-out combinations) or val")
      ->capture_default_str()
      ->check(CLI::IsMember({"test", "compositional", "val"}));
  app.add_option("--out", f->out,
                 "Folder for the CSV files of every number and the plots pck.png, "
                 "ape_over_time.png (created if missing)");
  app.add_option("--limit", f->limit, "Evaluate only the first N sentences of the split (0 = all)")
      ->capture_default_str()
      ->check(integer_in(0, kMaxSentences));
  app.add_option("--threads", f->threads, "Generation threads")
      ->capture_default_str()
      ->check(integer_in(1, 256));
  app.add_flag("--reference", f->reference,
               "Add a last row 'first frame held' (each sample's first frame, never moving): the "
               "floor a model must beat");
  app.add_option("--robot", f->robot,
                 "Also judge each motion as a robot shows it: robot name or mapping .yaml (the "
                 "samples whose actions the robot can show, beside the model's own)");
  CLI::Option* robot_option = app.get_option("--robot");
  add_fit_option(app, f->fit, robot_option);
  app.add_option("--duration", f->durations,
                 "How long a sequence model's commands are: predicted (by the model, as a user "
                 "gets them) or truth (the ground truth's, an oracle)")
      ->transform(CLI::CheckedTransformer(eval::duration_source_names()))
      ->capture_default_str();
  app.add_flag("--force", f->force, "Replace existing CSV and PNG files in --out");
}

}  // namespace jl2p::cli
