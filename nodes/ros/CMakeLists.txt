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
target_include_directories(jl2p_ros_messages PUBLIC ${PROJECT_SOURCE_DIR}/base/include)
jl2p_configure_target(jl2p_ros_messages)

add_executable(jl2p_node jl2p_node.cpp)
set_target_properties(jl2p_node PROPERTIES CXX_STANDARD 17)
target_link_libraries(jl2p_node PRIVATE jl2p_ros_messages)
jl2p_configure_target(jl2p_node)
install(TARGETS jl2p_node RUNTIME DESTINATION lib/jl2p)
