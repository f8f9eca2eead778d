#include "jl2p/corpus/corpus.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "jl2p/corpus/synth.hpp"
#include "jl2p/data/humanml3d.hpp"
#include "jl2p/data/kit_release.hpp"
#include "jl2p/motion/normaliser.hpp"
#include "jl2p/motion/resample.hpp"
#include "jl2p/text/tokenizer.hpp"
#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/json.hpp"
#include "jl2p/util/log.hpp"
#include "jl2p/util/progress.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

void write_text(const std::filesystem::path& path, Overwrite overwrite, const std::string& text) {
  write_file_atomically(path, overwrite, [&](std::ostream& out) { out << text; });
}

// The words of every sentence, by split, and those the vocabulary is built from.
struct CorpusWords {
  std::map<std::string, std::vector<std::vector<std::string>>> by_split;
  std::vector<std::vector<std::string>> training;
};

// Tokenizes every split's sentences; a sentence without a single word is dropped from its split
// with a warning. The training words are the train split's, every split's if there is none.
CorpusWords tokenize_sentences(std::map<std::string, DatasetSplit>& splits, bool has_train) {
  CorpusWords words;
  for (auto& [name, split] : splits) {
    auto& split_words = words.by_split[name];
    std::vector<DatasetSentence> kept;
    for (auto& sentence : split.sentences) {
      try {
        split_words.push_back(text::tokenize(
            sentence.text, split.motions[sentence.motion].id + ": \"" + sentence.text + "\""));
      } catch (const InputError& e) {
        log_warn(e.what(), " (sentence left out)");
        continue;
      }
      kept.push_back(std::move(sentence));
      if (!has_train || name == "train") words.training.push_back(split_words.back());
    }
    split.sentences = std::move(kept);
  }
  return words;
}

// corpus.json: the format, the options the features were made with, and every split's sizes.
nlohmann::json corpus_manifest(const CorpusOptions& options, const text::Vocabulary& vocabulary,
                               const std::map<std::string, DatasetSplit>& splits) {
  nlohmann::json manifest;
  manifest["format"] = kCorpusFormat;
  manifest["version"] = kCorpusVersion;
  manifest["source"] = options.source;
  manifest["fps"] = options.fps;
  manifest["units"] = "mm";
  manifest["up_axis"] = "y";
  manifest["features"] = "jl2p-68";
  manifest["facing_sigma_frames"] = options.facing_sigma_s * options.fps;
  manifest["vocabulary_size"] = vocabulary.size();
  manifest["normaliser"] = "normaliser.jl2pnorm";
  for (const auto& [name, split] : splits) {
    manifest["splits"][name] = {{"file", name + ".jl2pds"},
                                {"motions", split.motions.size()},
                                {"sentences", split.sentences.size()},
                                {"frames", split.frame_count()}};
  }
  return manifest;
}

// The source line of a synthetic corpus: the seed, the count and the options off their default.
std::string synthetic_source(std::uint64_t count, std::uint64_t seed,
                             const CorpusOptions& options) {
  return "jl2p procedural corpus, seed " + std::to_string(seed) + ", " + std::to_string(count) +
         " samples" +
         (options.synth.variation == Variation::kCanonical ? ", canonical variation" : "") +
         (options.synth.phrasing == Phrasing::kKit ? ", kit phrasing" : "") +
         (options.synth.actions == ActionSet::kAll ? ", every action" : "") +
         (options.synth.two_clause_share != kTwoClauseShare
              ? ", two clauses in " + format_number(options.synth.two_clause_share)
              : "");
}

// The split of every synthetic sample (0 train, 1 val, 2 test): random 80/20 by sample, the 80
// split again 72/8 for validation, from the seed.
std::vector<std::uint8_t> synthetic_split_of(std::uint64_t count, std::uint64_t seed) {
  std::vector<std::uint8_t> split_of(count);
  std::vector<std::uint64_t> order(count);
  for (std::uint64_t i = 0; i < count; ++i) order[i] = i;
  std::mt19937_64 rng(seed ^ 0x5EED5B11ull);
  std::shuffle(order.begin(), order.end(), rng);
  for (std::uint64_t k = 0; k < count; ++k) {
    const double share = static_cast<double>(k) / static_cast<double>(count);
    split_of[order[k]] = share < 0.72 ? 0 : share < 0.80 ? 1 : 2;
  }
  return split_of;
}

// One synthetic sample made ready for the corpus (on a worker thread).
struct MadeSample {
  std::string id;
  FeatureMatrix features;
  AnnotatedMotion annotation;
  bool held_out = false;
};

