<!-- jl2p_node with a chosen robot and hardware config (ROS 1):
       roslaunch jl2p jl2p_sim.launch                                  (11-DOF upper body on the sim)
       roslaunch jl2p jl2p_sim.launch params:=so100_sim robot:=so100_arm
       roslaunch jl2p jl2p_sim.launch hardware:=config/hardware/dynamixel_x.yaml
     then: rostopic pub -1 /command std_msgs/String "data: 'a person waves with the right hand'"
     Without ROS: jl2p run - -launch launch/jl2p_sim.yaml (the same parameters). -->
<launch>
  <arg name="params" default="upper_body_sim" doc="parameter file config/node/NAME.yaml"/>
  <arg name="robot" default="" doc="robot name or mapping .yaml (default: the parameter file's)"/>
  <arg name="hardware" default="" doc="hardware config (default: the parameter file's)"/>
  <arg name="node_path" default="$(find jl2p)/build/nodes/ros" doc="folder holding jl2p_node"/>
  <node name="jl2p_node" pkg="jl2p" type="jl2p_node" launch-prefix="env PATH=$(arg node_path):$(env PATH)"
        output="screen" required="true">
    <rosparam command="load" file="$(find jl2p)/config/node/$(arg params).yaml"/>
    <param name="package_root" value="$(find jl2p)"/>
    <param name="robot" value="$(arg robot)" if="$(eval robot != '')"/>
    <param name="hardware" value="$(arg hardware)" if="$(eval hardware != '')"/>
  </node>
</launch>
