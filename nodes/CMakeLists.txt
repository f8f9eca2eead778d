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
  jl2p/eval_commands_command.cpp
  jl2p/ablate_command.cpp
  jl2p/version_command.cpp
  jl2p/hw_command.cpp
  jl2p/retarget_command.cpp
  jl2p/robot_command.cpp
  jl2p/run_command.cpp
  jl2p/plot_command.cpp
  jl2p/render_command.cpp
  jl2p/option_checks.cpp
  jl2p/motion_input.cpp
  jl2p/mpi_training_group.cpp)
target_link_libraries(jl2p PRIVATE jl2p_core jl2p_retarget jl2p_hw jl2p_viz jl2p_run CLI11::CLI11)
# Data-parallel training (mpirun -np N jl2p train) where MPI was found (the top CMakeLists.txt);
# without it a job of several ranks is refused.
if(MPI_CXX_FOUND)
  target_link_libraries(jl2p PRIVATE MPI::MPI_CXX)
  # The C API only: OpenMPI's and MPICH's deprecated C++ bindings stay out.
  target_compile_definitions(jl2p PRIVATE JL2P_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  message(STATUS "jl2p train: data-parallel over MPI ${MPI_CXX_VERSION} (${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "jl2p train: no MPI (install libopenmpi-dev for mpirun -np N jl2p train)")
endif()
target_compile_definitions(jl2p PRIVATE JL2P_VERSION="${PROJECT_VERSION}"
                                        JL2P_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
jl2p_configure_target(jl2p)
install(TARGETS jl2p RUNTIME DESTINATION bin)

# The ROS 1 node, where roscpp and the message packages are installed (Debian's lib*-dev).
add_subdirectory(ros)