// Sample `index` of `seed`: its features, its sentence over the whole motion, its meanings.
MadeSample make_sample(const CorpusBuilder& builder, std::uint64_t seed, std::uint64_t index,
                       double fps, const SynthOptions& synth) {
  SynthSample sample = synth_sample(seed, index, fps, synth);
  MadeSample made;
  made.id = sample.id;
  made.features = builder.features_of(sample.motion.motion);
  made.annotation.path = "synthetic";
  made.annotation.duration_s = sample.motion.motion.duration_s();
  made.annotation.annotations.push_back(
      {sample.id + "_0", sample.text.sentence, 0.0, made.annotation.duration_s});
  made.annotation.meaning = sample.text.stated;
  made.annotation.performance = performance_of(sample);
  made.held_out = !synth.all_combinations && is_held_out_combination(sample.full);
  return made;
}

}  // namespace

CorpusBuilder::CorpusBuilder(std::filesystem::path dir, CorpusOptions options, Overwrite overwrite)
    : dir_(std::move(dir)), options_(std::move(options)), overwrite_(overwrite) {
  if (!(options_.fps >= 1.0 && options_.fps <= 1000.0)) {
    throw InputError(
        "corpus", "fps must be in [1, 1000] frames per second, got " + format_number(options_.fps));
  }
  if (!(options_.facing_sigma_s >= 0.0 && options_.facing_sigma_s <= 10.0)) {
    throw InputError("corpus", "facing sigma must be in [0, 10] s, got " +
                                   format_number(options_.facing_sigma_s));
  }
  std::error_code error;
  if (std::filesystem::exists(dir_ / kCorpusFile, error) && overwrite_ == Overwrite::kRefuse) {
    throw InputError(dir_.string(), "already holds a corpus (pass --force to replace it)");
  }
  if (std::filesystem::exists(dir_, error) && !std::filesystem::is_directory(dir_, error)) {
    throw InputError(dir_.string(), "exists and is not a folder");
  }
  // The files of a corpus whose writing was killed before corpus.json (kill -9): refused now,
  // not after all the work.
  for (const char* name : {"normaliser.jl2pnorm", "annotations.json"}) {
    if (std::filesystem::exists(dir_ / name, error) && overwrite_ == Overwrite::kRefuse) {
      throw InputError((dir_ / name).string(),
                       "exists (an unfinished corpus?); pass --force to replace it");
    }
  }
  // The folders are made by finish(), when there is something to write.
}

FeatureMatrix CorpusBuilder::features_of(const Motion& motion) const {
  FeatureOptions features;
  features.facing_sigma_frames = options_.facing_sigma_s * options_.fps;
  const double ratio = motion.fps() / options_.fps;
  const long step = std::lround(ratio);
  if (std::abs(ratio - static_cast<double>(step)) < 1e-9 && step >= 1)
    return motion_to_features(subsample(motion, static_cast<int>(step)), features);
  return motion_to_features(resample(motion, options_.fps), features);
}

void CorpusBuilder::add(const std::string& split, const std::string& id, const Motion& motion,
                        AnnotatedMotion annotation) {
  add_features(split, id, features_of(motion), std::move(annotation));
}

void CorpusBuilder::add_features(const std::string& split, const std::string& id,
                                 const FeatureMatrix& features, AnnotatedMotion annotation) {
  if (annotations_.contains(id)) throw InputError(id, "motion id added twice to the corpus");
  DatasetSplit& target = splits_[split];
  target.name = split;
  target.fps = options_.fps;
  target.facing_sigma_frames = options_.facing_sigma_s * options_.fps;
  const std::uint32_t motion = target.add_motion(id, features, annotation.meaning);
  if (annotation.performance) {
    for (const ClauseFrames& frames : annotation.performance->frames) {
      if (frames.end > features.rows())
        throw InputError(id, "a clause ends past the motion's last frame");
    }
    target.motions[motion].performance = annotation.performance;
  }
  for (const TextAnnotation& text : annotation.annotations) {
    DatasetSentence sentence;
    sentence.text = text.text;
    sentence.motion = motion;
    sentence.start_s = text.start_s;
    sentence.end_s = text.end_s;
    target.sentences.push_back(std::move(sentence));
  }
  annotations_.emplace(id, std::move(annotation));
}

