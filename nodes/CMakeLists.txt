# Sentence to robot (model -> retarget -> hardware), shared by `jl2p run` and the ROS node.
jl2p_add_library(jl2p_run SOURCES jl2p/run_pipeline.cpp jl2p/run_launch.cpp jl2p/run_service.cpp
                 PUBLIC_DEPS jl2p_core jl2p_retarget jl2p_hw)
target_include_directories(jl2p_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/jl2p)
# An untrained model file (run_test_model.hpp) that
# the CLI and ROS tests and the benchmark write.
jl2p_add_library(jl2p_run_test_model SOURCES jl2p/run_test_model.cpp PUBLIC_DEPS jl2p_core)
target_include_directories(jl2p_run_test_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/jl2p)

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
  jl2p/run_command.cpp
  jl2p/plot_command.cpp
  jl2p/render_command.cpp
  jl2p/option_checks.cpp)
target_link_libraries(jl2p PRIVATE jl2p_core jl2p_retarget jl2p_hw jl2p_viz jl2p_run CLI11::CLI11)
target_compile_definitions(jl2p PRIVATE JL2P_VERSION="${PROJECT_VERSION}"
                                        JL2P_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                                        JL2P_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jl2p_configure_target(jl2p)
install(TARGETS jl2p RUNTIME DESTINATION bin)

# The ROS 1 node, where roscpp and the message packages are installed (Debian's lib*-dev).
add_subdirectory(ros)
