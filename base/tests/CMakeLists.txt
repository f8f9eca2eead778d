jl2p_add_test(jl2p_base_util_tests
  SOURCES
    util/atomic_file_test.cpp
    util/stop_signal_test.cpp
    util/binary_file_test.cpp
    util/csv_test.cpp
    util/npy_test.cpp
    util/progress_test.cpp
    util/yaml_test.cpp
    util/utf8_test.cpp
  DEPS jl2p_base)

jl2p_add_test(jl2p_base_motion_tests
  SOURCES
    motion/skeleton_test.cpp
    motion/motion_test.cpp
    motion/motion_io_test.cpp
    motion/bvh_test.cpp
    motion/mmm_test.cpp
    motion/joint_array_test.cpp
    motion/skeleton_map_test.cpp
    motion/features_test.cpp
    motion/resample_test.cpp
    motion/rigid_bones_test.cpp
  DEPS jl2p_base)

jl2p_add_test(jl2p_base_fuzz_tests SOURCES fuzz/fuzz_regression_test.cpp
              DEPS jl2p_base jl2p_fuzz_readers)