std::map<std::string, std::size_t> CorpusBuilder::finish() {
  if (annotations_.empty()) throw InputError(dir_.string(), "no motions to write");
  // Words of every sentence; the vocabulary comes from the training split's (every split's if
  // there is no train split). A sentence without a single word is dropped with a warning.
  const bool has_train = splits_.contains("train");
  const CorpusWords words = tokenize_sentences(splits_, has_train);
  const text::Vocabulary vocabulary = text::Vocabulary::build(words.training);
  std::vector<FeatureMatrix> fit_on;
  for (auto& [name, split] : splits_) {
    split.vocabulary = vocabulary;
    for (std::size_t i = 0; i < split.sentences.size(); ++i)
      split.sentences[i].tokens = vocabulary.encode(words.by_split.at(name)[i]);
    if (!has_train || name == "train") {
      for (std::size_t m = 0; m < split.motions.size(); ++m)
        fit_on.push_back(split.motion_features(m).cast<double>());
    }
  }
  const FeatureNormaliser normaliser = FeatureNormaliser::fit(fit_on);
  const nlohmann::json manifest = corpus_manifest(options_, vocabulary, splits_);
  std::map<std::string, std::size_t> counts;
  for (const auto& [name, split] : splits_) counts[name] = split.motions.size();
  // Every file, corpus.json last (a folder without it holds no corpus). A failure (a full disk)
  // or a signal removes what this call wrote and the folders it made, so a rerun starts clean.
  OutputGroup outputs;
  outputs.make_folders(dir_ / "splits");
  const auto write = [&](const std::filesystem::path& path, const auto& save) {
    save(path);
    outputs.add(path);
  };
  write(dir_ / "normaliser.jl2pnorm", [&](const auto& path) { normaliser.save(path, overwrite_); });
  write(dir_ / "annotations.json",
        [&](const auto& path) { write_text(path, overwrite_, annotations_to_json(annotations_)); });
  for (const auto& entry : splits_) {  // no structured binding: lambdas capture it below
    const std::string& name = entry.first;
    const DatasetSplit& split = entry.second;
    write(dir_ / (name + ".jl2pds"), [&](const auto& path) { split.save(path, overwrite_); });
    std::string ids;
    for (const auto& motion : split.motions) ids += motion.id + "\n";
    write(dir_ / "splits" / (name + ".txt"),
          [&](const auto& path) { write_text(path, overwrite_, ids); });
  }
  write(dir_ / kCorpusFile,
        [&](const auto& path) { write_text(path, overwrite_, manifest.dump(1) + "\n"); });
  outputs.finish();
  return counts;
}

std::map<std::string, std::vector<std::string>> random_splits(
    const std::vector<std::string>& ids, std::uint64_t seed, const std::vector<std::string>& names,
    const std::vector<double>& fractions) {
  std::vector<std::string> order = ids;
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::map<std::string, std::vector<std::string>> splits;
  std::size_t start = 0;
  for (std::size_t s = 0; s < names.size(); ++s) {
    const std::size_t end =
        s + 1 == names.size()
            ? order.size()
            : std::min(order.size(),
                       start + static_cast<std::size_t>(
                                   std::llround(fractions[s] * static_cast<double>(order.size()))));
    auto& target = splits[names[s]];
    target.assign(order.begin() + static_cast<long>(start), order.begin() + static_cast<long>(end));
    std::sort(target.begin(), target.end());
    start = end;
  }
  return splits;
}

void write_synthetic_corpus(const std::filesystem::path& dir, std::uint64_t count,
                            std::uint64_t seed, const CorpusOptions& options, int threads,
                            Overwrite overwrite) {
  if (count == 0) throw InputError("count", "must be at least 1");
  if (threads < 1) throw InputError("threads", "must be at least 1");
  CorpusOptions with_source = options;
  if (with_source.source.empty()) with_source.source = synthetic_source(count, seed, options);
  CorpusBuilder builder(dir, with_source, overwrite);
  const std::vector<std::uint8_t> split_of = synthetic_split_of(count, seed);
  static const char* kNames[] = {"train", "val", "test"};
  ProgressBar progress("synth", count);
  constexpr std::uint64_t kBatch = 512;
  std::vector<MadeSample> batch;
  for (std::uint64_t first = 0; first < count; first += kBatch) {
    const std::uint64_t size = std::min(kBatch, count - first);
    batch.assign(size, MadeSample{});
    auto work = [&](int worker) {
      for (std::uint64_t i = static_cast<std::uint64_t>(worker); i < size;
           i += static_cast<std::uint64_t>(threads)) {
        batch[i] = make_sample(builder, seed, first + i, with_source.fps, options.synth);
        progress.advance();
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& thread : pool) thread.join();
    for (std::uint64_t i = 0; i < size; ++i) {
      MadeSample& made = batch[i];
      const std::string split = made.held_out ? "test_compositional" : kNames[split_of[first + i]];
      builder.add_features(split, made.id, made.features, std::move(made.annotation));
    }
  }
  progress.finish();
  const auto counts = builder.finish();
  for (const auto& [name, n] : counts) log_info(dir.string(), ": ", name, " ", n, " motions");
}

namespace {

// The --model file, or the reference model inside a release folder.
std::filesystem::path find_kit_model(const std::filesystem::path& model,
                                     const std::filesystem::path& path) {
  if (!model.empty()) return model;
  for (const char* name : {"mmm.xml", "mmm_reference_model.xml"}) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error) && std::filesystem::exists(path / name, error))
      return path / name;
  }
  throw InputError(
      path.string(),
      "no MMM reference model in the release (pass --model PATH, e.g. mmm_reference_model.xml)");
}

