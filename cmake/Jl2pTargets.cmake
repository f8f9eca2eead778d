# Helpers shared by every target of the project, so each library's CMakeLists stays short.

# Warnings are errors on our own code (dependencies are included as SYSTEM headers).
set(JL2P_WARNING_FLAGS -Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string operator+ at -O2 and above, a known
# false positive (GCC bug 105329); it is fixed in GCC 13.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND JL2P_WARNING_FLAGS -Wno-restrict)
endif()
set(JL2P_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)

# Applies the project's compile options to one of our targets.
function(jl2p_configure_target target)
  target_compile_options(${target} PRIVATE ${JL2P_WARNING_FLAGS})
  if(JL2P_SANITIZE)
    target_compile_options(${target} PRIVATE ${JL2P_SANITIZER_FLAGS})
    target_link_options(${target} PRIVATE ${JL2P_SANITIZER_FLAGS})
  endif()
endfunction()

# jl2p_add_library(NAME SOURCES... DEPS...): a library with public headers in include/.
function(jl2p_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                     PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  jl2p_configure_target(${name})
endfunction()

# jl2p_add_test(NAME SOURCES... DEPS... [ONE_PROCESS_SUITES suite...]): one gtest executable,
# every test discovered by ctest as its own entry. A suite named in ONE_PROCESS_SUITES, whose
# fixture is costly (it trains a model in SetUpTestSuite), runs as one ctest entry, so that
# fixture is made once, not once per test.
function(jl2p_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;ONE_PROCESS_SUITES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} jl2p_test_support GTest::gtest GTest::gmock
                                        GTest::gtest_main)
  jl2p_configure_target(${name})
  if(JL2P_SANITIZE)
    # The tests' own code compiles at -O0 in the sanitizer build: with UBSan, -O1 takes twice as
    # long to compile. The libraries keep the build's -O1, but inline code of their headers that
    # a test instantiates (Eigen, Motion::joint) may be linked from the test's -O0 copy for the
    # libraries' calls too, so some tests run slower (docs/development.md).
    target_compile_options(${name} PRIVATE -O0)
  endif()
  set(environment "JL2P_SHARED_DATA=${JL2P_SHARED_DATA_DIR}")
  set(suite_filters "")
  foreach(suite IN LISTS ARG_ONE_PROCESS_SUITES)
    add_test(NAME ${suite} COMMAND ${name} --gtest_filter=${suite}.*)
    # A filter that matches no test (a renamed suite) passes in gtest: fail it here.
    set_tests_properties(${suite} PROPERTIES ENVIRONMENT "${environment}"
                         FAIL_REGULAR_EXPRESSION "\\[  PASSED  \\] 0 tests")
    list(APPEND suite_filters "${suite}.*")
  endforeach()
  set(discovery_filter "")
  if(suite_filters)
    list(JOIN suite_filters ":" joined)
    set(discovery_filter TEST_FILTER "-${joined}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${discovery_filter}
                       PROPERTIES ENVIRONMENT "${environment}")
endfunction()

# jl2p_add_benchmark(NAME SOURCES... DEPS...): a Google Benchmark program (not run by ctest).
function(jl2p_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  jl2p_configure_target(${name})
endfunction()

# jl2p_add_cli_test(NAME SOURCES... DEPS...): a test of the built `jl2p` program, which it runs
# through "jl2p/testing/cli.hpp" (JL2P_CLI_PATH).
function(jl2p_add_cli_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  jl2p_add_test(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE JL2P_CLI_PATH="$<TARGET_FILE:jl2p>")
  add_dependencies(${name} jl2p)
endfunction()
