// `jl2p train`: trains JL2P (or an ablation, or the Lin et al. baseline) on a corpus folder and
// writes the model file (jl2p/training/trainer.hpp, model_file.hpp).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "command_registry.hpp"
#include "interrupt.hpp"
#include "jl2p/training/trainer.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/progress.hpp"
#include "jl2p/util/stop_signal.hpp"
#include "jl2p/util/utf8.hpp"
#include "mpi_training_group.hpp"
#include "option_checks.hpp"

namespace jl2p::cli {
namespace {

struct TrainFlags {
  std::string data, config, out, checkpoint, loss, baseline, keep_decoder;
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
  if (!f.keep_decoder.empty()) line += " --keep-decoder " + f.keep_decoder;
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

struct Outputs {
  std::filesystem::path model, checkpoint;
};

Outputs outputs_of(const TrainFlags& f) {
  return {f.out, f.checkpoint.empty() ? f.out + ".ckpt" : f.checkpoint};
}

// Refuse before hours of work, not after.
void check_outputs(const TrainFlags& f, const Outputs& outputs) {
  check_output_file(outputs.model, f.force ? Overwrite::kReplace : Overwrite::kRefuse);
  check_output_file(outputs.checkpoint, Overwrite::kReplace);  // its folder exists
  if (f.resume && !std::filesystem::exists(outputs.checkpoint)) {
    throw InputError(outputs.checkpoint.string(), "no checkpoint to resume from");
  }
  if (!f.resume && std::filesystem::exists(outputs.checkpoint) && !f.force) {
    throw InputError(outputs.checkpoint.string(),
                     "a checkpoint of an earlier run exists (pass --resume to continue it, or "
                     "--force to start over)");
  }
}

// The trainer, ready to run: the flags and outputs checked (by rank 0 in a group), the corpus
// loaded and, with --resume, the checkpoint read (every rank reads it: a shared folder).
std::unique_ptr<model::Trainer> prepare_trainer(const TrainFlags& f, const Outputs& outputs,
                                                model::DataParallelGroup* group) {
  if (!f.keep_decoder.empty() && f.resume)
    throw InputError("--keep-decoder", "cannot be combined with --resume");
  const model::TrainerConfig config = config_of(f);
  if (group == nullptr || group->rank() == 0) check_outputs(f, outputs);
  // Read before the corpus, so a bad file is named before minutes of loading.
  std::optional<model::TrainedModel> kept;
  if (!f.keep_decoder.empty()) kept = model::TrainedModel::load(f.keep_decoder);
  auto trainer = std::make_unique<model::Trainer>(config, f.data);
  trainer->share_work_with(group);
  if (kept) trainer->keep_decoder(*kept, f.keep_decoder);
  if (f.resume) trainer->resume(outputs.checkpoint);
  return trainer;
}

std::vector<std::string> split_on(const std::string& text, const std::string& separator) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end - begin));
    if (end == std::string::npos) return parts;
    begin = end + separator.size();
  }
}

// What differs between rank 0's trainer fingerprint and another rank's (model::Trainer::
// fingerprint: "config: k v, ...; corpus: ...; state: ..."), naming the first item that does.
std::string first_difference(const std::string& ours, const std::string& theirs) {
  const std::vector<std::string> a = split_on(ours, "; "), b = split_on(theirs, "; ");
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i] == b[i]) continue;
    const std::string section = a[i].substr(0, a[i].find(": "));
    const std::vector<std::string> x = split_on(a[i].substr(section.size() + 2), ", ");
    const std::vector<std::string> y = split_on(b[i].substr(b[i].find(": ") + 2), ", ");
    std::size_t k = 0;
    while (k + 1 < std::min(x.size(), y.size()) && x[k] == y[k]) ++k;
    const std::string what =
        section == "config"    ? "training config (give every rank the same flags and config file)"
        : section == "corpus"  ? "corpus (give every rank the same corpus)"
        : section == "kernels" ? "kernel set (ranks on different CPUs sum in different orders: "
                                 "set JL2P_KERNELS to one that every rank's CPU runs)"
                               : "training state (resume every rank from the same checkpoint, or "
                                 "none)";
    return "its " + what + " differs from rank 0's: rank 0 '" + x[k] + "', this rank '" + y[k] +
           "'";
  }
  return "its training differs from rank 0's";
}

// Every rank's start-up, agreed before any work: a rank that failed, or that would train
// another config or corpus than rank 0, ends every rank (rank 0 names it).
std::unique_ptr<model::Trainer> prepare_trainer_in_group(const TrainFlags& f,
                                                         const Outputs& outputs,
                                                         model::DataParallelGroup& group) {
  std::unique_ptr<model::Trainer> trainer;
  std::string report;
  ExitCode code = ExitCode::kOk;
  try {
    trainer = prepare_trainer(f, outputs, &group);
    report = trainer->fingerprint();
  } catch (const Error& e) {
    code = e.exit_code();
    report = e.what();
  } catch (const std::exception& e) {  // a filesystem error, say: still every rank's to hear
    code = ExitCode::kRuntimeFailure;
    report = std::string("internal error: ") + e.what();
  }
  const double mine = static_cast<double>(code);
  const std::vector<double> codes = group.all_gather(std::span<const double>(&mine, 1));
  const std::vector<std::string> reports = group.all_gather_strings(report);
  const bool here = group.rank() == 0;
  for (std::size_t r = 0; r < codes.size(); ++r) {
    if (codes[r] != 0) {
      throw GroupError(static_cast<ExitCode>(static_cast<int>(codes[r])),
                       "rank " + std::to_string(r) + ": " + reports[r], here);
    }
  }
  for (std::size_t r = 1; r < reports.size(); ++r) {
    if (reports[r] != reports[0]) {
      throw GroupError(
          ExitCode::kBadInput,
          "rank " + std::to_string(r) + ": " + first_difference(reports[0], reports[r]), here);
    }
  }
  return trainer;
}

