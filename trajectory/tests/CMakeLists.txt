jl2p_add_test(jl2p_trajectory_tests
  SOURCES
    joint_trajectory_test.cpp
    limit_bounds_test.cpp
    resample_test.cpp
    sampler_test.cpp
    trajectory_io_test.cpp
    fuzz_regression_test.cpp
  DEPS jl2p_trajectory jl2p_fuzz_readers nlohmann_json::nlohmann_json)
