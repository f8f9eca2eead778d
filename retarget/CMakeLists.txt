# jl2p_retarget: robot models, human-to-robot mapping, Ceres IK under limits, time scaling and
# amplitude fitting.
jl2p_add_library(jl2p_retarget
  SOURCES
    src/amplitude_fit.cpp
    src/ik_solver.cpp
    src/ik_trajectory.cpp
    src/kinematics.cpp
    src/lafan_export.cpp
    src/mapping.cpp
    src/retarget.cpp
    src/robot_catalog.cpp
    src/robot_loaders.cpp
    src/robot_model.cpp
    src/start_pose.cpp
    src/time_scaling.cpp
    src/urdf_export.cpp
  PUBLIC_DEPS jl2p_trajectory jl2p_motion
  PRIVATE_DEPS Ceres::ceres urdfdom::urdfdom_model)
# Where `--robot NAME` finds config/robots/NAME_mapping.yaml when run from outside the tree.

if(JL2P_BUILD_TESTS)
  add_subdirectory(tests)
endif()
