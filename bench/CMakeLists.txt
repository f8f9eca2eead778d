# Google Benchmark programs for the hot paths; figures go to bench/RESULTS.md.
jl2p_add_benchmark(jl2p_bench_util SOURCES util_bench.cpp DEPS jl2p_core)
jl2p_add_benchmark(jl2p_bench_model SOURCES model_bench.cpp DEPS jl2p_core)
jl2p_add_benchmark(jl2p_bench_motion SOURCES motion_bench.cpp DEPS jl2p_core)
jl2p_add_benchmark(jl2p_bench_data SOURCES data_bench.cpp DEPS jl2p_core)
jl2p_add_benchmark(jl2p_bench_hw SOURCES hw_bench.cpp ${PROJECT_SOURCE_DIR}/hw/tests/modbus_test_server.cpp DEPS jl2p_hw PkgConfig::MODBUS)
target_include_directories(jl2p_bench_hw PRIVATE ${PROJECT_SOURCE_DIR}/hw/tests)