void train(const TrainFlags& f, model::DataParallelGroup* group) {
  const Outputs outputs = outputs_of(f);
  const std::unique_ptr<model::Trainer> trainer = group != nullptr
                                                      ? prepare_trainer_in_group(f, outputs, *group)
                                                      : prepare_trainer(f, outputs, nullptr);
  const bool writes = group == nullptr || group->rank() == 0;
  if (f.resume) {
    log_info("resumed from ", outputs.checkpoint.string(), " after epoch ",
             trainer->history().size());
  }
  // One bar per epoch: samples done (a resumed epoch starts part-way), samples/s, stage T,
  // running train loss and the last validation loss. Only the writing rank shows it.
  std::unique_ptr<ProgressBar> bar;
  std::int64_t shown = 0;
  double last_validation = NAN;
  model::TrainerCallbacks callbacks;
  if (writes) {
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
  }
  const StopScope signals;
  std::optional<model::TrainedModel> trained =
      trainer->run(callbacks, outputs.checkpoint, &stop_flag());
  if (bar) bar->finish();
  if (!trained) {  // a signal stopped it: exit 130, as the README promises for Ctrl-C
    const std::string what = "the state is in " + outputs.checkpoint.string() +
                             " (continue with the same command and --resume)";
    if (group != nullptr) {
      throw GroupError(ExitCode::kInterrupted, "interrupted: " + what, writes);
    }
    throw_interrupted(what);
  }
  if (group != nullptr && writes) {
    double seconds = 0;
    for (const model::EpochReport& r : trainer->history()) seconds += r.seconds;
    log_info("data-parallel: ", group->size(), " ranks x ", trainer->config().threads,
             " threads; summing the gradients took ", format_number(group->communication_seconds()),
             " s of ", format_number(seconds), " s (rank 0)");
  }
  if (!writes) return;
  nlohmann::json info = nlohmann::json::parse(trained->training_json);
  info["command"] = command_line_of(f);
  if (group != nullptr) info["ranks"] = group->size();
  trained->training_json = info.dump();
  trained->save(outputs.model, f.force ? Overwrite::kReplace : Overwrite::kRefuse);
  std::filesystem::remove(outputs.checkpoint);
  log_info("wrote ", outputs.model.string(), " (", trainer->history().size(), " epochs, ",
           trained->trainable_parameter_count(), " weights)");
}

void run_training(const TrainFlags& f) {
  const std::unique_ptr<model::DataParallelGroup> group = join_training_job();
  if (group == nullptr) return train(f, nullptr);
  if (group->rank() != 0) set_log_level(LogLevel::kOff);  // rank 0 speaks for the job
  try {
    train(f, group.get());
  } catch (const GroupError& e) {
    // Every rank met it: rank 0 prints it, and no rank ends before that line is out (mpirun
    // ends the job when the first rank exits non-zero). The exit is settled first: mpirun's
    // kill of the job, which may reach this rank after its line, keeps the code and adds no line.
    settle_exit_code(static_cast<int>(e.exit_code()));
    if (group->rank() == 0) std::cerr << "jl2p: error: " << printable(e.what()) << std::endl;
    group->any(false);
    throw GroupError(e.exit_code(), e.what(), false);
  } catch (const Error& e) {
    // This rank's alone (a write error, say): the others would wait for it forever.
    settle_exit_code(static_cast<int>(e.exit_code()));
    std::cerr << "jl2p: error: rank " << group->rank() << ": " << printable(e.what()) << "\n";
    abort_training_job(*group, static_cast<int>(e.exit_code()));
    throw;
  } catch (const std::exception& e) {
    std::cerr << "jl2p: error: rank " << group->rank()
              << ": internal error: " << printable(e.what()) << "\n";
    abort_training_job(*group, static_cast<int>(ExitCode::kRuntimeFailure));
    throw;
  }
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
  app.add_option("--keep-decoder", f->keep_decoder,
                 "Plan model (.jl2pmodel) whose decoder to keep: trains only the parser, tables "
                 "and refusal, on a corpus of the same motions (its sentences may differ)");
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
      ->check(integer_in(1, 256));
  app.add_option("--max-epochs", f->max_epochs, "Stop after this many epochs in all")
      ->check(integer_in(1, 1'000'000));
  app.add_option("--budget-seconds", f->budget_s,
                 "Stop after this much training time, seconds (best weights kept)")
      ->check(number_in(0.0, kMaxTrainingSeconds, "s"));
  app.add_option("--hidden", f->hidden, "Hidden size (overrides the config)")
      ->check(integer_in(1, 8192));
  app.add_option("--max-samples", f->max_samples,
                 "Use only the first N training samples (quick runs)")
      ->check(integer_in(0, kMaxSentences));
  app.add_option("--seed", f->seed, "Seed of the initial weights, shuffles and coin flips")
      ->check(integer_in(0, kMaxSeed))
      ->each([f](const std::string&) { f->seed_given = true; });
}

}  // namespace jl2p::cli
