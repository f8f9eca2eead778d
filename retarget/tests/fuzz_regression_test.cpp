// The retarget library's readers of untrusted bytes (fuzz/include/jl2p/fuzz/retarget_readers.hpp)
// on every saved fuzz input of their formats, every input that once crashed a reader, and mutants
// of the seeds: each must return or throw InputError, never crash or throw anything else.
#include <gtest/gtest.h>

#include "jl2p/fuzz/retarget_readers.hpp"
#include "jl2p/testing/fuzz_replay.hpp"

namespace jl2p {
namespace {

TEST(FuzzRegressions, RetargetReadersReturnOrRefuseEverySavedInputAndItsMutants) {
  const testing::ReplayCounts counts =
      testing::replay_fuzz_inputs({"yaml"}, 200, fuzz::visit_retarget_readers);
  EXPECT_GE(counts.seeds, 4u);        // hardware configs, a robot model, a mapping
  EXPECT_GE(counts.regressions, 1u);  // the YAML alias inside its own anchor
  EXPECT_EQ(counts.mutants, 200 * counts.seeds);
}

}  // namespace
}  // namespace jl2p
