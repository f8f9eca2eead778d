# jl2p_hw: the hardware layer (sim, Modbus, bus servos, GPIO) and the safe trajectory executor.
jl2p_add_library(jl2p_hw
  SOURCES
    src/hardware_interface.cpp
    src/clock.cpp
    src/sim_hardware.cpp
    src/safety_io.cpp
    src/gpio_safety_io.cpp
    src/trajectory_sampler.cpp
    src/execution.cpp
    src/execution_recorder.cpp
    src/tolerances.cpp
    src/trajectory_executor.cpp
    src/execution_log.cpp
    src/hardware_config.cpp
    src/servo_protocol.cpp
    src/dynamixel_protocol.cpp
    src/feetech_protocol.cpp
    src/serial_port.cpp
    src/servo_bus_hardware.cpp
    src/modbus_hardware.cpp
    src/hardware_session.cpp
    src/shared_hardware.cpp
    src/execution_summary.cpp
  PUBLIC_DEPS jl2p_trajectory
  PRIVATE_DEPS PkgConfig::MODBUS)
if(GPIOD_FOUND)
  target_link_libraries(jl2p_hw PRIVATE PkgConfig::GPIOD)
  target_compile_definitions(jl2p_hw PUBLIC JL2P_HAVE_GPIOD=1)
endif()

if(JL2P_BUILD_TESTS)
  add_subdirectory(tests)
endif()
