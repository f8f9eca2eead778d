# jl2p_node: the ROS 1 node. Built only where roscpp and the message headers are found
# (Debian 12: libroscpp-dev libstd-msgs-dev libsensor-msgs-dev libtrajectory-msgs-dev
# libvisualization-msgs-dev); elsewhere the CLI builds alone.
find_package(roscpp QUIET CONFIG)
find_path(JL2P_ROS_MSGS_INCLUDE trajectory_msgs/JointTrajectory.h
          PATHS /usr/include /opt/ros/noetic/include)
find_path(JL2P_ROS_VIZ_MSGS_INCLUDE visualization_msgs/MarkerArray.h
          PATHS /usr/include /opt/ros/noetic/include)
find_path(JL2P_ROS_SENSOR_MSGS_INCLUDE sensor_msgs/JointState.h PATHS /usr/include /opt/ros/noetic/include)
if(NOT roscpp_FOUND OR NOT JL2P_ROS_MSGS_INCLUDE OR NOT JL2P_ROS_VIZ_MSGS_INCLUDE
   OR NOT JL2P_ROS_SENSOR_MSGS_INCLUDE)
  message(STATUS "jl2p_node: not built (roscpp or the ROS message headers not found)")
  set(JL2P_HAVE_ROS OFF CACHE INTERNAL "")
  return()
endif()
message(STATUS "jl2p_node: building the ROS 1 node (roscpp ${roscpp_VERSION})")
set(JL2P_HAVE_ROS ON CACHE INTERNAL "")

# The node's message conversions, a library so the benchmark measures the same code.
# C++17: Debian's ROS 1 message headers use std::allocator<void>::rebind, gone in C++20; this code
# reaches jl2p through jl2p/run/service.hpp only, which is C++17-clean.
add_library(jl2p_ros_messages STATIC ros_messages.cpp)
set_target_properties(jl2p_ros_messages PROPERTIES CXX_STANDARD 17)
target_include_directories(jl2p_ros_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# ROS headers are system headers: our warnings-as-errors do not apply to them.
target_include_directories(jl2p_ros_messages SYSTEM PUBLIC ${roscpp_INCLUDE_DIRS} ${JL2P_ROS_MSGS_INCLUDE})
target_link_libraries(jl2p_ros_messages PUBLIC jl2p_run ${roscpp_LIBRARIES})
target_include_directories(jl2p_ros_messages PUBLIC ${PROJECT_SOURCE_DIR}/base/util/include)
jl2p_configure_target(jl2p_ros_messages)

# `jl2p run --bag` where librosbag is found (Debian 12: librosbag-dev): the bag writer is C++17
# like the messages, behind a header free of ROS types (run_bag.hpp).
# The headers and library directly: rosbag's CMake package pulls in pluginlib and ament's Python
# templates, which fail under a Python other than Debian's. rosbag/bag.h includes pluginlib,
# which Debian 12 keeps with its own dependencies in folders of their own under /usr/include.
find_path(JL2P_ROSBAG_INCLUDE rosbag/bag.h PATHS /usr/include /opt/ros/noetic/include)
find_library(JL2P_ROSBAG_STORAGE_LIBRARY rosbag_storage PATHS /opt/ros/noetic/lib)
set(JL2P_ROSBAG_INCLUDES ${JL2P_ROSBAG_INCLUDE})
foreach(header pluginlib/class_loader.hpp class_loader/class_loader.hpp
               rcpputils/shared_library.hpp rcutils/shared_library.h
               ament_index_cpp/get_package_prefix.hpp)
  string(MAKE_C_IDENTIFIER "${header}" id)
  find_path(JL2P_ROSBAG_DEP_${id} ${header}
            PATH_SUFFIXES pluginlib class_loader rcpputils rcutils ament_index_cpp)
  if(NOT JL2P_ROSBAG_DEP_${id})
    set(JL2P_ROSBAG_INCLUDE OFF)  # rosbag's headers cannot compile here
  endif()
  list(APPEND JL2P_ROSBAG_INCLUDES ${JL2P_ROSBAG_DEP_${id}})
endforeach()
if(JL2P_ROSBAG_INCLUDE AND JL2P_ROSBAG_STORAGE_LIBRARY)
  add_library(jl2p_ros_bag STATIC run_bag.cpp)
  set_target_properties(jl2p_ros_bag PROPERTIES CXX_STANDARD 17)
  target_include_directories(jl2p_ros_bag SYSTEM PUBLIC ${JL2P_ROSBAG_INCLUDES})
  target_link_libraries(jl2p_ros_bag PUBLIC jl2p_ros_messages ${JL2P_ROSBAG_STORAGE_LIBRARY})
  jl2p_configure_target(jl2p_ros_bag)
  target_link_libraries(jl2p PRIVATE jl2p_ros_bag)
  target_compile_definitions(jl2p PRIVATE JL2P_HAVE_ROSBAG=1)
  set(JL2P_HAVE_ROSBAG ON CACHE INTERNAL "")
  message(STATUS "jl2p run --bag: built (${JL2P_ROSBAG_STORAGE_LIBRARY})")
else()
  set(JL2P_HAVE_ROSBAG OFF CACHE INTERNAL "")
  message(STATUS "jl2p run --bag: not built (librosbag-dev not found)")
endif()

add_executable(jl2p_node jl2p_node.cpp)
set_target_properties(jl2p_node PROPERTIES CXX_STANDARD 17)
target_link_libraries(jl2p_node PRIVATE jl2p_ros_messages)
jl2p_configure_target(jl2p_node)
install(TARGETS jl2p_node RUNTIME DESTINATION lib/jl2p)
