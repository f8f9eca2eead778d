// `jl2p train`: trains JL2P (or an ablation, or the Lin et al. baseline) on a corpus folder and
// writes the model file (jl2p/model/trainer.hpp, model_file.hpp).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command_registry.hpp"
#include "interrupt.hpp"
#include "jl2p/model/trainer.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/progress.hpp"

namespace jl2p::cli {
namespace {

struct TrainFlags {
  std::string data, config, out, checkpoint, loss, baseline;
  bool force = false, resume = false, no_curriculum = false, no_joint = false;
  int threads = 0, max_epochs = 0;
  double budget_s = -1;
  std::int64_t hidden = 0, max_samples = -1;
  std::uint64_t seed = 0;
  bool seed_given = false;
};

// The flags as a command line, kept in the model file so a model says how it was made.
std::string command_line_of(const TrainFlags& f) {
  std::string line = "jl2p train --data " + f.data + " --out " + f.out;
  if (!f.config.empty()) line += " --config " + f.config;
  if (f.no_curriculum) line += " --no-curriculum";
  if (!f.loss.empty()) line += " --loss " + f.loss;
  if (f.no_joint) line += " --no-joint";
  if (!f.baseline.empty()) line += " --baseline " + f.baseline;
  if (f.threads > 0) line += " --threads " + std::to_string(f.threads);
  if (f.max_epochs > 0) line += " --max-epochs " + std::to_string(f.max_epochs);
  if (f.budget_s >= 0) line += " --budget-seconds " + format_number(f.budget_s);
  if (f.hidden > 0) line += " --hidden " + std::to_string(f.hidden);
  if (f.max_samples >= 0) line += " --max-samples " + std::to_string(f.max_samples);
  if (f.seed_given) line += " --seed " + std::to_string(f.seed);
  return line;
}

model::TrainerConfig config_of(const TrainFlags& f) {
  model::TrainerConfig c =
      f.config.empty() ? model::TrainerConfig{} : model::TrainerConfig::load_yaml(f.config);
  if (f.no_curriculum) c.curriculum = false;
  if (f.loss == "l2") c.loss = nn::LossKind::kL2;
  if (f.loss == "smooth_l1") c.loss = nn::LossKind::kSmoothL1;
  if (f.no_joint && f.baseline == "lin")
    throw InputError("--no-joint", "cannot be combined with --baseline lin");
  if (f.no_joint) c.schedule = model::TrainingSchedule::kSeparate;
  if (f.baseline == "lin") c.schedule = model::TrainingSchedule::kLinBaseline;
  if (f.threads > 0) c.threads = f.threads;
  if (f.max_epochs > 0) c.max_epochs = f.max_epochs;
  if (f.budget_s >= 0) c.time_budget_s = f.budget_s;
  if (f.hidden > 0) c.hidden_size = f.hidden;
  if (f.max_samples >= 0) c.max_train_samples = f.max_samples;
  if (f.seed_given) c.seed = f.seed;
  c.validate("jl2p train");
  return c;
}

std::string epoch_line(const model::EpochReport& r) {
  std::ostringstream line;
  line << std::fixed << "epoch " << r.epoch << "  " << r.phase << "  T " << r.stage_frames
       << "  train " << std::setprecision(3) << r.train_loss << "  val " << r.validation_loss
       << "  |grad| " << std::setprecision(2) << r.gradient_norm_mean << " (max "
       << r.gradient_norm_max << ")"
       << "  " << std::setprecision(0) << r.samples_per_s << " samples/s  " << std::setprecision(1)
       << r.seconds << " s  lr " << std::setprecision(6) << r.learning_rate
       << (r.stage_ended ? "  (stage end: best weights restored)" : "");
  return line.str();
}

void run_training(const TrainFlags& f) {
  const model::TrainerConfig config = config_of(f);
  const std::filesystem::path out = f.out;
  const std::filesystem::path checkpoint =
      std::filesystem::path(f.checkpoint.empty() ? f.out + ".ckpt" : f.checkpoint);
  // Refuse before hours of work, not after.
  check_output_file(out, f.force ? Overwrite::kReplace : Overwrite::kRefuse);
  check_output_file(checkpoint, Overwrite::kReplace);  // its folder exists
  if (f.resume && !std::filesystem::exists(checkpoint)) {
    throw InputError(checkpoint.string(), "no checkpoint to resume from");
  }
  if (!f.resume && std::filesystem::exists(checkpoint) && !f.force) {
    throw InputError(checkpoint.string(),
                     "a checkpoint of an earlier run exists (pass --resume to continue it, or "
                     "--force to start over)");
  }
  model::Trainer trainer(config, f.data);
  if (f.resume) {
    trainer.resume(checkpoint);
    log_info("resumed from ", checkpoint.string(), " after epoch ", trainer.history().size());
  }
  // One bar per epoch: samples done (a resumed epoch starts part-way), samples/s, stage T,
  // running train loss and the last validation loss.
  std::unique_ptr<ProgressBar> bar;
  std::int64_t shown = 0;
  double last_validation = NAN;
  model::TrainerCallbacks callbacks;
  callbacks.on_batch = [&](const model::BatchProgress& p) {
    if (!bar) {
      bar = std::make_unique<ProgressBar>("epoch " + std::to_string(p.epoch),
                                          static_cast<std::size_t>(p.samples_total));
      shown = p.samples_done;  // counted from here, so a resumed epoch's rate is right
    }
    std::ostringstream status;
    status << "T " << p.stage_frames << "  train " << std::fixed << std::setprecision(3)
           << p.train_loss;
    if (!std::isnan(last_validation)) status << "  val " << last_validation;
    bar->set_status(status.str());
    bar->advance(static_cast<std::size_t>(p.samples_done - shown));
    shown = p.samples_done;
  };
  callbacks.on_epoch = [&](const model::EpochReport& r) {
    if (bar) bar->finish();
    bar.reset();
    last_validation = r.validation_loss;
    log_info(epoch_line(r));
  };
  StopOnSignal signals;
  std::optional<model::TrainedModel> trained =
      trainer.run(callbacks, checkpoint, &StopOnSignal::flag());
  if (bar) bar->finish();
  if (!trained) {
    throw RuntimeError("jl2p train", "interrupted; the state is in " + checkpoint.string() +
                                         " (continue with the same command and --resume)");
  }
  nlohmann::json info = nlohmann::json::parse(trained->training_json);
  info["command"] = command_line_of(f);
  trained->training_json = info.dump();
  trained->save(out, f.force ? Overwrite::kReplace : Overwrite::kRefuse);
  std::filesystem::remove(checkpoint);
  log_info("wrote ", out.string(), " (", trainer.history().size(), " epochs, ",
           trained->trainable_parameter_count(), " weights)");
}

}  // namespace

void register_train_command(CommandRegistry& registry) {
  auto f = std::make_shared<TrainFlags>();
  CLI::App& app = registry.add(
      "train",
      "Train a JL2P model (or an ablation / the Lin et al. baseline), or with a config of model: "
      "sequence the sequence model, on a corpus",
      [f] { run_training(*f); });
  app.add_option("--data", f->data, "Corpus folder (jl2p data synth / import-kit)")->required();
  app.add_option("--config", f->config,
                 "Training settings YAML (config/train/*.yaml); flags below override it");
  app.add_option("--out", f->out, "Model file to write (.jl2pmodel)")->required();
  app.add_flag("--force", f->force,
               "Replace an existing model file or start over an existing checkpoint");
  app.add_option("--checkpoint", f->checkpoint,
                 "Checkpoint file, written every epoch and on Ctrl-C (default OUT.ckpt)");
  app.add_flag("--resume", f->resume, "Continue from the checkpoint");
  app.add_flag("--no-curriculum", f->no_curriculum,
               "Ablation: train at the full window length from the start");
  app.add_option("--loss", f->loss, "smooth_l1 (default) or l2 (ablation)")
      ->check(CLI::IsMember({"smooth_l1", "l2"}));
  app.add_flag("--no-joint", f->no_joint,
               "Ablation: the autoencoder loss first, then the cross-modal loss");
  app.add_option("--baseline", f->baseline,
                 "lin: Lin et al. (pose autoencoder first, language regressed onto it)")
      ->check(CLI::IsMember({"lin"}));
  app.add_option("--threads", f->threads, "Threads over the batch (default from the config: 2)")
      ->check(CLI::Range(1, 256));
  app.add_option("--max-epochs", f->max_epochs, "Stop after this many epochs in all")
      ->check(CLI::PositiveNumber);
  app.add_option("--budget-seconds", f->budget_s,
                 "Stop after this much training time (best weights kept)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--hidden", f->hidden, "Hidden size (overrides the config)")
      ->check(CLI::Range(1, 8192));
  app.add_option("--max-samples", f->max_samples,
                 "Use only the first N training samples (quick runs)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", f->seed, "Seed of the initial weights, shuffles and coin flips")
      ->each([f](const std::string&) { f->seed_given = true; });
}

}  // namespace jl2p::cli
