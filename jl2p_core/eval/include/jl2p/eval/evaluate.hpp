// `jl2p eval`: trained models on a corpus split, measured as in the paper's Table 1 and
// Figs. 6-7, plus command following (see metrics.hpp, t_test.hpp, command_following.hpp).
//
// Samples: every sentence of the split, paired with its whole motion (as the trainer pairs
// them), in the split file's order. For each sample the model decodes from the sentence,
// starting at the ground truth's first frame (normalised with the model's normaliser, as the
// authors evaluate), for as many frames as the ground truth has, in windows of the model's T.
// Both feature sequences go through features_to_motion, so both start with the root above the
// origin facing +Z, in mm, at the corpus frame rate; frame k is compared with frame k.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/data/dataset.hpp"
#include "jl2p/eval/command_following.hpp"
#include "jl2p/eval/metrics.hpp"
#include "jl2p/eval/t_test.hpp"
#include "jl2p/model/model_file.hpp"
#include "jl2p/model/motion_plan.hpp"
#include "jl2p/motion/motion.hpp"
#include "jl2p/training/parser_training.hpp"

namespace jl2p::eval {

struct EvaluationSample {
  std::size_t sentence = 0;  // index in the split file's sentences
  std::size_t motion = 0;    // index into EvaluationSet::truths
  std::string text;
};

struct EvaluationSet {
  std::string split;           // "test", "test_compositional", ...
  std::filesystem::path file;  // the dataset file read
  double fps = 12.5;
  std::vector<FeatureMatrix> truth_features;     // per motion, frames x 68 (not normalised)
  std::vector<Motion> truths;                    // per motion, features_to_motion of the above
  std::vector<std::optional<Meaning>> meanings;  // per motion
  std::vector<EvaluationSample> samples;
};

// The dataset file of a split: "test" -> DIR/test.jl2pds, "compositional" (or
// "test_compositional") -> DIR/test_compositional.jl2pds, any other name -> DIR/NAME.jl2pds.
std::filesystem::path split_file(const std::filesystem::path& corpus_dir, const std::string& split);

// Reads a split for evaluation; `limit` > 0 keeps the first `limit` samples. InputError naming
// the file if it is missing or damaged, or has no sentence.
EvaluationSet load_evaluation_set(const std::filesystem::path& corpus_dir, const std::string& split,
                                  std::size_t limit);

// One sample's command-following verdict, for the per-sample listing.
struct SampleVerdict {
  std::size_t sample = 0;  // index into EvaluationSet::samples
  bool satisfied = false;
  std::string reason;        // what failed (empty when satisfied)
  double seconds = 0;        // the motion judged: frames / fps (for --robot, the robot's motion)
  double truth_seconds = 0;  // the sample's ground truth: frames / fps
};

// A robot that shows each generated motion: the robot's motion seen as a person
// (jl2p/eval/robot_view.hpp; retargeting lives above this library, so `jl2p eval --robot`
// passes it in). `show` is called from several threads at once, with a plan model's plan of the
// motion (null for other models).
struct RobotView {
  std::string name;
  std::function<Motion(const Motion& generated, const model::MotionPlan* plan)> show;
  std::function<bool(const Meaning&)> can_show;  // the samples judged on the robot
  ShownParts shown;  // what of a person the robot's motion shows (robot_shown_parts)
};

// Command following of a model's motions shown on a robot, beside the model's own on the same
// samples (those the robot can show).
struct RobotFollowing {
  std::string robot;
  CommandFollowing on_robot;
  CommandFollowing model;
  std::vector<SampleVerdict> verdicts;  // the robot's, per sample it can show, in sample order
};

struct ModelResult {
  std::string name;            // shown in tables ("jl2p", "JL2P w/o L1", ...)
  std::filesystem::path path;  // the model file, if any
  PositionErrors errors;
  CommandFollowing following;           // samples with a meaning only
  std::vector<SampleVerdict> verdicts;  // per sample with a meaning, in sample order
  std::size_t unknown_words = 0;  // words of the split's sentences missing from the vocabulary
  std::optional<RobotFollowing> robot;  // with a RobotView
  // A plan model: how its parser read the sentences with a meaning (against the labels), and
  // how many of them it refused (its motion for a refused one is still judged).
  std::optional<model::ParseAccuracy> parse;
  std::size_t refused = 0;
};

// How long a sequence model's command is planned (a JL2P model has no duration of its own and
// always decodes the ground truth's length):
//   kPredicted  the model's own prediction, clamped to its trained range, as a user gets it;
//   kTruth      the ground truth's duration: an oracle that tells the duration head's errors
//               from the rest of the model's.
enum class DurationSource { kPredicted, kTruth };
// "predicted" and "truth", for command-line options.
const std::map<std::string, DurationSource>& duration_source_names();

// Generates every sample of `set` with `model` on `threads` threads, in batches of samples of
// similar length. The result does not depend on the thread count; another sample set (--limit)
// batches differently, which changes results only by float32 rounding. InputError if the
// model's frame rate is not the split's.
ModelResult evaluate_model(const model::TrainedModel& model, std::string name,
                           const EvaluationSet& set, int threads = 2,
                           const RobotView* robot = nullptr,
                           DurationSource durations = DurationSource::kPredicted);

// The reference that does nothing: every sample's first ground-truth frame held for the whole
// motion (named "first frame held"). A model worth its training beats it.
ModelResult evaluate_first_frame_held(const EvaluationSet& set);

// Command following of the ground-truth motions themselves: the checker's ceiling.
CommandFollowing ground_truth_following(const EvaluationSet& set);

// Everything `jl2p eval` reports about models on one split.
struct EvaluationReport {
  std::string split;
  std::filesystem::path corpus;
  std::size_t samples = 0;
  double fps = 12.5;
  std::vector<std::string> sentences;  // per sample, as EvaluationSet::samples
  std::vector<ModelResult> models;     // the first is the reference of the t-tests
  CommandFollowing ground_truth;
  std::vector<std::optional<PairedTTest>> tests;  // per model: per-sample mean APE vs the first
                                                  // (nothing for the first, or < 2 samples)
  std::string command;                            // the command line that made it, for provenance
};

// A report of `set` with no model yet: split, corpus, sample count, fps, sentences, the
// ground truth's command following and the command line.
EvaluationReport start_report(const EvaluationSet& set, const std::filesystem::path& corpus_dir,
                              std::string command);

// Fills report.tests from report.models.
void compute_significance(EvaluationReport& report);

// The Markdown tables: APE (Table 1 layout, significance marks on Mean), PCK at 35, 40, ...,
// 55 mm, and command following (ground truth first).
std::string markdown_report(const EvaluationReport& report);

// The CSV files of every number in `dir` (created if missing): ape.csv, ape_per_joint.csv,
// pck.csv, ape_over_time.csv, per_sample_ape.csv, t_test.csv, command_following.csv, and
// command_following_per_sample.tsv (model, sample, passed, sentence, reason; tab-separated
// because sentences and reasons contain commas). Every
// existing target is checked before the first is written (InputError naming it unless
// `overwrite` is kReplace); each file is written atomically. Returns the files written.
std::vector<std::filesystem::path> write_report_csv(const EvaluationReport& report,
                                                    const std::filesystem::path& dir,
                                                    Overwrite overwrite);
// The names write_report_csv writes.
const std::vector<std::string>& report_csv_files();

}  // namespace jl2p::eval
