#include "jl2p/eval/evaluate.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <mutex>
#include <numeric>
#include <thread>

#include "jl2p/data/corpus_files.hpp"
#include "jl2p/model/generate.hpp"
#include "jl2p/model/text_to_motion.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/log.hpp"

namespace jl2p::eval {
namespace {

// Samples generated together (one decoder batch); sorted by length so a batch's frame count,
// its longest sample's, is close to every member's.
constexpr std::size_t kBatchSize = 32;

// Judges `motion` against `meaning`, tallies it in `following` and lists it in `verdicts`.
void add_verdict(CommandFollowing& following, std::vector<SampleVerdict>& verdicts,
                 std::size_t sample, const Motion& motion, const Motion& truth,
                 const Meaning& meaning, const ShownParts& shown = {}) {
  MeaningVerdict verdict = following.add(motion, meaning, shown);
  // Durations as frames / fps, the way commands are planned (frames_for_seconds).
  const auto seconds = [](const Motion& m) { return m.frame_count() / m.fps(); };
  verdicts.push_back(
      {sample, verdict.satisfied, std::move(verdict.reason), seconds(motion), seconds(truth)});
}

// The samples with a meaning the robot can show, each generated motion shown on the robot (on
// `threads` threads, each taking every threads-th sample; with a plan model's `plans`, one per
// sample), then tallied in sample order.
RobotFollowing robot_following(const RobotView& robot, const EvaluationSet& set,
                               const std::vector<Motion>& generated, int threads,
                               const std::vector<model::MotionPlan>& plans = {}) {
  std::vector<std::size_t> shown_samples;
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const auto& meaning = set.meanings[set.samples[i].motion];
    if (meaning && robot.can_show(*meaning)) shown_samples.push_back(i);
  }
  std::vector<Motion> shown(shown_samples.size());
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto count = static_cast<std::size_t>(std::max(1, threads));
  const auto work = [&](std::size_t first) {
    try {
      for (std::size_t k = first; k < shown_samples.size(); k += count)
        shown[k] = robot.show(generated[shown_samples[k]],
                              plans.empty() ? nullptr : &plans[shown_samples[k]]);
    } catch (...) {
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < count; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
  RobotFollowing out;
  out.robot = robot.name;
  for (std::size_t k = 0; k < shown_samples.size(); ++k) {
    const EvaluationSample& sample = set.samples[shown_samples[k]];
    const Meaning& meaning = *set.meanings[sample.motion];
    add_verdict(out.on_robot, out.verdicts, shown_samples[k], shown[k], set.truths[sample.motion],
                meaning, robot.shown);
    out.model.add(generated[shown_samples[k]], meaning);
  }
  return out;
}

}  // namespace

std::filesystem::path split_file(const std::filesystem::path& corpus_dir,
                                 const std::string& split) {
  const std::string name = split == "compositional" ? "test_compositional" : split;
  return read_corpus_manifest(corpus_dir).split_file(name);
}

EvaluationSet load_evaluation_set(const std::filesystem::path& corpus_dir, const std::string& split,
                                  std::size_t limit) {
  EvaluationSet set;
  const CorpusManifest manifest = read_corpus_manifest(corpus_dir);
  const std::string name = split == "compositional" ? "test_compositional" : split;
  set.file = manifest.split_file(name);
  if (!std::filesystem::exists(set.file)) {
    throw InputError(set.file.string(),
                     "no such split file (is " + corpus_dir.string() +
                         " a corpus folder from `jl2p data synth` or an import, with split '" +
                         split + "'?)");
  }
  const DatasetSplit data = manifest.load_split(name);
  set.split = data.name;
  set.fps = data.fps;
  for (std::size_t m = 0; m < data.motions.size(); ++m) {
    set.truth_features.push_back(data.motion_features(m).cast<double>());
    set.truths.push_back(features_to_motion(set.truth_features.back(), data.fps));
    set.meanings.push_back(data.motions[m].meaning);
  }
  for (std::size_t s = 0; s < data.sentences.size(); ++s) {
    if (limit > 0 && set.samples.size() >= limit) break;
    set.samples.push_back({s, data.sentences[s].motion, data.sentences[s].text});
  }
  if (set.samples.empty())
    throw InputError(set.file.string(), "the split has no sentence to evaluate");
  return set;
}

const std::map<std::string, DurationSource>& duration_source_names() {
  static const std::map<std::string, DurationSource> names = {
      {"predicted", DurationSource::kPredicted}, {"truth", DurationSource::kTruth}};
  return names;
}

namespace {

// Runs work() on `threads` threads (this one among them), then rethrows the failure a worker
// stored, if any.
void run_workers(int threads, const std::function<void()>& work,
                 const std::exception_ptr& failure) {
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

// The position errors of each sample's `generated` motion against its ground truth, and the
// command-following verdict of its `judged` one.
void tally_samples(ModelResult& result, const EvaluationSet& set,
                   const std::vector<Motion>& generated, const std::vector<Motion>& judged) {
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const EvaluationSample& sample = set.samples[i];
    const Motion& truth = set.truths[sample.motion];
    result.errors.add(truth, generated[i],
                      set.file.string() + ": sentence " + std::to_string(sample.sentence));
    if (set.meanings[sample.motion])
      add_verdict(result.following, result.verdicts, i, judged[i], truth,
                  *set.meanings[sample.motion]);
  }
}

// A plan model: each sentence read and planned, its plan decoded from the ground truth's first
// frame for as long as the plan says (the ground truth's length with kTruth), the position
// errors on the ground truth's frames.
ModelResult evaluate_plan_model(const model::TrainedModel& model, ModelResult result,
                                const EvaluationSet& set, int threads, const RobotView* robot,
                                DurationSource durations) {
  std::vector<std::string> texts, names;
  for (const EvaluationSample& sample : set.samples) {
    texts.push_back(sample.text);
    names.push_back(set.file.string() + ": sentence " + std::to_string(sample.sentence));
  }
  const std::vector<model::CommandUnderstanding> understood =
      model::understand_commands(model, texts, names);
  std::vector<model::MotionPlan> plans;
  model::ParseAccuracy parse;
  for (std::size_t i = 0; i < understood.size(); ++i) {
    const model::CommandUnderstanding& u = understood[i];
    result.unknown_words += u.parsed.unknown_words.size();
    const auto& meaning = set.meanings[set.samples[i].motion];
    if (meaning) {
      model::add_to_accuracy(parse, u.parsed.meaning, *meaning);
      result.refused += u.refused();
    }
    model::MotionPlan plan = model::plan_or_stand(u, model.plan_tables, names[i]);
    if (durations == DurationSource::kTruth) {
      plan =
          model::plan_scaled_to(plan, set.truths[set.samples[i].motion].frame_count() / model.fps);
    }
    plans.push_back(std::move(plan));
  }
  result.parse = parse;
  std::vector<Motion> generated(set.samples.size()), commanded(set.samples.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    model::InferenceWorkspace workspace;
    try {
      for (std::size_t i = next++; i < set.samples.size(); i = next++) {
        const EvaluationSample& sample = set.samples[i];
        const FeatureMatrix first =
            model.normaliser.normalise(set.truth_features[sample.motion].topRows(1));
        const Eigen::VectorXf first_frame = first.row(0).transpose().cast<float>();
        const model::Index planned = model::frames_for_seconds(plans[i].duration_s, model.fps);
        const model::Index truth = set.truths[sample.motion].frame_count();
        const model::Matrix<float> features =
            model::plan_features(model, plans[i], first_frame, std::max(planned, truth), workspace);
        generated[i] = model::motion_from_model_features(model, features.leftCols(truth));
        commanded[i] = model::motion_from_model_features(model, features.leftCols(planned));
      }
    } catch (...) {
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = set.samples.size();
    }
  };
  run_workers(threads, work, failure);
  tally_samples(result, set, generated, commanded);
  if (robot != nullptr) result.robot = robot_following(*robot, set, commanded, threads, plans);
  return result;
}

// The frame count of sample i's ground truth.
int truth_frames(const EvaluationSet& set, std::size_t i) {
  return set.truths[set.samples[i].motion].frame_count();
}

// Each sample's token ids in the model's vocabulary (the split's own ids belong to its corpus);
// adds the words it does not know to `unknown_words`.
std::vector<model::Sentence> model_sentences(const model::TrainedModel& model,
                                             const EvaluationSet& set, std::size_t& unknown_words) {
  std::vector<model::Sentence> sentences;
  sentences.reserve(set.samples.size());
  for (const EvaluationSample& sample : set.samples) {
    const std::string where = set.file.string() + ": sentence " + std::to_string(sample.sentence);
    model::SentenceTokens tokens = model::encode_sentence(model, sample.text, where);
    unknown_words += tokens.unknown_words.size();
    sentences.push_back(std::move(tokens.ids));
  }
  return sentences;
}

// The samples, shortest ground truth first (ties in sample order).
std::vector<std::size_t> samples_by_length(const EvaluationSet& set) {
  std::vector<std::size_t> order(set.samples.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return truth_frames(set, a) < truth_frames(set, b);
  });
  return order;
}

// A JL2P or sequence model's motions for the samples, made in batches of kBatchSize samples of
// `order` (each batch, on whichever thread takes it, writes only its own samples).
struct BatchGeneration {
  const model::TrainedModel& model;
  const EvaluationSet& set;
  DurationSource durations;
  std::vector<model::Sentence> sentences;  // per sample, in the model's vocabulary
  std::vector<std::size_t> order;          // samples by length
  // A sequence model plans each command over its own predicted duration (clamped to what it
  // was trained on): its motion for command following is that long, as a user gets it; for the
  // position errors it is cut or held to the ground truth's length.
  bool plans_duration = false;
  std::vector<double> planned_s;  // per sample, seconds (sequence models)
  std::vector<Motion> generated;  // per sample, as long as its ground truth
  std::vector<Motion> commanded;  // per sample, as long as planned (sequence models)

