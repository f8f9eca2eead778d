# The lists of every reader of untrusted bytes, one per library (include/jl2p/fuzz/*_readers.hpp):
# for the libFuzzer targets below and for each library's replay tests, which run the saved
# inputs of corpus/ (the seeds) and regressions/ (inputs that once crashed a reader) and their
# mutants through the same readers in every build.
add_library(jl2p_fuzz_readers INTERFACE)
target_include_directories(jl2p_fuzz_readers INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_definitions(jl2p_fuzz_readers INTERFACE JL2P_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# libFuzzer targets (clang only), one per library's readers:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DJL2P_FUZZ=ON
#         -DJL2P_BUILD_TESTS=OFF -DJL2P_BUILD_BENCHMARKS=OFF
#   ninja -C build-fuzz fuzz_motion
#   ./build-fuzz/fuzz/fuzz_motion /tmp/motion-work fuzz/corpus/bvh fuzz/corpus/mmm_motion -max_total_time=120
# An input that crashes a reader goes under regressions/<format>/, where the library's
# FuzzRegressions test replays it from then on.
option(JL2P_FUZZ "Build the libFuzzer targets of the file readers (clang only)" OFF)
if(NOT JL2P_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "JL2P_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(JL2P_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g)
foreach(library util motion data trajectory retarget hw)
  # Coverage instrumentation of the library under test.
  target_compile_options(jl2p_${library} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -g)
  target_link_options(jl2p_${library} INTERFACE -fsanitize=address,undefined)
  add_executable(fuzz_${library} fuzz_${library}.cpp)
  target_compile_options(fuzz_${library} PRIVATE ${JL2P_FUZZ_FLAGS})
  target_link_options(fuzz_${library} PRIVATE ${JL2P_FUZZ_FLAGS})
  target_link_libraries(fuzz_${library} PRIVATE jl2p_${library} jl2p_fuzz_readers)
endforeach()
