jl2p_add_test(jl2p_viz_tests
  SOURCES
    contact_sheet_test.cpp
    joint_plot_test.cpp
    plot_test.cpp
    trajectory_grid_test.cpp
    viewer_test.cpp
  DEPS jl2p_viz PkgConfig::CAIRO nlohmann_json::nlohmann_json)
# The tests read back pictures and reach the internal helpers (ticks, colours) in src/.
target_include_directories(jl2p_viz_tests PRIVATE ${PROJECT_SOURCE_DIR}/retarget/tests
                                                  ${PROJECT_SOURCE_DIR}/viz/src)
target_compile_definitions(jl2p_viz_tests PRIVATE JL2P_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/config/robots")
