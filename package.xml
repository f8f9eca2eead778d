<?xml version="1.0"?>
<!-- So that roslaunch and rospack find jl2p: `roslaunch jl2p jl2p_sim.launch` with this folder
     on ROS_PACKAGE_PATH and jl2p_node on PATH or in build/nodes/ros (see launch/jl2p_sim.launch). -->
<package format="2">
  <name>jl2p</name>
  <version>0.1.0</version>
  <description>Joint Language-to-Pose: natural-language sentences to safe robot joint trajectories.</description>
  <maintainer email="jl2p@example.org">jl2p maintainers</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
