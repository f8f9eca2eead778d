<?xml version="1.0"?>
<!-- A 5-DOF desktop arm of the SO-100 class (shoulder pan, shoulder lift, elbow flex, wrist
     flex, wrist roll) and a fixed gripper. Metres and radians; x forward, z up. At rest the
     upper arm points up and the forearm forward. so100_arm.yaml is the same robot in the
     project's YAML (same kinematics; URDF has no acceleration limits, so jl2p uses 5 x the
     velocity limit per second, which the YAML states explicitly). -->
<robot name="so100_arm">
  <!-- Visual geometry (what `jl2p render --robot so100_arm` draws): simple primitives along
       each link, not the real arm's meshes. -->
  <link name="base">
    <visual><origin xyz="0 0 0.03"/><geometry><box size="0.11 0.09 0.06"/></geometry></visual>
  </link>
  <link name="shoulder">
    <visual><origin xyz="0.015 0 0.025"/><geometry><cylinder radius="0.03" length="0.05"/></geometry></visual>
  </link>
  <link name="upper_arm">
    <visual><origin xyz="0 0 0.058"/><geometry><box size="0.035 0.04 0.13"/></geometry></visual>
  </link>
  <link name="lower_arm">
    <visual><origin xyz="0.0675 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.016" length="0.135"/></geometry></visual>
  </link>
  <link name="wrist">
    <visual><origin xyz="0.03 0 0"/><geometry><box size="0.06 0.035 0.03"/></geometry></visual>
  </link>
  <link name="gripper">
    <visual><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.04 0.02"/></geometry></visual>
  </link>
  <link name="gripper_tip">
    <visual><geometry><sphere radius="0.008"/></geometry></visual>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="base"/><child link="shoulder"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" velocity="4.0" effort="3"/>
  </joint>
  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder"/><child link="upper_arm"/>
    <origin xyz="0.03 0 0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="1.8" velocity="4.0" effort="3"/>
  </joint>
  <joint name="elbow_flex" type="revolute">
    <parent link="upper_arm"/><child link="lower_arm"/>
    <origin xyz="0 0 0.116" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.7" velocity="4.0" effort="3"/>
  </joint>
  <joint name="wrist_flex" type="revolute">
    <parent link="lower_arm"/><child link="wrist"/>
    <origin xyz="0.135 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="1.8" velocity="4.0" effort="3"/>
  </joint>
  <joint name="wrist_roll" type="revolute">
    <parent link="wrist"/><child link="gripper"/>
    <origin xyz="0.06 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-2.8" upper="2.8" velocity="5.0" effort="3"/>
  </joint>
  <joint name="gripper_mount" type="fixed">
    <parent link="gripper"/><child link="gripper_tip"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
  </joint>
</robot>
