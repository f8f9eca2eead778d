// The data library's readers of untrusted bytes (fuzz/include/jl2p/fuzz/data_readers.hpp) on
// every saved fuzz input of their formats and on mutants of the seeds: each must return or throw
// InputError, never crash or throw anything else.
#include <gtest/gtest.h>

#include "jl2p/fuzz/data_readers.hpp"
#include "jl2p/testing/fuzz_replay.hpp"

namespace jl2p {
namespace {

TEST(FuzzRegressions, DataReadersReturnOrRefuseEverySavedInputAndItsMutants) {
  // The motion JSON seeds too: JSON a reader of annotations must survive.
  const testing::ReplayCounts counts =
      testing::replay_fuzz_inputs({"annotations", "motion_text"}, 200, fuzz::visit_data_readers);
  EXPECT_GE(counts.seeds, 4u);
  EXPECT_EQ(counts.mutants, 200 * counts.seeds);
}

}  // namespace
}  // namespace jl2p
