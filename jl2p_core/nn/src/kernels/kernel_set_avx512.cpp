// The AVX-512 kernel set (x86-64-v4: AVX-512 F, BW, CD, DQ, VL), for Skylake-SP and later Xeons,
// Ice Lake and later client cores with AVX-512, and Zen 4.
// Built with its own -march (jl2p_core/nn/CMakeLists.txt); kernel_set.inc beside it has the code.
#define JL2P_KERNEL_SET avx512
#define JL2P_KERNEL_SET_NAME "avx512"
#define JL2P_KERNEL_SET_INSTRUCTIONS "x86-64-v4: AVX-512 F, BW, CD, DQ, VL"
#include "kernel_set.inc"
