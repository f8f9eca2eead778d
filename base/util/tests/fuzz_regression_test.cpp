// The util library's readers of untrusted bytes (fuzz/include/jl2p/fuzz/util_readers.hpp) on
// every saved fuzz input of their formats, every input that once crashed one, and mutants of
// the seeds: each must return or throw InputError, never crash or throw anything else.
#include <gtest/gtest.h>

#include "jl2p/fuzz/util_readers.hpp"
#include "jl2p/testing/fuzz_replay.hpp"

namespace jl2p {
namespace {

TEST(FuzzRegressions, UtilReadersReturnOrRefuseEverySavedInputAndItsMutants) {
  const testing::ReplayCounts counts =
      testing::replay_fuzz_inputs({"npy", "yaml"}, 100, fuzz::visit_util_readers);
  EXPECT_GE(counts.seeds, 5u);
  EXPECT_GE(counts.regressions, 1u);  // the YAML alias inside its own anchor
  EXPECT_EQ(counts.mutants, 100 * counts.seeds);
}

}  // namespace
}  // namespace jl2p
