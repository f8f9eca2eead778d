jl2p_add_test(jl2p_hw_tests
  SOURCES sim_hardware_test.cpp hardware_config_test.cpp trajectory_executor_test.cpp
    servo_protocol_test.cpp servo_bus_hardware_test.cpp fake_servo_bus.cpp
  DEPS jl2p_hw)
target_compile_definitions(jl2p_hw_tests PRIVATE
  JL2P_HARDWARE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config/hardware")
target_link_libraries(jl2p_hw_tests PRIVATE util)  # openpty
