// The motion library's readers of untrusted bytes (fuzz/include/jl2p/fuzz/motion_readers.hpp) on
// every saved fuzz input of their formats, every input that once crashed one, and mutants of
// the seeds: each must return or throw InputError, never crash or throw anything else.
#include <gtest/gtest.h>

#include "jl2p/fuzz/motion_readers.hpp"
#include "jl2p/testing/fuzz_replay.hpp"

namespace jl2p {
namespace {

TEST(FuzzRegressions, MotionReadersReturnOrRefuseEverySavedInputAndItsMutants) {
  const testing::ReplayCounts counts = testing::replay_fuzz_inputs(
      {"mmm_motion", "mmm_model", "bvh", "motion_text"}, 100, fuzz::visit_motion_readers);
  EXPECT_GE(counts.seeds, 5u);
  EXPECT_EQ(counts.mutants, 100 * counts.seeds);
}

}  // namespace
}  // namespace jl2p
