// A motion-language corpus folder: what `jl2p data synth`, `import-kit` and
// `import-humanml3d` write (corpus/corpus.hpp) and what training, evaluation and `jl2p data stats`
// read (here).
//
//   DIR/corpus.json          {"format": "jl2p-corpus", "version": 1, "source": ..., "fps": 12.5,
//                            "units": "mm", "up_axis": "y", "features": "jl2p-68",
//                            "facing_sigma_frames": ..., "vocabulary_size": ...,
//                            "splits": {"train": {"file": "train.jl2pds", "motions": N,
//                            "sentences": M, "frames": F}, ...}}   (written last)
//   DIR/annotations.json     every motion's texts and times (and labels), kitml format
//   DIR/splits/NAME.txt      the ids of each split, one per line
//   DIR/NAME.jl2pds          one dataset file per split (see dataset.hpp)
//   DIR/normaliser.jl2pnorm  z-normalisation fitted on the train split (see normaliser.hpp)
//
// Every file is written atomically; corpus.json comes last, so a folder without it is an
// interrupted build. An existing corpus is only replaced with Overwrite::kReplace.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "jl2p/data/dataset.hpp"

namespace jl2p {

inline constexpr const char* kCorpusFile = "corpus.json";
inline constexpr const char* kCorpusFormat = "jl2p-corpus";
inline constexpr int kCorpusVersion = 1;

// What corpus.json says: the one reader of it, for every command that opens a corpus (stats,
// train, eval), so that all accept the same folders.
struct CorpusManifest {
  std::filesystem::path dir;
  std::string source;
  std::map<std::string, std::filesystem::path> split_files;  // split name -> its .jl2pds
  std::optional<double> fps;                                 // where corpus.json says it
  std::optional<long long> vocabulary_size;                  // the same
  struct Counts {
    std::optional<long long> motions, sentences, frames;
  };
  std::map<std::string, Counts> split_counts;  // what corpus.json says each split holds

  // The file of `split`; InputError naming corpus.json when the corpus has no such split.
  std::filesystem::path split_file(const std::string& split) const;
  // The split, loaded; InputError naming corpus.json where the file holds other than it says
  // (another frame rate, another number of motions, sentences or frames).
  DatasetSplit load_split(const std::string& split) const;
};

// InputError naming DIR/corpus.json unless it exists and is a jl2p corpus manifest whose
// splits each name a file.
CorpusManifest read_corpus_manifest(const std::filesystem::path& dir);

// `jl2p data stats`: counts, durations, vocabulary size, feature mean/std of a corpus folder.
std::string corpus_stats(const std::filesystem::path& dir);

}  // namespace jl2p
