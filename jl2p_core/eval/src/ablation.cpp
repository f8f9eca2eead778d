#include "jl2p/eval/ablation.hpp"

#include <sstream>

#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p::eval {

model::TrainerConfig AblationVariant::apply(model::TrainerConfig base) const {
  base.model = model::ModelKind::kJl2p;  // the rows are JL2P and its ablations
  base.schedule = schedule;
  base.curriculum = curriculum;
  base.loss = loss;
  return base;
}

const std::vector<AblationVariant>& ablation_variants() {
  using model::TrainingSchedule;
  using nn::LossKind;
  static const std::vector<AblationVariant> variants = {
      {"jl2p", "JL2P", TrainingSchedule::kJoint, true, LossKind::kSmoothL1},
      {"no_curriculum", "JL2P w/o Curriculum", TrainingSchedule::kJoint, false,
       LossKind::kSmoothL1},
      {"l2_loss", "JL2P w/o L1", TrainingSchedule::kJoint, true, LossKind::kL2},
      {"no_joint", "JL2P w/o Joint Emb.", TrainingSchedule::kSeparate, true, LossKind::kSmoothL1},
      {"lin", "Lin et al.", TrainingSchedule::kLinBaseline, false, LossKind::kL2},
  };
  return variants;
}

EvaluationReport run_ablation(const std::filesystem::path& corpus_dir,
                              const std::filesystem::path& out_dir,
                              const AblationOptions& options) {
  options.base.validate("ablation config");
  const auto& variants = ablation_variants();
  // Refuse before hours of training, not after.
  std::vector<std::filesystem::path> targets = {out_dir / "table.md"};
  for (const AblationVariant& variant : variants)
    targets.push_back(out_dir / (variant.file_stem + ".jl2pmodel"));
  for (const std::string& name : report_csv_files()) targets.push_back(out_dir / name);
  if (options.overwrite == Overwrite::kRefuse) {
    for (const auto& target : targets) {
      if (std::filesystem::exists(target)) refuse_to_overwrite(target);
    }
  }
  const EvaluationSet set = load_evaluation_set(corpus_dir, options.split, options.limit);
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) throw_system_error(out_dir, "create directory", error.value());

  EvaluationReport report = start_report(set, corpus_dir, options.command);
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const AblationVariant& variant = variants[i];
    if (options.on_variant) options.on_variant(i, variants.size(), variant);
    model::Trainer trainer(variant.apply(options.base), corpus_dir);
    std::optional<model::TrainedModel> trained = trainer.run(options.training, {}, options.stop);
    if (!trained)
      throw RuntimeError("jl2p ablate",
                         "interrupted while training " + variant.file_stem + " (no table written)");
    const std::filesystem::path path = out_dir / (variant.file_stem + ".jl2pmodel");
    trained->save(path, options.overwrite);
    ModelResult result = evaluate_model(*trained, variant.table_name, set, options.base.threads);
    result.path = path;
    report.models.push_back(std::move(result));
  }
  compute_significance(report);
  write_report_csv(report, out_dir, options.overwrite);

  std::ostringstream table;
  table << "# Table 1 on " << corpus_dir.string() << "\n\n";
  if (!options.command.empty()) table << "Made by `" << options.command << "`.\n\n";
  const model::TrainerConfig& c = options.base;
  table << "One seed (" << c.seed << ") and budget for each model: "
        << (c.time_budget_s > 0 ? format_number(c.time_budget_s) + " s of training"
                                : std::string("no time limit"))
        << ", at most " << c.max_epochs << " epochs; hidden size " << c.hidden_size << ", batch "
        << c.batch_size << ", learning rate " << format_number(c.learning_rate)
        << ", window T = " << c.window << ". Evaluated on split " << set.split << " ("
        << set.samples.size() << " samples) from each sample's first ground-truth frame.\n\n";
  table << markdown_report(report);
  write_file_atomically(out_dir / "table.md", options.overwrite,
                        [&](std::ostream& out) { out << table.str(); });
  return report;
}

}  // namespace jl2p::eval