std::map<std::string, std::string> split_by_id(
    const std::map<std::string, std::vector<std::string>>& splits) {
  std::map<std::string, std::string> by_id;
  for (const auto& [name, ids] : splits) {
    for (const auto& id : ids) by_id[id] = name;
  }
  return by_id;
}

}  // namespace

void import_kit_release(const std::filesystem::path& release_path, const std::filesystem::path& dir,
                        const KitImportOptions& kit, const CorpusOptions& options,
                        Overwrite overwrite) {
  const KitReleaseFiles release = KitReleaseFiles::open(release_path);
  const MmmModel model = load_mmm_model(find_kit_model(kit.model, release_path));
  std::map<std::string, std::vector<std::string>> splits;
  if (!kit.split_dir.empty()) {
    splits = read_split_files(kit.split_dir, {"train", "val", "test"});
    if (splits.empty())
      throw InputError(kit.split_dir.string(), "no train.txt, val.txt or test.txt");
  } else {
    splits = random_splits(release.ids(), 11212, {"train", "val", "test"}, {0.6, 0.2, 0.2});
  }
  const auto split_of = split_by_id(splits);
  CorpusOptions with_source = options;
  if (with_source.source.empty()) {
    with_source.source = "KIT-ML release " + release_path.string() +
                         (kit.scale == KitScale::kReference ? " (reference scale)" : "");
  }
  CorpusBuilder builder(dir, with_source, overwrite);
  ProgressBar progress("import-kit", release.ids().size());
  std::size_t skipped = 0;
  for_each_kit_release_sample(release, model, kit.scale, [&](KitReleaseSample&& sample) {
    progress.advance();
    const auto split = split_of.find(sample.id);
    if (split == split_of.end()) {
      ++skipped;
      return;
    }
    AnnotatedMotion annotation;
    annotation.path = release.describe(sample.id + "_mmm.xml");
    annotation.duration_s = sample.motion.duration_s();
    for (std::size_t i = 0; i < sample.sentences.size(); ++i) {
      annotation.annotations.push_back(
          {sample.id + "_" + std::to_string(i), sample.sentences[i], 0.0, annotation.duration_s});
    }
    builder.add(split->second, sample.id, sample.motion, std::move(annotation));
  });
  progress.finish();
  if (skipped > 0)
    log_warn(release_path.string(), ": ", skipped, " motions are in no split and were left out");
  builder.finish();
}

void import_humanml3d(const std::filesystem::path& source, const std::filesystem::path& dir,
                      double source_fps, double mm_per_unit, const CorpusOptions& options,
                      Overwrite overwrite) {
  const std::vector<std::string> ids = humanml3d_ids(source);
  auto splits = read_split_files(source, {"train", "val", "test"});
  if (splits.empty()) splits = random_splits(ids, 11212, {"train", "val", "test"}, {0.6, 0.2, 0.2});
  const auto split_of = split_by_id(splits);
  // An id a split file lists without a motion file is said, not dropped in silence.
  {
    const std::set<std::string> present(ids.begin(), ids.end());
    std::size_t missing = 0;
    std::string first;
    for (const auto& [id, split] : split_of) {
      if (present.contains(id)) continue;
      if (missing++ == 0) first = id + " (" + split + ".txt)";
    }
    if (missing > 0) {
      log_warn(source.string(), ": ", missing,
               " ids of the split files have no motion in new_joints/ and are left out (first: ",
               first, ")");
    }
  }
  CorpusOptions with_source = options;
  if (with_source.source.empty()) with_source.source = "HumanML3D-style folder " + source.string();
  CorpusBuilder builder(dir, with_source, overwrite);
  Humanml3dOptions loader;
  loader.fps = source_fps;
  loader.mm_per_unit = mm_per_unit;
  ProgressBar progress("import-humanml3d", ids.size());
  std::size_t skipped = 0;
  for (const auto& id : ids) {
    progress.advance();
    const auto split = split_of.find(id);
    if (split == split_of.end()) {
      ++skipped;
      continue;
    }
    Humanml3dSample sample = load_humanml3d_sample(source, id, loader);
    AnnotatedMotion annotation;
    annotation.path = (source / "new_joints" / (id + ".npy")).string();
    annotation.duration_s = sample.motion.duration_s();
    annotation.annotations = std::move(sample.annotations);
    builder.add(split->second, id, sample.motion, std::move(annotation));
  }
  progress.finish();
  if (skipped > 0)
    log_warn(source.string(), ": ", skipped, " motions are in no split and were left out");
  builder.finish();
}

}  // namespace jl2p
