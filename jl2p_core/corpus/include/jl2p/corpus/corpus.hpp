// Making a motion-language corpus folder (the layout: data/corpus_files.hpp): what
// `jl2p data synth`, `import-kit` and `import-humanml3d` write.
//
// Every file is written atomically; corpus.json comes last, so a folder without it is an
// interrupted build. An existing corpus is only replaced with Overwrite::kReplace.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "jl2p/corpus/procedural.hpp"
#include "jl2p/corpus/synth.hpp"
#include "jl2p/data/annotations.hpp"
#include "jl2p/data/corpus_files.hpp"
#include "jl2p/data/dataset.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/motion/motion.hpp"

namespace jl2p {

struct CorpusOptions {
  double fps = 12.5;            // frame rate of the dataset files (12.5 paper, 8.33 code)
  double facing_sigma_s = 0.2;  // facing smoothing (the authors' 20 frames at 100 Hz)
  std::string source;           // provenance, stored in corpus.json
  SynthOptions synth;           // write_synthetic_corpus only (see synth.hpp)
};

class CorpusBuilder {
 public:
  // InputError if `dir` holds a corpus and `overwrite` is kRefuse; creates `dir`.
  CorpusBuilder(std::filesystem::path dir, CorpusOptions options, Overwrite overwrite);

  // Resamples the motion to the corpus rate (exact subsampling when the rates divide) and adds
  // it with its texts to `split`.
  void add(const std::string& split, const std::string& id, const Motion& motion,
           AnnotatedMotion annotation);
  // The same with features already made at the corpus rate (used by parallel producers).
  void add_features(const std::string& split, const std::string& id, const FeatureMatrix& features,
                    AnnotatedMotion annotation);

  // Motion to features as add() does it (resampling included).
  FeatureMatrix features_of(const Motion& motion) const;

  // Builds the vocabulary (train split) and the normaliser, writes every file; returns the
  // number of motions per split. InputError if no motion was added.
  std::map<std::string, std::size_t> finish();

 private:
  std::filesystem::path dir_;
  CorpusOptions options_;
  Overwrite overwrite_;
  std::map<std::string, DatasetSplit> splits_;
  std::map<std::string, std::vector<std::string>> split_texts_;  // per split, per motion: texts
  AnnotationTable annotations_;
};

// Ids into splits by a seeded shuffle of the given order: the first `fractions[0]` share to
// names[0], and so on; the last split takes the rest.
std::map<std::string, std::vector<std::string>> random_splits(const std::vector<std::string>& ids,
                                                              std::uint64_t seed,
                                                              const std::vector<std::string>& names,
                                                              const std::vector<double>& fractions);

// `jl2p data synth`: `count` samples from `seed`, on `threads` threads; splits "train" (72%),
// "val" (8%), "test" (20%) by a seeded shuffle, and "test_compositional" for every sample with
// a held-out meaning combination (is_held_out_combination) unless options.synth says
// all_combinations.
void write_synthetic_corpus(const std::filesystem::path& dir, std::uint64_t count,
                            std::uint64_t seed, const CorpusOptions& options, int threads,
                            Overwrite overwrite);

struct KitImportOptions {
  std::filesystem::path
      model;  // MMM reference model; empty: mmm.xml or mmm_reference_model.xml in the release
  KitScale scale = KitScale::kSubjectHeight;
  std::filesystem::path split_dir;  // train/val/test.txt; empty: seeded 60/20/20 (seed 11212)
};
// `jl2p data import-kit`: a KIT-ML release folder or zip.
void import_kit_release(const std::filesystem::path& release, const std::filesystem::path& dir,
                        const KitImportOptions& kit, const CorpusOptions& options,
                        Overwrite overwrite);

// `jl2p data import-humanml3d`: a HumanML3D-style folder (split files from the folder, else
// 60/20/20).
void import_humanml3d(const std::filesystem::path& source, const std::filesystem::path& dir,
                      double source_fps, double mm_per_unit, const CorpusOptions& options,
                      Overwrite overwrite);

}  // namespace jl2p
