# jl2p_run: a sentence (or a motion, or a trajectory file) to the robot: model -> retarget ->
# hardware in one session, shared by `jl2p run` and the ROS node. The library that joins
# inference (jl2p_model) to retarget and hw.
jl2p_add_library(jl2p_run
  SOURCES
    src/keep_timing.cpp
    src/launch.cpp
    src/session.cpp
    src/service.cpp
  PUBLIC_DEPS jl2p_model jl2p_retarget jl2p_hw)

# An untrained model file (tests/run_test_model.hpp) that the CLI and ROS tests and the
# benchmark write; built whether or not the tests are.
jl2p_add_library(jl2p_run_test_model SOURCES tests/run_test_model.cpp
                  PUBLIC_DEPS jl2p_model PRIVATE_DEPS jl2p_corpus)
target_include_directories(jl2p_run_test_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)
