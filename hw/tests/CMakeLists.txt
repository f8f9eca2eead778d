jl2p_add_test(jl2p_hw_tests
  SOURCES sim_hardware_test.cpp hardware_config_test.cpp trajectory_executor_test.cpp
    fuzz_regression_test.cpp backend_registry_test.cpp
    servo_protocol_test.cpp servo_bus_hardware_test.cpp fake_servo_bus.cpp
    modbus_hardware_test.cpp modbus_test_server.cpp child_process.cpp
    gpio_safety_io_test.cpp hardware_session_test.cpp
  DEPS jl2p_hw jl2p_retarget jl2p_fuzz_readers)  # jl2p_retarget: the shipped robots a config is matched against
target_compile_definitions(jl2p_hw_tests PRIVATE
  JL2P_HARDWARE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config/hardware"
  JL2P_HW_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  JL2P_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")
target_link_libraries(jl2p_hw_tests PRIVATE util PkgConfig::MODBUS)  # openpty, the test server
# The backends, their codecs and the executor's parts are private to jl2p_hw (hw/backends,
# hw/src) and tested on their own.
target_include_directories(jl2p_hw_tests PRIVATE ${PROJECT_SOURCE_DIR}/hw/src
                                                 ${PROJECT_SOURCE_DIR}/hw/backends)
if(GPIOD_FOUND)
  target_link_libraries(jl2p_hw_tests PRIVATE PkgConfig::GPIOD)  # to find simulated chips
endif()
