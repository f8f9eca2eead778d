# A wheeled base with one 4-DOF arm on a 0.8 m column. Retargeting gives it a planar base
# (base_x, base_y, base_yaw), so walking drives it. Metres and radians; x forward, z up. The
# base_left frame marks the base's left side, for its heading.
name: wheeled_arm
root: base_link
joints:
  - name: column
    type: fixed
    parent: base_link
    child: column_top
    origin: {xyz: [0.1, 0, 0.8]}
  - name: shoulder_yaw
    type: revolute
    parent: column_top
    child: shoulder
    axis: [0, 0, 1]
    limits: {lower: -2.5, upper: 2.5, velocity: 2.0, acceleration: 8.0}
  - name: shoulder_pitch
    type: revolute
    parent: shoulder
    child: upper_arm
    axis: [0, 1, 0]
    limits: {lower: -2.8, upper: 1.2, velocity: 2.0, acceleration: 8.0}
  - name: elbow
    type: revolute
    parent: upper_arm
    child: forearm
    origin: {xyz: [0, 0, -0.3]}
    axis: [0, 1, 0]
    limits: {lower: -2.4, upper: 0.0, velocity: 2.5, acceleration: 10.0}
  - name: wrist_pitch
    type: revolute
    parent: forearm
    child: hand
    origin: {xyz: [0, 0, -0.25]}
    axis: [0, 1, 0]
    limits: {lower: -1.6, upper: 1.6, velocity: 3.0, acceleration: 12.0}
frames:
  - {name: gripper, link: hand, xyz: [0, 0, -0.1]}
  - {name: base_left, link: base_link, xyz: [0, 0.3, 0]}
