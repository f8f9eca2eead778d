# jl2p_util: errors and exit codes, files written atomically, reading files, CSV, YAML, JSON,
# .npy, binary files, logging, progress, signals, UTF-8, where the shipped files are.
jl2p_add_library(jl2p_util
  SOURCES
    src/atomic_file.cpp
    src/binary_file.cpp
    src/csv.cpp
    src/data_dir.cpp
    src/error.cpp
    src/log.cpp
    src/npy.cpp
    src/progress.cpp
    src/read_file.cpp
    src/stop_signal.cpp
    src/yaml.cpp
    src/text.cpp
    src/utf8.cpp
  PUBLIC_DEPS Eigen3::Eigen yaml-cpp Threads::Threads
  PRIVATE_DEPS ZLIB::ZLIB nlohmann_json::nlohmann_json)

# Where the shipped files are when the program runs from this build (jl2p/util/data_dir.hpp).
set_source_files_properties(src/data_dir.cpp PROPERTIES COMPILE_DEFINITIONS
                            "JL2P_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";JL2P_BUILD_DIR=\"${PROJECT_BINARY_DIR}\"")

if(JL2P_BUILD_TESTS)
  jl2p_add_test(jl2p_util_tests
    SOURCES
      tests/atomic_file_test.cpp
      tests/stop_signal_test.cpp
      tests/binary_file_test.cpp
      tests/csv_test.cpp
      tests/fuzz_regression_test.cpp
      tests/npy_test.cpp
      tests/progress_test.cpp
      tests/yaml_test.cpp
      tests/utf8_test.cpp
    DEPS jl2p_util jl2p_fuzz_readers)
endif()