  std::size_t planned_frames(std::size_t i) const {
    return static_cast<std::size_t>(model::frames_for_seconds(planned_s[i], model.fps));
  }

  // Samples begin..end of the order: their first frames, their motions.
  void generate(std::size_t begin, std::size_t end, model::InferenceWorkspace& workspace) {
    std::vector<model::Sentence> batch_sentences;
    model::Matrix<float> first_frames(kFeatureDim, static_cast<Eigen::Index>(end - begin));
    for (std::size_t i = begin; i < end; ++i) {
      const EvaluationSample& sample = set.samples[order[i]];
      batch_sentences.push_back(sentences[order[i]]);
      const FeatureMatrix first =
          model.normaliser.normalise(set.truth_features[sample.motion].topRows(1));
      first_frames.col(static_cast<Eigen::Index>(i - begin)) =
          first.row(0).transpose().cast<float>();
    }
    std::size_t longest = truth_frames(set, order[end - 1]);
    const std::vector<double> batch_plans =
        plan_durations(begin, end, batch_sentences, workspace, longest);
    const std::vector<model::Matrix<float>> features =
        model::model_features(model, batch_sentences, first_frames,
                              static_cast<model::Index>(longest), batch_plans, workspace);
    for (std::size_t i = begin; i < end; ++i) {
      // Decoding is causal: the first frames of a longer generation are the shorter one's.
      const model::Matrix<float>& all = features[i - begin];
      generated[order[i]] = model::motion_from_model_features(
          model, all.leftCols(static_cast<model::Index>(truth_frames(set, order[i]))));
      if (plans_duration) {
        commanded[order[i]] = model::motion_from_model_features(
            model, all.leftCols(static_cast<model::Index>(planned_frames(order[i]))));
      }
    }
  }

