jl2p_add_test(jl2p_trajectory_tests
  SOURCES
    joint_trajectory_test.cpp
    limit_bounds_test.cpp
    resample_test.cpp
    trajectory_io_test.cpp
  DEPS jl2p_trajectory nlohmann_json::nlohmann_json)
target_compile_definitions(jl2p_trajectory_tests PRIVATE
                           JL2P_FUZZ_DIR="${PROJECT_SOURCE_DIR}/jl2p_core/fuzz")
