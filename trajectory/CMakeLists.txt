# jl2p_trajectory: what retargeting produces and the hardware plays: JointTrajectory, JointLimits,
# JointKind, the limit bounds of a step, the two ways between points (resampling under limits,
# the sampler the executor draws with) and the trajectory files.
jl2p_add_library(jl2p_trajectory
  SOURCES
    src/joint_kind.cpp
    src/joint_trajectory.cpp
    src/limit_bounds.cpp
    src/resample.cpp
    src/sampler.cpp
    src/trajectory_io.cpp
  PUBLIC_DEPS jl2p_util
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

if(JL2P_BUILD_TESTS)
  add_subdirectory(tests)
endif()
