# jl2p_base: what every other library uses: errors, files, CSV, YAML, logging (util) and the
# human motion on the KIT skeleton: its readers (CSV, JSON, BVH of several namings, MMM XML,
# HumanML3D .npy), writers, resampling,
# rigid bones and the 68-d features (motion).
jl2p_add_library(jl2p_base
  SOURCES
    src/util/atomic_file.cpp
    src/util/binary_file.cpp
    src/util/csv.cpp
    src/util/data_dir.cpp
    src/util/error.cpp
    src/util/log.cpp
    src/util/npy.cpp
    src/util/progress.cpp
    src/util/read_file.cpp
    src/util/stop_signal.cpp
    src/util/yaml.cpp
    src/util/text.cpp
    src/util/utf8.cpp
    src/motion/bvh.cpp
    src/motion/features.cpp
    src/motion/motion.cpp
    src/motion/mmm.cpp
    src/motion/motion_io.cpp
    src/motion/normaliser.cpp
    src/motion/joint_array.cpp
    src/motion/resample.cpp
    src/motion/rigid_bones.cpp
    src/motion/skeleton.cpp
    src/motion/skeleton_map.cpp
  PUBLIC_DEPS Eigen3::Eigen yaml-cpp Threads::Threads
  PRIVATE_DEPS ZLIB::ZLIB nlohmann_json::nlohmann_json pugixml::pugixml)

# Where the shipped files are when the program runs from this build (jl2p/util/data_dir.hpp).
set_source_files_properties(src/util/data_dir.cpp PROPERTIES COMPILE_DEFINITIONS
                            "JL2P_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";JL2P_BUILD_DIR=\"${PROJECT_BINARY_DIR}\"")

if(JL2P_BUILD_TESTS)
  add_subdirectory(tests)
endif()
