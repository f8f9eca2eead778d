# jl2p_node against a real roscore (skipped where ROS or the node is not installed).
jl2p_add_test(jl2p_ros_node_tests SOURCES ros_node_test.cpp DEPS jl2p_core jl2p_retarget jl2p_run_test_model)
target_compile_definitions(jl2p_ros_node_tests PRIVATE
                           JL2P_HARDWARE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config/hardware"
                           JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           JL2P_CLI_BIN="$<TARGET_FILE:jl2p>")
add_dependencies(jl2p_ros_node_tests jl2p)
if(TARGET jl2p_node)
  target_compile_definitions(jl2p_ros_node_tests PRIVATE JL2P_NODE_PATH="$<TARGET_FILE:jl2p_node>")
  add_dependencies(jl2p_ros_node_tests jl2p_node)
else()
  target_compile_definitions(jl2p_ros_node_tests PRIVATE JL2P_NODE_PATH="")
endif()

# jl2p run --bag, read back with rosbag (where librosbag is; C++17 for the message headers).
if(TARGET jl2p_ros_bag)
  jl2p_add_cli_test(jl2p_run_bag_tests SOURCES run_bag_test.cpp DEPS jl2p_ros_bag)
  set_target_properties(jl2p_run_bag_tests PROPERTIES CXX_STANDARD 17)
endif()
