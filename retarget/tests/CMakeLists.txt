jl2p_add_test(jl2p_retarget_tests
  SOURCES
    amplitude_fit_test.cpp
    example_robots_test.cpp
    fidelity_test.cpp
    fuzz_regression_test.cpp
    ik_test.cpp
    lafan_export_test.cpp
    mocap_input_test.cpp
    robot_model_test.cpp
    start_pose_test.cpp
    time_scaling_test.cpp
    urdf_export_test.cpp
  DEPS jl2p_retarget jl2p_fuzz_readers nlohmann_json::nlohmann_json Ceres::ceres
       jl2p_core)  # the fidelity test retargets the shipped model's motions (tests only)
# run/include for jl2p/run/defaults.hpp alone (header-only): the fidelity test runs the default
# model, whichever it is.
target_include_directories(jl2p_retarget_tests PRIVATE ${PROJECT_SOURCE_DIR}/trajectory/tests
                                                       ${PROJECT_SOURCE_DIR}/run/include)
target_compile_definitions(jl2p_retarget_tests PRIVATE JL2P_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
                                                  JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
