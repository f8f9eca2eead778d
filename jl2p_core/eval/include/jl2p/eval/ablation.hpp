// `jl2p ablate`: the paper's Table 1 on one corpus. Trains JL2P, its three ablations and the
// Lin et al. baseline with one configuration, seed and time budget each, saves them, evaluates
// them as `jl2p eval` does (significance against JL2P) and writes the table.
//
//   name            table name             schedule     curriculum  loss
//   jl2p            JL2P                   joint        on          Smooth L1
//   no_curriculum   JL2P w/o Curriculum    joint        off         Smooth L1
//   l2_loss         JL2P w/o L1            joint        on          L2
//   no_joint        JL2P w/o Joint Emb.    separate     on          Smooth L1
//   lin             Lin et al.             lin          off         L2
// Every other setting (network size, batch, learning rate, stages, seed, ...) comes from the
// base configuration, the same for all five.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "jl2p/eval/evaluate.hpp"
#include "jl2p/training/trainer.hpp"

namespace jl2p::eval {

struct AblationVariant {
  std::string file_stem;   // DIR/<file_stem>.jl2pmodel
  std::string table_name;  // the row of the table
  model::TrainingSchedule schedule = model::TrainingSchedule::kJoint;
  bool curriculum = true;
  nn::LossKind loss = nn::LossKind::kSmoothL1;

  // The base config with this variant's three switches set.
  model::TrainerConfig apply(model::TrainerConfig base) const;
};

// The five rows above, JL2P first (the reference of the t-tests).
const std::vector<AblationVariant>& ablation_variants();

struct AblationOptions {
  model::TrainerConfig base;   // time_budget_s is the budget of each model
  std::string split = "test";  // evaluated split
  std::size_t limit = 0;       // 0: every sample
  Overwrite overwrite = Overwrite::kRefuse;
  std::string command;  // the command line, written into table.md
  // Called before each model's training with (index, count, variant).
  std::function<void(std::size_t, std::size_t, const AblationVariant&)> on_variant;
  model::TrainerCallbacks training;         // passed to each Trainer::run
  const std::atomic<bool>* stop = nullptr;  // becomes true: RuntimeError after the current epoch
};

// Trains and evaluates the five models; writes DIR/<name>.jl2pmodel for each, DIR/table.md (the
// command, the setup and the Markdown tables) and the CSV files of write_report_csv. Every
// target is checked before training starts: InputError naming an existing one unless
// overwrite is kReplace.
EvaluationReport run_ablation(const std::filesystem::path& corpus_dir,
                              const std::filesystem::path& out_dir, const AblationOptions& options);

}  // namespace jl2p::eval
