// Every input in the fuzz seed corpora and every input libFuzzer once found to crash a reader
// (jl2p_core/fuzz/corpus/<target>/, jl2p_core/tests/data/fuzz_regressions/) goes through every
// file reader: each must return or throw InputError, never crash or throw anything else.
#include <gtest/gtest.h>

#include <filesystem>

#include "jl2p/data/annotations.hpp"
#include "jl2p/data/humanml3d.hpp"
#include "jl2p/motion/bvh.hpp"
#include "jl2p/motion/mmm.hpp"
#include "jl2p/motion/motion_io.hpp"
#include "jl2p/testing/mutations.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/npy.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/yaml.hpp"

namespace jl2p {
namespace {

template <typename Parse>
void expect_clean(const std::string& name, Parse parse) {
  try {
    parse();
  } catch (const InputError&) {
    // A clear error is the right answer to bad input.
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << ": not an InputError: " << e.what();
  }
}

void through_every_reader(const std::string& bytes, const std::string& name) {
  expect_clean(name, [&] { parse_mmm_motion(bytes, name); });
  expect_clean(name, [&] { parse_mmm_model(bytes, name); });
  expect_clean(name, [&] { parse_npy(bytes, name); });
  expect_clean(name, [&] { parse_motion_bvh(bytes, name); });
  expect_clean(name, [&] { parse_annotations(bytes, name); });
  expect_clean(name, [&] { parse_humanml3d_texts(bytes, "id", 1.0, name); });
  expect_clean(name, [&] { parse_motion_csv(bytes, name); });
  expect_clean(name, [&] { parse_motion_json(bytes, name); });
  expect_clean(name, [&] { (void)YamlNode::load_string(bytes, name).keys(); });
}

TEST(FuzzRegressions, EveryReaderHandlesEverySavedInput) {
  std::size_t files = 0;
  for (const char* root : {JL2P_FUZZ_DIR "/corpus", JL2P_FUZZ_REGRESSIONS_DIR}) {
    if (!std::filesystem::exists(root)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file()) continue;
      ++files;
      through_every_reader(read_file(entry.path()), entry.path().string());
    }
  }
  EXPECT_GE(files, 9u);  // the seeds at least
}

// The fuzzers' work in small: 100 mutants of every seed (fixed seeds, so a failure repeats)
// through every reader. A mutant that fails is saved under fuzz_regressions/ by hand.
TEST(FuzzRegressions, MutantsOfEverySeedAreReturnedOrRefused) {
  std::size_t mutants = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(JL2P_FUZZ_DIR "/corpus")) {
    if (!entry.is_regular_file()) continue;
    const std::string seed = read_file(entry.path());
    for (const std::string& mutant : testing::mutations_of(seed, 100, mutants)) {
      through_every_reader(mutant,
                           entry.path().string() + " (mutant " + std::to_string(mutants) + ")");
      ++mutants;
    }
  }
  EXPECT_GE(mutants, 900u);
}

}  // namespace
}  // namespace jl2p
