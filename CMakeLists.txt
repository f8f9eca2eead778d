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
# One binary for every machine of its architecture. On x86-64 the whole program is built for
# x86-64-v2 (SSE4.2, POPCNT: Intel Core since Nehalem, Atom, Celeron and Pentium since
# Silvermont, AMD since Bulldozer and Jaguar; the AVX-less Atom and Celeron boards of many robots
# among them), and only the neural-network kernels (jl2p/nn/kernels.hpp: the matrix products and
# the recurrent cells) come in AVX2 and AVX-512 sets too, chosen at run time from CPUID.
# x86-64-v3 as the baseline would give up those boards for little: with the kernels dispatched,
# training and generation run as fast as a -march=native build (bench/RESULTS.md, issue 25).
#
# One Eigen ABI: every translation unit sees Eigen with the settings Debian's libceres is built
# with (generic x86-64: 16-byte alignment, malloc already aligned), so an Eigen function or block
# shared with Ceres means the same on both sides. The kernels' units each have a private copy of
# Eigen under another name (jl2p_core/nn/src/kernels/kernel_set.inc).
#
# -ffp-contract=off keeps scalar arithmetic exactly IEEE (no fused multiply-adds the source did
# not ask for), so scalar results do not depend on the instruction set; the kernels' matrix
# products use FMA explicitly where the set has it and sum in their own order.
add_compile_options(-ffp-contract=off)
add_compile_definitions(EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(JL2P_KERNELS_X86 ON)
  add_compile_options(-march=x86-64-v2)
else()
  set(JL2P_KERNELS_X86 OFF)  # the generic kernel set only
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
# The Snowball stemmers (Debian's libstemmer-dev, no pkg-config file): how the plan model folds
# a word's inflections into one key (jl2p/text/lexicon.hpp).
find_path(STEMMER_INCLUDE_DIR libstemmer.h REQUIRED)
find_library(STEMMER_LIBRARY stemmer REQUIRED)
add_library(Stemmer::Stemmer UNKNOWN IMPORTED)
set_target_properties(Stemmer::Stemmer PROPERTIES IMPORTED_LOCATION "${STEMMER_LIBRARY}"
                                                  INTERFACE_INCLUDE_DIRECTORIES "${STEMMER_INCLUDE_DIR}")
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
add_subdirectory(trajectory)
add_subdirectory(retarget)
add_subdirectory(jl2p_core)
add_subdirectory(viz)
add_subdirectory(hw)
add_subdirectory(run)
add_subdirectory(fuzz)  # the reader lists for the tests; the libFuzzer targets with JL2P_FUZZ
add_subdirectory(nodes)

# The layering (docs/DESIGN.md, Architecture): hw plays trajectories without the IK solver, the
# robot-model parsers, the motion readers (pugixml) or the ML code; retarget and viz work without
# the ML code; inference (model) needs neither the corpus nor training, and `run` (the robot's
# front door) links inference only.
include(Jl2pLayering)
set(JL2P_ML_LIBRARIES jl2p_text jl2p_nn jl2p_data jl2p_checker jl2p_corpus jl2p_model
    jl2p_training jl2p_eval)
jl2p_forbid_links(jl2p_util FORBIDDEN jl2p_motion ${JL2P_ML_LIBRARIES} jl2p_trajectory
                  jl2p_retarget jl2p_hw jl2p_viz jl2p_run Ceres::ceres urdfdom::urdfdom_model
                  pugixml::pugixml)
jl2p_forbid_links(jl2p_motion FORBIDDEN ${JL2P_ML_LIBRARIES} jl2p_trajectory jl2p_retarget jl2p_hw
                  jl2p_viz jl2p_run Ceres::ceres urdfdom::urdfdom_model)
jl2p_forbid_links(jl2p_trajectory FORBIDDEN jl2p_motion ${JL2P_ML_LIBRARIES} jl2p_retarget jl2p_hw
                  Ceres::ceres pugixml::pugixml)
jl2p_forbid_links(jl2p_hw FORBIDDEN jl2p_motion ${JL2P_ML_LIBRARIES} jl2p_retarget Ceres::ceres
                  urdfdom::urdfdom_model pugixml::pugixml)
jl2p_forbid_links(jl2p_retarget FORBIDDEN ${JL2P_ML_LIBRARIES} jl2p_hw)
jl2p_forbid_links(jl2p_viz FORBIDDEN ${JL2P_ML_LIBRARIES} jl2p_hw)
jl2p_forbid_links(jl2p_text FORBIDDEN jl2p_motion jl2p_nn jl2p_data jl2p_trajectory jl2p_retarget
                  jl2p_hw)
jl2p_forbid_links(jl2p_nn FORBIDDEN jl2p_motion jl2p_text jl2p_data jl2p_trajectory jl2p_retarget
                  jl2p_hw)
jl2p_forbid_links(jl2p_data FORBIDDEN jl2p_nn jl2p_checker jl2p_corpus jl2p_model jl2p_training
                  jl2p_eval jl2p_trajectory jl2p_retarget jl2p_hw)
jl2p_forbid_links(jl2p_checker FORBIDDEN jl2p_nn jl2p_corpus jl2p_model jl2p_training jl2p_eval
                  jl2p_trajectory jl2p_retarget jl2p_hw)
jl2p_forbid_links(jl2p_corpus FORBIDDEN jl2p_nn jl2p_model jl2p_training jl2p_eval
                  jl2p_trajectory jl2p_retarget jl2p_hw)
jl2p_forbid_links(jl2p_model FORBIDDEN jl2p_checker jl2p_corpus jl2p_training jl2p_eval
                  jl2p_trajectory jl2p_retarget jl2p_hw Ceres::ceres)
jl2p_forbid_links(jl2p_training FORBIDDEN jl2p_checker jl2p_corpus jl2p_eval jl2p_trajectory
                  jl2p_retarget jl2p_hw Ceres::ceres)
jl2p_forbid_links(jl2p_eval FORBIDDEN jl2p_corpus jl2p_hw jl2p_run)
jl2p_forbid_links(jl2p_run FORBIDDEN jl2p_viz jl2p_checker jl2p_corpus jl2p_training jl2p_eval)
if(TARGET jl2p_node)  # the ROS node: inference only, like run
  jl2p_forbid_links(jl2p_node FORBIDDEN jl2p_viz jl2p_checker jl2p_corpus jl2p_training jl2p_eval)
endif()

if(JL2P_BUILD_TESTS)
  foreach(library jl2p_util jl2p_motion ${JL2P_ML_LIBRARIES} jl2p_trajectory jl2p_retarget jl2p_hw
          jl2p_viz jl2p_run)
    jl2p_add_link_alone_check(${library})
  endforeach()
  add_subdirectory(tests)
endif()
if(JL2P_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(Jl2pInstall)
