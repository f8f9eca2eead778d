# jl2p_nn: neural-network layers (hand-written forward/backward), parameters, optimiser, losses,
# and the matrix-product and recurrent-cell kernels dispatched by instruction set.
jl2p_add_library(jl2p_nn
  SOURCES
    src/allocator.cpp
    src/kernels/dispatch.cpp
    src/kernels/kernel_set_generic.cpp
    src/embedding.cpp
    src/gru.cpp
    src/linear.cpp
    src/loss.cpp
    src/lstm.cpp
    src/optimizer.cpp
    src/packed_sequences.cpp
    src/parameter_io.cpp
    src/parameters.cpp
  PUBLIC_DEPS jl2p_util)

# The dispatched kernel sets (jl2p/nn/kernels.hpp): on x86-64 each AVX set is one unit built for
# its own micro-architecture level; nothing else in the program uses those instructions
# (scripts/check-isa.sh). Always -O3, whatever the build type: the library functions they call
# inline (std::min, ...) are then inlined, never emitted as a copy the linker could hand to
# generic code.
if(JL2P_KERNELS_X86)
  target_sources(jl2p_nn PRIVATE src/kernels/kernel_set_avx2.cpp src/kernels/kernel_set_avx512.cpp)
  target_compile_definitions(jl2p_nn PUBLIC JL2P_KERNELS_X86)
  set(avx2_options -march=x86-64-v3 -O3)
  set(avx512_options -march=x86-64-v4 -O3)
  if(JL2P_SANITIZE)
    # UndefinedBehaviorSanitizer at -O3 doubles these two units' compile time (170 s against
    # 80 s each), so the sanitizer build checks them with AddressSanitizer only. Their code
    # (kernel_set.inc) is the generic set's too, which the sanitizer build checks with both.
    list(APPEND avx2_options -fno-sanitize=undefined)
    list(APPEND avx512_options -fno-sanitize=undefined)
  endif()
  set_source_files_properties(src/kernels/kernel_set_avx2.cpp
                              PROPERTIES COMPILE_OPTIONS "${avx2_options}")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12's own AVX-512 headers trip -Wuninitialized and -Wmaybe-uninitialized once inlined
    # (GCC bug 105593, fixed in 13): off for this unit only.
    list(APPEND avx512_options -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
  set_source_files_properties(src/kernels/kernel_set_avx512.cpp
                              PROPERTIES COMPILE_OPTIONS "${avx512_options}")
endif()

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_nn_tests
    SOURCES
      tests/gru_test.cpp
      tests/kernels_test.cpp
      tests/linear_embedding_test.cpp
      tests/loss_test.cpp
      tests/lstm_test.cpp
      tests/optimizer_test.cpp
      tests/packed_sequences_test.cpp
      tests/parameter_io_test.cpp
      tests/parameters_test.cpp
    DEPS jl2p_nn)
endif()
