# Google Benchmark programs for the hot paths; figures go to bench/RESULTS.md.
jl2p_add_benchmark(jl2p_bench_util SOURCES util_bench.cpp DEPS jl2p_motion)
jl2p_add_benchmark(jl2p_bench_model SOURCES model_bench.cpp DEPS jl2p_core)
jl2p_add_benchmark(jl2p_bench_motion SOURCES motion_bench.cpp DEPS jl2p_core)  # synthetic motions
jl2p_add_benchmark(jl2p_bench_data SOURCES data_bench.cpp DEPS jl2p_core)
jl2p_add_benchmark(jl2p_bench_hw SOURCES hw_bench.cpp ${PROJECT_SOURCE_DIR}/hw/tests/modbus_test_server.cpp DEPS jl2p_hw PkgConfig::MODBUS)
# hw/src, hw/backends: the sim, the Modbus backend and the bus-servo codecs, private to jl2p_hw,
# are benchmarked on their own.
target_include_directories(jl2p_bench_hw PRIVATE ${PROJECT_SOURCE_DIR}/hw/tests
                                                 ${PROJECT_SOURCE_DIR}/hw/src
                                                 ${PROJECT_SOURCE_DIR}/hw/backends)
jl2p_add_benchmark(jl2p_bench_retarget SOURCES retarget_bench.cpp DEPS jl2p_retarget)
target_include_directories(jl2p_bench_retarget PRIVATE ${PROJECT_SOURCE_DIR}/retarget/tests)
target_compile_definitions(jl2p_bench_retarget PRIVATE JL2P_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
jl2p_add_benchmark(jl2p_bench_eval SOURCES eval_bench.cpp DEPS jl2p_core)
# Not a benchmark: writes jl2p's outputs and gradients on a fixed batch for torch_reference.py.
add_executable(jl2p_model_reference_dump model_reference_dump.cpp)
target_link_libraries(jl2p_model_reference_dump PRIVATE jl2p_core CLI11::CLI11)
jl2p_configure_target(jl2p_model_reference_dump)
# Not a benchmark: the command-following ceiling of a deterministic model on a corpus.
add_executable(jl2p_following_ceiling following_ceiling.cpp)
target_link_libraries(jl2p_following_ceiling PRIVATE jl2p_core CLI11::CLI11)
jl2p_configure_target(jl2p_following_ceiling)
jl2p_add_benchmark(jl2p_bench_viz SOURCES viz_bench.cpp DEPS jl2p_viz)
target_include_directories(jl2p_bench_viz PRIVATE ${PROJECT_SOURCE_DIR}/retarget/tests)
target_compile_definitions(jl2p_bench_viz PRIVATE JL2P_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
include(run_bench.cmake)  # jl2p_bench_run: sentence -> JointTrajectory (with ROS messages where found)
# Not a benchmark: the retargeting fidelity measures of 8 sentences (bench/retarget_fidelity.sh).
add_executable(jl2p_retarget_fidelity retarget_fidelity.cpp)
target_link_libraries(jl2p_retarget_fidelity PRIVATE jl2p_core jl2p_retarget CLI11::CLI11)
target_include_directories(jl2p_retarget_fidelity PRIVATE ${PROJECT_SOURCE_DIR}/retarget/tests)
jl2p_configure_target(jl2p_retarget_fidelity)
# Not a benchmark: a controller's interpolation between resampled points against the limits.
add_executable(jl2p_interpolation_limits interpolation_limits.cpp)
target_link_libraries(jl2p_interpolation_limits PRIVATE jl2p_core jl2p_retarget CLI11::CLI11)
target_include_directories(jl2p_interpolation_limits PRIVATE ${PROJECT_SOURCE_DIR}/trajectory/tests)
target_compile_definitions(jl2p_interpolation_limits PRIVATE JL2P_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
jl2p_configure_target(jl2p_interpolation_limits)
