// The trajectory library's readers of untrusted bytes
// (fuzz/include/jl2p/fuzz/trajectory_readers.hpp) on every saved fuzz input of their formats, every
// input that once crashed a reader, and mutants of the seeds: each must return or throw InputError,
// never crash or throw anything else.
#include <gtest/gtest.h>

#include "jl2p/fuzz/trajectory_readers.hpp"
#include "jl2p/testing/fuzz_replay.hpp"

namespace jl2p {
namespace {

TEST(FuzzRegressions, TrajectoryReadersReturnOrRefuseEverySavedInputAndItsMutants) {
  const testing::ReplayCounts counts =
      testing::replay_fuzz_inputs({"trajectory_text"}, 500, fuzz::visit_trajectory_readers);
  EXPECT_EQ(counts.seeds, 2u);
  EXPECT_EQ(counts.mutants, 500 * counts.seeds);
}

}  // namespace
}  // namespace jl2p
