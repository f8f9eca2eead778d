# The programs users run. They parse arguments and wire the libraries together; the logic
# lives in the libraries.
add_executable(jl2p
  jl2p/main.cpp
  jl2p/command_registry.cpp
  jl2p/commands.cpp
  jl2p/interrupt.cpp
  jl2p/train_command.cpp
  jl2p/generate_command.cpp
  jl2p/data_command.cpp
  jl2p/eval_command.cpp
  jl2p/ablate_command.cpp
  jl2p/version_command.cpp
  jl2p/hw_command.cpp
  jl2p/retarget_command.cpp
  jl2p/robot_command.cpp
  jl2p/run_command.cpp
  jl2p/plot_command.cpp
  jl2p/render_command.cpp
  jl2p/option_checks.cpp
  jl2p/motion_input.cpp)
target_link_libraries(jl2p PRIVATE jl2p_core jl2p_retarget jl2p_hw jl2p_viz jl2p_run CLI11::CLI11)
target_compile_definitions(jl2p PRIVATE JL2P_VERSION="${PROJECT_VERSION}"
                                        JL2P_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
jl2p_configure_target(jl2p)
install(TARGETS jl2p RUNTIME DESTINATION bin)

# The ROS 1 node, where roscpp and the message packages are installed (Debian's lib*-dev).
add_subdirectory(ros)
