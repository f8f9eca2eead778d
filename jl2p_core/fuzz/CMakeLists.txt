# libFuzzer targets (clang only): cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
#   -DJL2P_FUZZ=ON -DJL2P_BUILD_TESTS=OFF -DJL2P_BUILD_BENCHMARKS=OFF
# then e.g. ./build-fuzz/jl2p_core/fuzz/fuzz_mmm_motion jl2p_core/fuzz/corpus/mmm_motion -max_total_time=120
# Inputs that once crashed live in jl2p_core/tests/data/fuzz_regressions/ and run in the
# ordinary test suite (gcc, no libFuzzer needed), as do a few hundred mutants of every seed
# (tests/support/include/jl2p/testing/mutations.hpp) through each library's readers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "JL2P_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(JL2P_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
# Coverage instrumentation of the libraries under test.
foreach(library jl2p_base jl2p_core jl2p_trajectory jl2p_retarget jl2p_hw)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -g)
  target_link_options(${library} INTERFACE -fsanitize=address,undefined)
endforeach()
set(targets mmm_motion mmm_model npy bvh annotations motion_text yaml trajectory_text)
set(index 1)
foreach(target IN LISTS targets)
  add_executable(fuzz_${target} fuzz_targets.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE JL2P_FUZZ_TARGET=${index})
  target_compile_options(fuzz_${target} PRIVATE ${JL2P_FUZZ_FLAGS})
  target_link_options(fuzz_${target} PRIVATE ${JL2P_FUZZ_FLAGS})
  target_link_libraries(fuzz_${target} PRIVATE jl2p_core jl2p_retarget jl2p_hw)
  math(EXPR index "${index} + 1")
endforeach()
