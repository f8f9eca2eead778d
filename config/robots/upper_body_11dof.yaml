# An 11-DOF humanoid upper body on a fixed stand: torso yaw, head pan/tilt, two 4-DOF arms
# (shoulder pitch, roll, yaw; elbow). Metres and radians; x forward, y left, z up. At rest
# the arms hang straight down.
name: upper_body_11dof
root: base_link
joints:
  - name: torso_yaw
    type: revolute
    parent: base_link
    child: torso
    origin: {xyz: [0, 0, 0.10]}
    axis: [0, 0, 1]
    limits: {lower: -1.57, upper: 1.57, velocity: 2.0, acceleration: 8.0}
  - name: head_pan
    type: revolute
    parent: torso
    child: neck
    origin: {xyz: [0, 0, 0.45]}
    axis: [0, 0, 1]
    limits: {lower: -1.4, upper: 1.4, velocity: 3.0, acceleration: 15.0}
  - name: head_tilt
    type: revolute
    parent: neck
    child: head
    origin: {xyz: [0, 0, 0.05]}
    axis: [0, 1, 0]
    limits: {lower: -0.6, upper: 0.8, velocity: 3.0, acceleration: 15.0}
  - name: l_shoulder_pitch
    type: revolute
    parent: torso
    child: l_shoulder
    origin: {xyz: [0, 0.18, 0.35]}
    axis: [0, 1, 0]
    limits: {lower: -3.0, upper: 1.0, velocity: 3.0, acceleration: 15.0}
  - name: l_shoulder_roll
    type: revolute
    parent: l_shoulder
    child: l_upper_arm
    axis: [1, 0, 0]
    limits: {lower: -0.3, upper: 2.8, velocity: 3.0, acceleration: 15.0}
  - name: l_shoulder_yaw
    type: revolute
    parent: l_upper_arm
    child: l_upper_arm_twist
    axis: [0, 0, 1]
    limits: {lower: -1.6, upper: 1.6, velocity: 3.0, acceleration: 15.0}
  - name: l_elbow
    type: revolute
    parent: l_upper_arm_twist
    child: l_forearm
    origin: {xyz: [0, 0, -0.25]}
    axis: [0, 1, 0]
    limits: {lower: -2.3, upper: 0.0, velocity: 3.5, acceleration: 18.0}
  - name: r_shoulder_pitch
    type: revolute
    parent: torso
    child: r_shoulder
    origin: {xyz: [0, -0.18, 0.35]}
    axis: [0, 1, 0]
    limits: {lower: -3.0, upper: 1.0, velocity: 3.0, acceleration: 15.0}
  - name: r_shoulder_roll
    type: revolute
    parent: r_shoulder
    child: r_upper_arm
    axis: [1, 0, 0]
    limits: {lower: -2.8, upper: 0.3, velocity: 3.0, acceleration: 15.0}
  - name: r_shoulder_yaw
    type: revolute
    parent: r_upper_arm
    child: r_upper_arm_twist
    axis: [0, 0, 1]
    limits: {lower: -1.6, upper: 1.6, velocity: 3.0, acceleration: 15.0}
  - name: r_elbow
    type: revolute
    parent: r_upper_arm_twist
    child: r_forearm
    origin: {xyz: [0, 0, -0.25]}
    axis: [0, 1, 0]
    limits: {lower: -2.3, upper: 0.0, velocity: 3.5, acceleration: 18.0}
frames:
  - {name: head_top, link: head, xyz: [0, 0, 0.12]}
  - {name: l_hand, link: l_forearm, xyz: [0, 0, -0.22]}
  - {name: r_hand, link: r_forearm, xyz: [0, 0, -0.22]}
