# jl2p_eval: APE/PCK metrics, the paired t-test, command following, the evaluation report and
# plots' data (jl2p eval), ablations (jl2p ablate), and the robot's motion seen as a person
# (jl2p eval --robot), which needs retarget's kinematics.
jl2p_add_library(jl2p_eval
  SOURCES
    src/ablation.cpp
    src/command_following.cpp
    src/command_list.cpp
    src/evaluate.cpp
    src/metrics.cpp
    src/report.cpp
    src/robot_view.cpp
    src/t_test.cpp
  PUBLIC_DEPS jl2p_training jl2p_checker jl2p_retarget)

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_eval_tests
    SOURCES
      tests/command_following_test.cpp
      tests/evaluate_test.cpp
      tests/metrics_test.cpp
      tests/report_test.cpp
      tests/robot_view_test.cpp
      tests/t_test_test.cpp
    DEPS jl2p_eval jl2p_corpus)
  target_include_directories(jl2p_eval_tests PRIVATE ${PROJECT_SOURCE_DIR}/retarget/tests)
  target_compile_definitions(jl2p_eval_tests PRIVATE JL2P_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
endif()
