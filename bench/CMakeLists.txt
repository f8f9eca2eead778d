# Google Benchmark programs for the hot paths; figures go to bench/RESULTS.md.
jl2p_add_benchmark(jl2p_bench_util SOURCES util_bench.cpp DEPS jl2p_core)
jl2p_add_benchmark(jl2p_bench_model SOURCES model_bench.cpp DEPS jl2p_core)
jl2p_add_benchmark(jl2p_bench_motion SOURCES motion_bench.cpp DEPS jl2p_core)
jl2p_add_benchmark(jl2p_bench_data SOURCES data_bench.cpp DEPS jl2p_core)
