# jl2p_bench_run (bench/run_bench.cpp): command received -> JointTrajectory ready to publish.
jl2p_add_benchmark(jl2p_bench_run SOURCES run_bench.cpp DEPS jl2p_run jl2p_run_test_model)
target_compile_definitions(jl2p_bench_run PRIVATE JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET jl2p_ros_messages)
  # With the node's message conversion and serialisation; C++17 like nodes/ros.
  target_link_libraries(jl2p_bench_run PRIVATE jl2p_ros_messages)
  target_compile_definitions(jl2p_bench_run PRIVATE JL2P_HAVE_ROS=1)
  set_target_properties(jl2p_bench_run PROPERTIES CXX_STANDARD 17)
endif()
