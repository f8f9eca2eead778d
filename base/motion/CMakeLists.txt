# jl2p_motion: the human motion on the KIT skeleton: its readers (CSV, JSON, BVH of several
# namings, MMM XML, HumanML3D .npy), writers, resampling, rigid bones and the 68-d features.
jl2p_add_library(jl2p_motion
  SOURCES
    src/bvh.cpp
    src/features.cpp
    src/motion.cpp
    src/mmm.cpp
    src/motion_io.cpp
    src/normaliser.cpp
    src/joint_array.cpp
    src/resample.cpp
    src/rigid_bones.cpp
    src/skeleton.cpp
    src/skeleton_map.cpp
  PUBLIC_DEPS jl2p_util
  PRIVATE_DEPS nlohmann_json::nlohmann_json pugixml::pugixml)

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_motion_tests
    SOURCES
      tests/skeleton_test.cpp
      tests/motion_test.cpp
      tests/motion_io_test.cpp
      tests/bvh_test.cpp
      tests/fuzz_regression_test.cpp
      tests/mmm_test.cpp
      tests/joint_array_test.cpp
      tests/skeleton_map_test.cpp
      tests/features_test.cpp
      tests/resample_test.cpp
      tests/rigid_bones_test.cpp
    DEPS jl2p_motion jl2p_fuzz_readers)
endif()
