// The saved fuzz inputs replayed in the ordinary test suite: the seeds (fuzz/corpus/FORMAT/),
// the inputs that once crashed a reader (fuzz/regressions/FORMAT/) and bounded mutants of the
// seeds, each through a library's list of readers (fuzz/include/jl2p/fuzz/*_readers.hpp).
// For the tests that link jl2p_fuzz_readers (which defines JL2P_FUZZ_DIR).
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "jl2p/testing/mutations.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p::testing {

// The files under fuzz/corpus/FORMAT/ (seeds) or fuzz/regressions/FORMAT/ for each format.
inline std::vector<std::filesystem::path> saved_fuzz_inputs(
    const char* kind, std::initializer_list<std::string_view> formats) {
  std::vector<std::filesystem::path> files;
  for (std::string_view format : formats) {
    const std::filesystem::path dir = std::filesystem::path(JL2P_FUZZ_DIR) / kind / format;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
      if (entry.is_regular_file()) files.push_back(entry.path());
  }
  return files;
}

// The visitor of a *_readers.hpp list: each reader must return or throw InputError; anything
// else fails the test, naming the input.
inline auto returned_or_refused(const std::string& name) {
  return [name](auto&& parse) {
    try {
      parse();
    } catch (const InputError&) {
      // The right answer to bad input.
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": not an InputError: " << e.what();
    }
  };
}

struct ReplayCounts {
  std::size_t seeds = 0, regressions = 0, mutants = 0;
};

// Every saved input of `formats`, and `mutants_per_seed` mutants of each seed (fixed seeds, so a
// failure repeats), through `visit_readers(bytes, name, visitor)`. A mutant that fails is saved
// under fuzz/regressions/FORMAT/ by hand.
template <typename VisitReaders>
ReplayCounts replay_fuzz_inputs(std::initializer_list<std::string_view> formats,
                                std::size_t mutants_per_seed, VisitReaders visit_readers) {
  ReplayCounts counts;
  for (const std::filesystem::path& path : saved_fuzz_inputs("regressions", formats)) {
    visit_readers(read_file(path), path.string(), returned_or_refused(path.string()));
    ++counts.regressions;
  }
  for (const std::filesystem::path& path : saved_fuzz_inputs("corpus", formats)) {
    const std::string seed = read_file(path);
    visit_readers(seed, path.string(), returned_or_refused(path.string()));
    ++counts.seeds;
    for (const std::string& mutant : mutations_of(seed, mutants_per_seed, counts.mutants)) {
      const std::string name = path.string() + " (mutant " + std::to_string(counts.mutants) + ")";
      visit_readers(mutant, name, returned_or_refused(name));
      ++counts.mutants;
    }
  }
  return counts;
}

}  // namespace jl2p::testing
