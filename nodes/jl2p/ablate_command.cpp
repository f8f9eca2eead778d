// `jl2p ablate`: the paper's Table 1 on a corpus: trains JL2P, its three ablations and the Lin
// et al. baseline with one seed and budget, evaluates them, writes DIR/table.md
// (jl2p/eval/ablation.hpp).
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command_registry.hpp"
#include "eval_plots.hpp"
#include "interrupt.hpp"
#include "jl2p/eval/ablation.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/stop_signal.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {
namespace {

struct AblateFlags {
  std::string data, out, config, split = "test";
  double budget_s = 600;
  std::size_t limit = 0;
  int threads = 0, max_epochs = 0;
  std::int64_t hidden = 0;
  std::uint64_t seed = 0;
  bool seed_given = false, force = false;
};

std::string command_line_of(const AblateFlags& f) {
  std::string line = "jl2p ablate --data " + f.data + " --out " + f.out;
  if (!f.config.empty()) line += " --config " + f.config;
  line += " --budget-seconds " + format_number(f.budget_s);
  if (f.split != "test") line += " --split " + f.split;
  if (f.limit > 0) line += " --limit " + std::to_string(f.limit);
  if (f.threads > 0) line += " --threads " + std::to_string(f.threads);
  if (f.max_epochs > 0) line += " --max-epochs " + std::to_string(f.max_epochs);
  if (f.hidden > 0) line += " --hidden " + std::to_string(f.hidden);
  if (f.seed_given) line += " --seed " + std::to_string(f.seed);
  return line;
}

void run_ablate(const AblateFlags& f) {
  eval::AblationOptions options;
  options.base =
      f.config.empty() ? model::TrainerConfig{} : model::TrainerConfig::load_yaml(f.config);
  options.base.time_budget_s = f.budget_s;
  if (f.threads > 0) options.base.threads = f.threads;
  if (f.max_epochs > 0) options.base.max_epochs = f.max_epochs;
  if (f.hidden > 0) options.base.hidden_size = f.hidden;
  if (f.seed_given) options.base.seed = f.seed;
  options.split = f.split;
  options.limit = f.limit;
  options.overwrite = f.force ? Overwrite::kReplace : Overwrite::kRefuse;
  options.command = command_line_of(f);
  options.on_variant = [](std::size_t i, std::size_t count, const eval::AblationVariant& variant) {
    log_info("model ", i + 1, " of ", count, ": ", variant.table_name, " (", variant.file_stem,
             ".jl2pmodel)");
  };
  options.training.on_epoch = [](const model::EpochReport& r) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << "  epoch " << r.epoch << " " << r.phase << " T "
         << r.stage_frames << " train " << r.train_loss << " val " << r.validation_loss;
    log_debug(line.str());
  };
  // run_ablation checks its own files before training; the plots are the command's.
  check_output_folder(f.out);
  if (options.overwrite == Overwrite::kRefuse) {
    for (const std::string& name : eval_plot_files()) {
      const std::filesystem::path target = std::filesystem::path(f.out) / name;
      if (std::filesystem::exists(target)) refuse_to_overwrite(target);
    }
  }
  const StopScope signals;
  options.stop = &stop_flag();
  const eval::EvaluationReport report = eval::run_ablation(f.data, f.out, options);
  write_eval_plots(report, f.out, options.overwrite);
  log_info("wrote ", (std::filesystem::path(f.out) / "table.md").string(),
           ", the models, CSV files and plots");
  std::cout << eval::markdown_report(report);
}

}  // namespace

void register_ablate_command(CommandRegistry& registry) {
  auto f = std::make_shared<AblateFlags>();
  CLI::App& app = registry.add("ablate",
                               "Train JL2P, its three ablations and Lin et al. with one seed and "
                               "budget, evaluate them, write the Table 1 analog",
                               [f] { run_ablate(*f); });
  app.add_option("--data", f->data, "Corpus folder (jl2p data synth / import-kit)")->required();
  app.add_option("--out", f->out, "Folder for the five models, table.md, the CSV files and plots")
      ->required();
  app.add_option("--config", f->config,
                 "Training settings YAML shared by all five (config/train/*.yaml)");
  app.add_option("--budget-seconds", f->budget_s,
                 "Training time of each model, seconds (0 = until its schedule ends)")
      ->capture_default_str()
      ->check(number_in(0.0, kMaxTrainingSeconds, "s"));
  app.add_option("--split", f->split, "Split to evaluate: test, compositional or val")
      ->capture_default_str()
      ->check(CLI::IsMember({"test", "compositional", "val"}));
  app.add_option("--limit", f->limit, "Evaluate only the first N sentences (0 = all)")
      ->capture_default_str()
      ->check(integer_in(0, kMaxSentences));
  app.add_option("--threads", f->threads,
                 "Training and generation threads (default from the config: 2)")
      ->check(integer_in(1, 256));
  app.add_option("--max-epochs", f->max_epochs, "At most this many epochs per model")
      ->check(integer_in(1, 1'000'000));
  app.add_option("--hidden", f->hidden, "Hidden size (overrides the config)")
      ->check(integer_in(1, 8192));
  app.add_option("--seed", f->seed, "Random seed of every model (default from the config: 11212)")
      ->check(integer_in(0, kMaxSeed))
      ->each([f](const std::string&) { f->seed_given = true; });
  app.add_flag("--force", f->force, "Replace existing models, table, CSV and PNG files in --out");
}

}  // namespace jl2p::cli
