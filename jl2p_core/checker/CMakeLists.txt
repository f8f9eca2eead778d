# jl2p_checker: what a motion shows (steps, distance, turns, jumps, waves, ...), judged against
# a meaning: the ground truth of command following, for the corpus and the evaluation alike.
jl2p_add_library(jl2p_checker
  SOURCES src/arm_checks.cpp src/body_checks.cpp src/checker.cpp
  PUBLIC_DEPS jl2p_data)

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_checker_tests
    SOURCES tests/arm_checks_test.cpp tests/body_checks_test.cpp tests/checker_test.cpp
    DEPS jl2p_checker jl2p_corpus)
endif()
