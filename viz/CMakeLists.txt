# jl2p_viz: pictures (line plots, top-view trajectory grids, contact sheets with cairo) and the
# self-contained HTML motion viewer.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo>=1.16)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)  # its caches are freed at exit

# The viewer page (HTML, CSS and JavaScript in one file) is compiled into the library; editing
# it re-runs the configure step.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/src/viewer.html" JL2P_VIEWER_HTML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/viewer.html)
configure_file(src/viewer_page.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp" @ONLY)

jl2p_add_library(jl2p_viz
  SOURCES
    src/canvas.cpp
    src/contact_sheet.cpp
    src/joint_plot.cpp
    src/plot.cpp
    src/plot_frame.cpp
    src/trajectory_grid.cpp
    src/viewer.cpp
    "${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp"
  PUBLIC_DEPS jl2p_retarget
  PRIVATE_DEPS PkgConfig::CAIRO PkgConfig::FONTCONFIG nlohmann_json::nlohmann_json)

if(JL2P_BUILD_TESTS)
  add_subdirectory(tests)
endif()
