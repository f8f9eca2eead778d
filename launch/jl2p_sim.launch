<!-- jl2p_node with a chosen robot and hardware config (ROS 1), this folder on ROS_PACKAGE_PATH:
       roslaunch jl2p jl2p_sim.launch                                  (11-DOF upper body on the sim)
       roslaunch jl2p jl2p_sim.launch params:=so100_sim
       roslaunch jl2p jl2p_sim.launch robot:=so100_arm hardware:=config/hardware/so100_feetech.yaml
       roslaunch jl2p jl2p_sim.launch ns:=arm trajectory_topic:=/arm_controller/command
       roslaunch jl2p jl2p_sim.launch description:=upper_body_11dof  (robot_description and
                                       robot_state_publisher: RViz shows the robot from joint_states)
     then: rostopic pub -1 /command std_msgs/String "data: 'a person waves with the right hand'"
     (/NS/command with ns:=NS). The node's topics are relative to its namespace: command (in),
     joint_trajectory, joint_states, human_motion, status (out); remap them here or with the
     *_topic arguments. The node binary: $JL2P_NODE, else jl2p_node on PATH, else build/nodes/ros
     (launch/jl2p_node.sh); the jl2p tool likewise ($JL2P_BIN; launch/jl2p.sh).
     Without ROS: jl2p run (two dashes)launch launch/jl2p_sim.yaml reads the same parameters. -->
<launch>
  <arg name="params" default="upper_body_sim" doc="parameter file config/node/NAME.yaml"/>
  <arg name="robot" default="" doc="robot name or mapping .yaml (default: the parameter file's)"/>
  <arg name="hardware" default="" doc="hardware config (default: the parameter file's)"/>
  <arg name="model" default="" doc="trained model (default: the parameter file's)"/>
  <arg name="ns" default="/" doc="namespace of the node and its topics"/>
  <arg name="command_topic" default="command" doc="where sentences come from"/>
  <arg name="trajectory_topic" default="joint_trajectory"
       doc="where the JointTrajectory goes, e.g. /arm_controller/command"/>
  <arg name="joint_states_topic" default="joint_states"/>
  <arg name="description" default=""
       doc="a shipped robot's name or robot file: load robot_description and start robot_state_publisher"/>
  <group ns="$(arg ns)">
    <node name="jl2p_node" pkg="jl2p" type="jl2p_node.sh" output="screen" required="true">
      <rosparam command="load" file="$(find jl2p)/config/node/$(arg params).yaml"/>
      <param name="package_root" value="$(find jl2p)"/>
      <param name="robot" value="$(arg robot)" if="$(eval robot != '')"/>
      <param name="hardware" value="$(arg hardware)" if="$(eval hardware != '')"/>
      <param name="model" value="$(arg model)" if="$(eval model != '')"/>
      <remap from="command" to="$(arg command_topic)"/>
      <remap from="joint_trajectory" to="$(arg trajectory_topic)"/>
      <remap from="joint_states" to="$(arg joint_states_topic)"/>
    </node>
    <group if="$(eval description != '')">
      <param name="robot_description"
             command="$(find jl2p)/launch/jl2p.sh robot urdf $(arg description)"/>
      <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher">
        <remap from="joint_states" to="$(arg joint_states_topic)"/>
      </node>
    </group>
  </group>
</launch>
