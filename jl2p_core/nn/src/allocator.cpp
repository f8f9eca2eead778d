#include "jl2p/nn/allocator.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace jl2p::nn {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  // 32 MB is glibc's upper bound for the mmap threshold on 64-bit systems.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace jl2p::nn
