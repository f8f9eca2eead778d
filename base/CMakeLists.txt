# base: what every other library builds on, in two libraries:
#   util    errors and exit codes, files written atomically, reading files, CSV, YAML with
#           file:line:column errors, JSON, .npy, binary files, logging, progress, signals,
#           UTF-8, where the shipped files are (jl2p/util/)
#   motion  the KIT skeleton, Motion and its files (CSV, JSON, BVH with skeleton maps, MMM XML,
#           HumanML3D .npy), resampling, rigid bones, the 68-d features (jl2p/motion/)
# hw links util only: neither pugixml nor the motion readers.
add_subdirectory(util)
add_subdirectory(motion)
