cmake_minimum_required(VERSION 3.25)
project(jl2p VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Joint Language-to-Pose: natural language to safe robot motion")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JL2P_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(JL2P_BUILD_TESTS "Build the GoogleTest suites" ON)
option(JL2P_WITH_MPI "Data-parallel training over MPI where it is installed" ON)
option(JL2P_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(JL2P_NATIVE "Optimise for the CPU of the building machine (-march=native)" ON)

option(JL2P_AVX512 "With JL2P_NATIVE, also use AVX-512 where the CPU has it" ON)

# jl2p is built from source on the machine that runs it (a robot computer builds its own), so
# the default is to use its whole instruction set: Eigen's kernels run 2-3x faster with AVX2/FMA
# than with the SSE2 baseline, and AVX-512 makes the hidden-1024 training step about 1.6x faster
# again on this project's machines (bench/RESULTS.md). Set for every target alike, so that Eigen code
# inlined in different targets agrees. -ffp-contract=off keeps scalar arithmetic exactly IEEE
# (no fused multiply-adds the source did not ask for), so scalar results do not depend on the
# CPU the build targets (matrix products still sum in an order that depends on the instruction
# set); Eigen's kernels use FMA instructions explicitly and keep their speed.
add_compile_options(-ffp-contract=off)
if(JL2P_NATIVE)
  add_compile_options(-march=native)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS -march=native)
  check_cxx_source_compiles("#ifndef __AVX512F__\n#error no AVX-512\n#endif\nint main() { return 0; }" JL2P_CPU_HAS_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
  if(NOT JL2P_AVX512)
    add_compile_options(-mno-avx512f)
  elseif(JL2P_CPU_HAS_AVX512 AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12's own AVX-512 headers trip -Wuninitialized and -Wmaybe-uninitialized once inlined
    # (GCC bug 105593, fixed in 13). The sanitizer build of scripts/test.sh sets
    # JL2P_AVX512=OFF and keeps both warnings as errors; it builds at -O1, where
    # -Wmaybe-uninitialized sees less than at -O3, so the check there is weaker, not absent.
    add_compile_options(-Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Jl2pTargets)

# ---- dependencies (all from Debian 12's packages; scripts/install-deps.sh) ----
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(pugixml 1.13 REQUIRED)
find_package(urdfdom REQUIRED)  # URDF robot models (retarget)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
if(JL2P_WITH_MPI)
  find_package(MPI COMPONENTS CXX)  # Debian's libopenmpi-dev: mpirun -np N jl2p train
endif()
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus>=3.1)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip>=1.7)
# libgpiod is optional: the GPIO backend is only built where the library is found.
pkg_check_modules(GPIOD IMPORTED_TARGET libgpiod>=1.6)
if(GPIOD_FOUND)
  message(STATUS "jl2p: libgpiod ${GPIOD_VERSION} found: GPIO enable/e-stop backend is built")
else()
  message(STATUS "jl2p: libgpiod not found: GPIO backend is NOT built (fake GPIO only)")
endif()

if(JL2P_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()
if(JL2P_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Paths tests use to find shared data and the built CLI.
set(JL2P_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Read-only shared data (real KIT-ML samples); tests skip when absent")

# ---- the libraries, in data-flow order, then the nodes that wire them ----
add_subdirectory(base)
add_subdirectory(jl2p_core)
add_subdirectory(trajectory)
add_subdirectory(retarget)
add_subdirectory(viz)
add_subdirectory(hw)
add_subdirectory(run)
if(JL2P_FUZZ)
  add_subdirectory(jl2p_core/fuzz)
endif()
add_subdirectory(nodes)

# The layering (docs/DESIGN.md, Architecture): hw plays trajectories without the IK solver, the
# robot-model parsers or the ML code; retarget and viz work without the ML code.
include(Jl2pLayering)
jl2p_forbid_links(jl2p_base FORBIDDEN jl2p_core jl2p_trajectory jl2p_retarget jl2p_hw jl2p_viz
                  jl2p_run Ceres::ceres urdfdom::urdfdom_model)
jl2p_forbid_links(jl2p_trajectory FORBIDDEN jl2p_core jl2p_retarget jl2p_hw Ceres::ceres)
jl2p_forbid_links(jl2p_hw FORBIDDEN jl2p_core jl2p_retarget Ceres::ceres urdfdom::urdfdom_model)
jl2p_forbid_links(jl2p_retarget FORBIDDEN jl2p_core jl2p_hw)
jl2p_forbid_links(jl2p_viz FORBIDDEN jl2p_core jl2p_hw)
jl2p_forbid_links(jl2p_core FORBIDDEN jl2p_trajectory jl2p_retarget jl2p_hw Ceres::ceres)
jl2p_forbid_links(jl2p_run FORBIDDEN jl2p_viz)

if(JL2P_BUILD_TESTS)
  foreach(library jl2p_base jl2p_core jl2p_trajectory jl2p_retarget jl2p_hw jl2p_viz jl2p_run)
    jl2p_add_link_alone_check(${library})
  endforeach()
  add_subdirectory(tests)
endif()
if(JL2P_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(Jl2pInstall)
