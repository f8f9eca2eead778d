# jl2p_run: a sentence (or a motion, or a trajectory file) to the robot: model -> retarget ->
# hardware in one session, shared by `jl2p run` and the ROS node, and the robot's motion seen as
# a person for `jl2p eval --robot`. The library that joins the ML side to retarget and hw.
jl2p_add_library(jl2p_run
  SOURCES
    src/keep_timing.cpp
    src/launch.cpp
    src/pipeline.cpp
    src/robot_view.cpp
    src/service.cpp
  PUBLIC_DEPS jl2p_core jl2p_retarget jl2p_hw)

# An untrained model file (tests/run_test_model.hpp) that the CLI and ROS tests and the
# benchmark write; built whether or not the tests are.
jl2p_add_library(jl2p_run_test_model SOURCES tests/run_test_model.cpp PUBLIC_DEPS jl2p_core)
target_include_directories(jl2p_run_test_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_run_tests SOURCES tests/robot_view_test.cpp DEPS jl2p_run)
  target_include_directories(jl2p_run_tests PRIVATE ${PROJECT_SOURCE_DIR}/retarget/tests)
  target_compile_definitions(jl2p_run_tests PRIVATE JL2P_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
endif()
