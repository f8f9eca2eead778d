<!-- jl2p_node with a chosen robot and hardware config (ROS 1), this folder on ROS_PACKAGE_PATH:
       roslaunch jl2p jl2p_sim.launch                                  (11-DOF upper body on the sim)
       roslaunch jl2p jl2p_sim.launch params:=so100_sim
       roslaunch jl2p jl2p_sim.launch robot:=so100_arm hardware:=config/hardware/so100_feetech.yaml
     then: rostopic pub -1 /command std_msgs/String "data: 'a person waves with the right hand'"
     The node binary: $JL2P_NODE, else jl2p_node on PATH, else build/nodes/ros (launch/jl2p_node.sh).
     Without ROS: jl2p run (two dashes)launch launch/jl2p_sim.yaml reads the same parameters. -->
<launch>
  <arg name="params" default="upper_body_sim" doc="parameter file config/node/NAME.yaml"/>
  <arg name="robot" default="" doc="robot name or mapping .yaml (default: the parameter file's)"/>
  <arg name="hardware" default="" doc="hardware config (default: the parameter file's)"/>
  <arg name="model" default="" doc="trained model (default: the parameter file's)"/>
  <node name="jl2p_node" pkg="jl2p" type="jl2p_node.sh" output="screen" required="true">
    <rosparam command="load" file="$(find jl2p)/config/node/$(arg params).yaml"/>
    <param name="package_root" value="$(find jl2p)"/>
    <param name="robot" value="$(arg robot)" if="$(eval robot != '')"/>
    <param name="hardware" value="$(arg hardware)" if="$(eval hardware != '')"/>
    <param name="model" value="$(arg model)" if="$(eval model != '')"/>
  </node>
</launch>
