# jl2p_retarget: robot models, human-to-robot mapping, Ceres IK under limits, trajectories.
jl2p_add_library(jl2p_retarget
  SOURCES src/joint_trajectory.cpp
  PUBLIC_DEPS jl2p_core
  PRIVATE_DEPS Ceres::ceres)

if(JL2P_BUILD_TESTS)
  add_subdirectory(tests)
endif()
