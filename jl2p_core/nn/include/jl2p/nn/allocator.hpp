// Process-wide allocator setting for training.
#pragma once

namespace jl2p::nn {

// A training step allocates and frees scratch matrices of tens of MB whose sizes change with
// every batch (sentence lengths vary). glibc's malloc would hand them back to the kernel and
// page-fault them in again on the next step: ~25% of a step at hidden 1024. This makes glibc
// serve blocks up to 32 MB from its heap and never trim that heap, so freed memory is reused.
// Idempotent; does nothing on other C libraries. Called by model::ParallelGradients.
void keep_freed_memory_for_reuse();

}  // namespace jl2p::nn
