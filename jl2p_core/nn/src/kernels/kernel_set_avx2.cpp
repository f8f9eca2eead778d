// The AVX2 kernel set (x86-64-v3: AVX2, FMA, BMI2), for CPUs since Haswell and Zen.
// Built with its own -march (jl2p_core/nn/CMakeLists.txt); kernel_set.inc beside it has the code.
#define JL2P_KERNEL_SET avx2
#define JL2P_KERNEL_SET_NAME "avx2"
#define JL2P_KERNEL_SET_INSTRUCTIONS "x86-64-v3: AVX2, FMA"
#include "kernel_set.inc"
