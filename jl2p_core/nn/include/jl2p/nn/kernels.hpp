// Which kernel set the neural-network layers run: the matrix products and the recurrent cells'
// steps (jl2p/nn/kernel_interface.hpp) come in one set per instruction set, and the fastest one
// this CPU runs is chosen at run time, so one binary runs on every x86-64 machine (x86-64-v2 and
// up) at the speed of the best one it lands on.
//
// JL2P_KERNELS=generic|avx2|avx512 in the environment forces a set (for tests, benchmarks and a
// data-parallel job over machines of different CPUs); naming one this CPU or this build lacks is
// an error. Results differ between sets by the rounding of their sums only (docs/model.md,
// "Threads and determinism"); within one set they are reproducible bit for bit.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "jl2p/nn/kernel_interface.hpp"

namespace jl2p::nn::kernels {

// The set every layer uses. Chosen on first use: JL2P_KERNELS's, else the fastest this CPU runs.
// Throws InputError naming JL2P_KERNELS when it is unknown, or not run by this CPU or build.
const KernelSet& active();

// Makes `name` the active set (as JL2P_KERNELS would), for tests and benchmarks; InputError as
// active() when the name is unknown or unavailable. Not to be called while layers run.
void select(std::string_view name);

// select(name) for the lifetime of this object, then the set that was active before (and how it
// was chosen) again: for tests and benchmarks that compare the sets.
class ScopedSelection {
 public:
  explicit ScopedSelection(std::string_view name);
  ~ScopedSelection();
  ScopedSelection(const ScopedSelection&) = delete;
  ScopedSelection& operator=(const ScopedSelection&) = delete;

 private:
  const KernelSet* previous_;
  const char* previous_how_;
};

// The sets this build has, in order of speed (generic first), whether this CPU runs one, and
// the built sets it runs (the same order).
std::vector<const KernelSet*> built_sets();
bool cpu_runs(const KernelSet& set);
std::vector<const KernelSet*> runnable_sets();

// "avx512 (x86-64-v4: ...), chosen from the CPU; this CPU runs: generic, avx2, avx512" (or
// "forced by JL2P_KERNELS", "selected by the program"), for `jl2p version`.
std::string describe_active();

}  // namespace jl2p::nn::kernels
