# What `cmake --install build --prefix P` puts under P, and the Debian package (`cpack -G DEB`
# in the build folder). The programs go to P/bin (jl2p) and P/lib/jl2p (jl2p_node). The shipped
# files a default needs (models; robot, hardware, node and skeleton configs; launch files; the
# ROS package manifest; the README and its docs) go to P/share/jl2p, where the installed
# programs look for them relative to their own folder (base/util/include/jl2p/util/data_dir.hpp).
# With P/share/jl2p on ROS_PACKAGE_PATH, `roslaunch jl2p jl2p_sim.launch` starts the installed
# node.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/config
                  ${PROJECT_SOURCE_DIR}/docs DESTINATION share/jl2p)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/launch DESTINATION share/jl2p USE_SOURCE_PERMISSIONS)
install(FILES ${PROJECT_SOURCE_DIR}/package.xml ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION share/jl2p)

# A package for this machine's Debian: its dependencies come from the libraries the programs
# link (dpkg-shlibdeps). It runs on every x86-64-v2 CPU and picks its kernels at run time
# (jl2p/nn/kernels.hpp); scripts/check-install.sh runs it under qemu on CPUs without AVX-512
# and without AVX.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME jl2p)
set(CPACK_PACKAGE_VENDOR "jl2p maintainers")
set(CPACK_PACKAGE_CONTACT "jl2p maintainers <jl2p@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Data the program reads at run time, which dpkg-shlibdeps cannot see: WordNet 3.0, how the plan
# model reads words it was not trained on (jl2p/text/wordnet.hpp).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "wordnet-base")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_STRIP_FILES ON)
# The package and its staging copy of share/jl2p go to a dot folder: roslaunch searches the
# whole source tree for launch files (skipping dot folders), and a second jl2p_sim.launch in
# build/_CPack_Packages would make `roslaunch jl2p jl2p_sim.launch` ambiguous.
set(CPACK_PACKAGE_DIRECTORY "${PROJECT_BINARY_DIR}/.package")
include(CPack)
