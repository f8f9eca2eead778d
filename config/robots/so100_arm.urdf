<?xml version="1.0"?>
<!-- A 5-DOF desktop arm of the SO-100 class (shoulder pan, shoulder lift, elbow flex, wrist
     flex, wrist roll) and a fixed gripper. Metres and radians; x forward, z up. At rest the
     upper arm points up and the forearm forward. so100_arm.yaml is the same robot in the
     project's YAML (same kinematics; URDF has no acceleration limits, so jl2p uses 5 x the
     velocity limit per second, which the YAML states explicitly). -->
<robot name="so100_arm">
  <link name="base"/>
  <link name="shoulder"/>
  <link name="upper_arm"/>
  <link name="lower_arm"/>
  <link name="wrist"/>
  <link name="gripper"/>
  <link name="gripper_tip"/>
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
