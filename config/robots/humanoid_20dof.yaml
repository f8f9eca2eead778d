# A ~20-DOF small humanoid (about 1 m tall) with legs: per leg hip yaw, roll, pitch, knee,
# ankle pitch, roll; per arm shoulder pitch, roll, yaw and elbow. Metres and radians; x forward,
# y left, z up. The root link is the pelvis; retargeting adds a floating base in front of it.
name: humanoid_20dof
root: pelvis
joints:
  - name: l_hip_yaw
    type: revolute
    parent: pelvis
    child: l_hip_yaw_link
    origin: {xyz: [0, 0.06, -0.05]}
    axis: [0, 0, 1]
    limits: {lower: -0.6, upper: 0.9, velocity: 4.0, acceleration: 25.0}
  - name: l_hip_roll
    type: revolute
    parent: l_hip_yaw_link
    child: l_hip_roll_link
    axis: [1, 0, 0]
    limits: {lower: -0.4, upper: 0.8, velocity: 4.0, acceleration: 25.0}
  - name: l_hip_pitch
    type: revolute
    parent: l_hip_roll_link
    child: l_thigh
    axis: [0, 1, 0]
    limits: {lower: -1.8, upper: 0.7, velocity: 5.0, acceleration: 30.0}
  - name: l_knee
    type: revolute
    parent: l_thigh
    child: l_shin
    origin: {xyz: [0, 0, -0.22]}
    axis: [0, 1, 0]
    limits: {lower: 0.0, upper: 2.3, velocity: 6.0, acceleration: 35.0}
  - name: l_ankle_pitch
    type: revolute
    parent: l_shin
    child: l_ankle_link
    origin: {xyz: [0, 0, -0.22]}
    axis: [0, 1, 0]
    limits: {lower: -1.0, upper: 1.0, velocity: 5.0, acceleration: 30.0}
  - name: l_ankle_roll
    type: revolute
    parent: l_ankle_link
    child: l_foot
    axis: [1, 0, 0]
    limits: {lower: -0.5, upper: 0.5, velocity: 4.0, acceleration: 25.0}
  - name: r_hip_yaw
    type: revolute
    parent: pelvis
    child: r_hip_yaw_link
    origin: {xyz: [0, -0.06, -0.05]}
    axis: [0, 0, 1]
    limits: {lower: -0.9, upper: 0.6, velocity: 4.0, acceleration: 25.0}
  - name: r_hip_roll
    type: revolute
    parent: r_hip_yaw_link
    child: r_hip_roll_link
    axis: [1, 0, 0]
    limits: {lower: -0.8, upper: 0.4, velocity: 4.0, acceleration: 25.0}
  - name: r_hip_pitch
    type: revolute
    parent: r_hip_roll_link
    child: r_thigh
    axis: [0, 1, 0]
    limits: {lower: -1.8, upper: 0.7, velocity: 5.0, acceleration: 30.0}
  - name: r_knee
    type: revolute
    parent: r_thigh
    child: r_shin
    origin: {xyz: [0, 0, -0.22]}
    axis: [0, 1, 0]
    limits: {lower: 0.0, upper: 2.3, velocity: 6.0, acceleration: 35.0}
  - name: r_ankle_pitch
    type: revolute
    parent: r_shin
    child: r_ankle_link
    origin: {xyz: [0, 0, -0.22]}
    axis: [0, 1, 0]
    limits: {lower: -1.0, upper: 1.0, velocity: 5.0, acceleration: 30.0}
  - name: r_ankle_roll
    type: revolute
    parent: r_ankle_link
    child: r_foot
    axis: [1, 0, 0]
    limits: {lower: -0.5, upper: 0.5, velocity: 4.0, acceleration: 25.0}
  - name: l_shoulder_pitch
    type: revolute
    parent: pelvis
    child: l_shoulder
    origin: {xyz: [0, 0.12, 0.28]}
    axis: [0, 1, 0]
    limits: {lower: -3.0, upper: 1.0, velocity: 5.0, acceleration: 30.0}
  - name: l_shoulder_roll
    type: revolute
    parent: l_shoulder
    child: l_upper_arm
    axis: [1, 0, 0]
    limits: {lower: -0.2, upper: 2.6, velocity: 5.0, acceleration: 30.0}
  - name: l_shoulder_yaw
    type: revolute
    parent: l_upper_arm
    child: l_upper_arm_twist
    axis: [0, 0, 1]
    limits: {lower: -1.6, upper: 1.6, velocity: 5.0, acceleration: 30.0}
  - name: l_elbow
    type: revolute
    parent: l_upper_arm_twist
    child: l_forearm
    origin: {xyz: [0, 0, -0.15]}
    axis: [0, 1, 0]
    limits: {lower: -2.2, upper: 0.0, velocity: 6.0, acceleration: 35.0}
  - name: r_shoulder_pitch
    type: revolute
    parent: pelvis
    child: r_shoulder
    origin: {xyz: [0, -0.12, 0.28]}
    axis: [0, 1, 0]
    limits: {lower: -3.0, upper: 1.0, velocity: 5.0, acceleration: 30.0}
  - name: r_shoulder_roll
    type: revolute
    parent: r_shoulder
    child: r_upper_arm
    axis: [1, 0, 0]
    limits: {lower: -2.6, upper: 0.2, velocity: 5.0, acceleration: 30.0}
  - name: r_shoulder_yaw
    type: revolute
    parent: r_upper_arm
    child: r_upper_arm_twist
    axis: [0, 0, 1]
    limits: {lower: -1.6, upper: 1.6, velocity: 5.0, acceleration: 30.0}
  - name: r_elbow
    type: revolute
    parent: r_upper_arm_twist
    child: r_forearm
    origin: {xyz: [0, 0, -0.15]}
    axis: [0, 1, 0]
    limits: {lower: -2.2, upper: 0.0, velocity: 6.0, acceleration: 35.0}
frames:
  - {name: chest, link: pelvis, xyz: [0, 0, 0.28]}
  - {name: l_hand, link: l_forearm, xyz: [0, 0, -0.14]}
  - {name: r_hand, link: r_forearm, xyz: [0, 0, -0.14]}
  - {name: l_toe, link: l_foot, xyz: [0.09, 0, -0.04]}
  - {name: r_toe, link: r_foot, xyz: [0.09, 0, -0.04]}
  - {name: l_sole, link: l_foot, xyz: [0, 0, -0.04]}
  - {name: r_sole, link: r_foot, xyz: [0, 0, -0.04]}
