# Shared test helpers, and the tests of the `jl2p` program as a user runs it.
add_library(jl2p_test_support STATIC support/src/process.cpp support/src/temp_dir.cpp
                                     support/src/shared_data.cpp support/src/cli.cpp)
target_include_directories(jl2p_test_support PUBLIC support/include)
target_link_libraries(jl2p_test_support PUBLIC GTest::gtest)
# "jl2p/testing/sanitizers.hpp": the statistical tests run fewer samples in the sanitizer build.
target_compile_definitions(jl2p_test_support PUBLIC
                           JL2P_TESTS_UNDER_SANITIZERS=$<BOOL:${JL2P_SANITIZE}>)
jl2p_configure_target(jl2p_test_support)

jl2p_add_cli_test(jl2p_cli_tests SOURCES cli/cli_test.cpp DEPS jl2p_core)
# The numeric option checks as properties over random values (compiled from nodes/jl2p/).
jl2p_add_test(jl2p_option_checks_tests
  SOURCES cli/option_checks_test.cpp ${PROJECT_SOURCE_DIR}/nodes/jl2p/option_checks.cpp
  DEPS jl2p_retarget CLI11::CLI11)
target_include_directories(jl2p_option_checks_tests PRIVATE ${PROJECT_SOURCE_DIR}/nodes/jl2p)
target_compile_definitions(jl2p_cli_tests PRIVATE JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The README's tour, run as written.
jl2p_add_cli_test(jl2p_readme_tour_tests SOURCES cli/readme_tour_test.cpp DEPS jl2p_motion)
target_compile_definitions(jl2p_readme_tour_tests PRIVATE JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

jl2p_add_cli_test(jl2p_data_cli_tests SOURCES cli/data_cli_test.cpp DEPS jl2p_core)
# The hand-written command lists: read by eval-commands, named by no program or training source.
jl2p_add_cli_test(jl2p_hand_written_lists_tests SOURCES cli/hand_written_lists_test.cpp
                  DEPS jl2p_motion)
target_compile_definitions(jl2p_hand_written_lists_tests PRIVATE
                           JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jl2p_add_cli_test(jl2p_model_cli_tests SOURCES cli/model_cli_test.cpp DEPS jl2p_core)
# mpirun -np 2 jl2p train on loopback (skipped without mpirun; a build without MPI must refuse).
jl2p_add_cli_test(jl2p_mpi_train_cli_tests SOURCES cli/mpi_train_cli_test.cpp DEPS jl2p_core)
find_program(JL2P_MPIEXEC_PROGRAM NAMES mpiexec mpirun)
if(JL2P_MPIEXEC_PROGRAM)
  target_compile_definitions(jl2p_mpi_train_cli_tests PRIVATE
                             JL2P_MPIEXEC="${JL2P_MPIEXEC_PROGRAM}")
endif()
if(MPI_CXX_FOUND)
  target_compile_definitions(jl2p_mpi_train_cli_tests PRIVATE JL2P_MPI_BUILT_IN)
endif()

jl2p_add_cli_test(jl2p_retarget_cli_tests SOURCES cli/retarget_cli_test.cpp
                  DEPS jl2p_core jl2p_retarget)
target_include_directories(jl2p_retarget_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/retarget/tests
                                                          ${PROJECT_SOURCE_DIR}/trajectory/tests)
target_compile_definitions(jl2p_retarget_cli_tests PRIVATE
                           JL2P_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

jl2p_add_cli_test(jl2p_hw_cli_tests SOURCES cli/hw_cli_test.cpp DEPS jl2p_core)
target_compile_definitions(jl2p_hw_cli_tests PRIVATE
                           JL2P_HARDWARE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config/hardware"
                           JL2P_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

jl2p_add_cli_test(jl2p_eval_cli_tests SOURCES cli/eval_cli_test.cpp DEPS jl2p_core)

jl2p_add_cli_test(jl2p_run_cli_tests SOURCES cli/run_cli_test.cpp
                  DEPS jl2p_core jl2p_retarget jl2p_run_test_model)
target_compile_definitions(jl2p_run_cli_tests PRIVATE
                           JL2P_HARDWARE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config/hardware"
                           JL2P_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots"
                           JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

jl2p_add_cli_test(jl2p_viz_cli_tests SOURCES cli/viz_cli_test.cpp
                  DEPS jl2p_core nlohmann_json::nlohmann_json)
target_include_directories(jl2p_viz_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/retarget/tests)
target_compile_definitions(jl2p_viz_cli_tests PRIVATE
                           JL2P_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")

# PyTorch cross-check of the model (skipped without python3-torch).
add_subdirectory(torch)

add_subdirectory(ros)
