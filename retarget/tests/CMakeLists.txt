jl2p_add_test(jl2p_retarget_tests
  SOURCES
    joint_trajectory_test.cpp
    robot_model_test.cpp
    trajectory_io_test.cpp
  DEPS jl2p_retarget nlohmann_json::nlohmann_json Ceres::ceres)
