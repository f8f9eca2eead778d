// The portable kernel set: the program's baseline instruction set, on every CPU the build runs on.
// Built with the flags of the whole program; kernel_set.inc beside it has the code.
#define JL2P_KERNEL_SET generic
#define JL2P_KERNEL_SET_NAME "generic"
#if defined(JL2P_KERNELS_X86)
#define JL2P_KERNEL_SET_INSTRUCTIONS "x86-64-v2: SSE4.2"
#else
#define JL2P_KERNEL_SET_INSTRUCTIONS "the platform baseline"
#endif
#include "kernel_set.inc"
