# The SO-100-class desktop arm of so100_arm.urdf in the project's YAML (identical kinematics
# and limits; the accelerations are the 5 x velocity that jl2p assumes for the URDF).
name: so100_arm
root: base
joints:
  - name: shoulder_pan
    type: revolute
    parent: base
    child: shoulder
    origin: {xyz: [0, 0, 0.06]}
    axis: [0, 0, 1]
    limits: {lower: -2.0, upper: 2.0, velocity: 4.0, acceleration: 20.0}
  - name: shoulder_lift
    type: revolute
    parent: shoulder
    child: upper_arm
    origin: {xyz: [0.03, 0, 0.05]}
    axis: [0, 1, 0]
    limits: {lower: -1.8, upper: 1.8, velocity: 4.0, acceleration: 20.0}
  - name: elbow_flex
    type: revolute
    parent: upper_arm
    child: lower_arm
    origin: {xyz: [0, 0, 0.116]}
    axis: [0, 1, 0]
    limits: {lower: -1.7, upper: 1.7, velocity: 4.0, acceleration: 20.0}
  - name: wrist_flex
    type: revolute
    parent: lower_arm
    child: wrist
    origin: {xyz: [0.135, 0, 0]}
    axis: [0, 1, 0]
    limits: {lower: -1.8, upper: 1.8, velocity: 4.0, acceleration: 20.0}
  - name: wrist_roll
    type: revolute
    parent: wrist
    child: gripper
    origin: {xyz: [0.06, 0, 0]}
    axis: [1, 0, 0]
    limits: {lower: -2.8, upper: 2.8, velocity: 5.0, acceleration: 25.0}
  - name: gripper_mount
    type: fixed
    parent: gripper
    child: gripper_tip
    origin: {xyz: [0.1, 0, 0]}
