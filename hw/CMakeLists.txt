# jl2p_hw: the hardware layer (sim, Modbus, bus servos, GPIO) and the safe trajectory executor.
# include/: the public API; src/: the executor and the config; backends/<name>/: each backend,
# with the reader of its own config section.
jl2p_add_library(jl2p_hw
  SOURCES
    src/hardware_interface.cpp
    src/clock.cpp
    src/backend_registry.cpp
    backends/sim/sim_hardware.cpp
    backends/sim/sim_backend.cpp
    src/safety_io.cpp
    src/gpio_safety_io.cpp
    src/execution.cpp
    src/execution_recorder.cpp
    src/tolerances.cpp
    src/trajectory_executor.cpp
    src/execution_log.cpp
    src/hardware_config.cpp
    backends/servo_bus/servo_protocol.cpp
    backends/servo_bus/dynamixel_protocol.cpp
    backends/servo_bus/feetech_protocol.cpp
    backends/servo_bus/serial_port.cpp
    backends/servo_bus/servo_bus_hardware.cpp
    backends/servo_bus/servo_bus_backend.cpp
    backends/modbus/modbus_hardware.cpp
    backends/modbus/modbus_backend.cpp
    src/hardware_session.cpp
    src/shared_hardware.cpp
    src/execution_summary.cpp
  PUBLIC_DEPS jl2p_trajectory
  PRIVATE_DEPS PkgConfig::MODBUS)
# Private: the executor's parts (src/, as "execution.hpp") and the backends (backends/<name>/,
# as "modbus/modbus_hardware.hpp"); include/ is what users of hw see.
target_include_directories(jl2p_hw PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/backends)
if(GPIOD_FOUND)
  target_link_libraries(jl2p_hw PRIVATE PkgConfig::GPIOD)
  target_compile_definitions(jl2p_hw PUBLIC JL2P_HAVE_GPIOD=1)
endif()

if(JL2P_BUILD_TESTS)
  add_subdirectory(tests)
endif()
