// Small robots for the retarget tests.
#pragma once

namespace jl2p::testing {

// A yaw joint on a 0.1 m post, a 0.3 m upper arm pitching about y, a 0.2 m forearm, a 0.05 m
// prismatic slide and a tool 0.02 m beyond it. Joints listed out of order on purpose.
inline constexpr const char* kArmYaml = R"(
name: test_arm
root: base
joints:
  - name: elbow
    type: revolute
    parent: upper
    child: fore
    origin: {xyz: [0.3, 0, 0]}
    axis: [0, 2, 0]
    limits: {lower: -2.5, upper: 2.5, velocity: 3, acceleration: 20}
  - name: yaw
    type: revolute
    parent: base
    child: turret
    origin: {xyz: [0, 0, 0.1]}
    axis: [0, 0, 1]
    limits: {lower: -3, upper: 3, velocity: 2, acceleration: 10}
  - name: shoulder
    type: revolute
    parent: turret
    child: upper
    axis: [0, 1, 0]
    limits: {lower: -1.5, upper: 1.5, velocity: 2, acceleration: 10}
    rest: 0.5
  - name: slide
    type: prismatic
    parent: fore
    child: slider
    origin: {xyz: [0.2, 0, 0], rpy: [0, 0, 0]}
    axis: [1, 0, 0]
    limits: {lower: 0, upper: 0.05, velocity: 0.1, acceleration: 1}
  - name: mount
    type: fixed
    parent: slider
    child: flange
    origin: {xyz: [0, 0, 0], rpy: [0, 0, 1.5707963267948966]}
frames:
  - {name: tool, link: flange, xyz: [0.02, 0, 0]}
)";

inline constexpr const char* kArmUrdf = R"(<?xml version="1.0"?>
<robot name="test_arm">
  <link name="base"/><link name="turret"/><link name="upper"/><link name="fore"/>
  <link name="slider"/><link name="flange"/>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="3" effort="1"/>
  </joint>
  <joint name="yaw" type="revolute">
    <parent link="base"/><child link="turret"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/><child link="upper"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="2" effort="1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="fore"/><child link="slider"/>
    <origin xyz="0.2 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.05" velocity="0.1" effort="1"/>
  </joint>
  <joint name="mount" type="fixed">
    <parent link="slider"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
</robot>
)";

}  // namespace jl2p::testing