  // With a sequence model, the planned durations (s) of samples begin..end of the order (the
  // ground truth's with kTruth, else predicted and clamped to the trained range), noted in
  // planned_s, `longest` raised to the longest planned frame count; empty for other models.
  std::vector<double> plan_durations(std::size_t begin, std::size_t end,
                                     const std::vector<model::Sentence>& batch_sentences,
                                     model::InferenceWorkspace& workspace, std::size_t& longest) {
    std::vector<double> batch_plans;
    if (!plans_duration) return batch_plans;
    batch_plans = durations == DurationSource::kTruth
                      ? std::vector<double>(end - begin)
                      : model::predict_durations(model, batch_sentences, workspace);
    for (std::size_t i = begin; i < end; ++i) {
      double& plan = batch_plans[i - begin];
      plan = durations == DurationSource::kTruth
                 ? static_cast<double>(truth_frames(set, order[i])) / model.fps
                 : std::clamp(plan, model.min_duration_s, model.max_duration_s);
      planned_s[order[i]] = plan;
      longest = std::max(longest, planned_frames(order[i]));
    }
    return batch_plans;
  }
};

}  // namespace

ModelResult evaluate_model(const model::TrainedModel& model, std::string name,
                           const EvaluationSet& set, int threads, const RobotView* robot,
                           DurationSource durations) {
  ModelResult result;
  result.name = std::move(name);
  if (model.fps != set.fps) {
    throw InputError(result.name, "the model makes motion at " + format_number(model.fps) +
                                      " fps, the split " + set.file.string() + " is at " +
                                      format_number(set.fps) + " fps");
  }
  if (model.kind == model::ModelKind::kPlan)
    return evaluate_plan_model(model, std::move(result), set, threads, robot, durations);
  std::vector<model::Sentence> sentences = model_sentences(model, set, result.unknown_words);
  std::vector<std::size_t> order = samples_by_length(set);
  const bool plans_duration = model.kind == model::ModelKind::kSequence;
  BatchGeneration generation{model,
                             set,
                             durations,
                             std::move(sentences),
                             std::move(order),
                             plans_duration,
                             std::vector<double>(set.samples.size(), 0.0),
                             std::vector<Motion>(set.samples.size()),
                             std::vector<Motion>(plans_duration ? set.samples.size() : 0)};
  std::atomic<std::size_t> next_batch{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const std::size_t samples = generation.order.size();
  const std::size_t batches = (samples + kBatchSize - 1) / kBatchSize;
  auto work = [&] {
    model::InferenceWorkspace workspace;
    try {
      for (std::size_t b = next_batch++; b < batches; b = next_batch++) {
        const std::size_t begin = b * kBatchSize;
        generation.generate(begin, std::min(samples, begin + kBatchSize), workspace);
      }
    } catch (...) {
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next_batch = batches;
    }
  };
  run_workers(threads, work, failure);
  const std::vector<Motion>& judged = plans_duration ? generation.commanded : generation.generated;
  tally_samples(result, set, generation.generated, judged);
  if (robot != nullptr) result.robot = robot_following(*robot, set, judged, threads);
  if (result.unknown_words > 0) {
    log_warn(result.name, ": ", result.unknown_words, " words of ", set.file.string(),
             " are not in the model's vocabulary (read as <unk>)");
  }
  return result;
}

ModelResult evaluate_first_frame_held(const EvaluationSet& set) {
  ModelResult result;
  result.name = "first frame held";
  for (const EvaluationSample& sample : set.samples) {
    const Motion& truth = set.truths[sample.motion];
    Motion held = truth;
    for (int f = 1; f < held.frame_count(); ++f) held.positions().row(f) = truth.positions().row(0);
    result.errors.add(truth, held,
                      set.file.string() + ": sentence " + std::to_string(sample.sentence));
    if (set.meanings[sample.motion])
      add_verdict(result.following, result.verdicts, &sample - set.samples.data(), held, truth,
                  *set.meanings[sample.motion]);
  }
  return result;
}

CommandFollowing ground_truth_following(const EvaluationSet& set) {
  CommandFollowing following;
  for (const EvaluationSample& sample : set.samples) {
    if (set.meanings[sample.motion])
      following.add(set.truths[sample.motion], *set.meanings[sample.motion]);
  }
  return following;
}

EvaluationReport start_report(const EvaluationSet& set, const std::filesystem::path& corpus_dir,
                              std::string command) {
  EvaluationReport report;
  report.split = set.split;
  report.corpus = corpus_dir;
  report.samples = set.samples.size();
  report.fps = set.fps;
  for (const EvaluationSample& sample : set.samples) report.sentences.push_back(sample.text);
  report.ground_truth = ground_truth_following(set);
  report.command = std::move(command);
  return report;
}

void compute_significance(EvaluationReport& report) {
  report.tests.assign(report.models.size(), std::nullopt);
  if (report.models.empty()) return;
  const JointGroup& mean = table1_groups().front();
  const std::vector<double> reference = report.models.front().errors.sample_ape_mm(mean);
  for (std::size_t m = 1; m < report.models.size(); ++m) {
    const std::vector<double> other = report.models[m].errors.sample_ape_mm(mean);
    if (reference.size() >= 2 && other.size() == reference.size())
      report.tests[m] = paired_t_test(reference, other);
  }
}

}  // namespace jl2p::eval
