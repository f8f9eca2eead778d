# Human -> humanoid_20dof on a floating base. The pelvis follows the human root over the floor
# (scaled by leg length), the hip line and the spine orient it, the ankles follow the human's
# over the floor with `floor: lowest` so a planted foot stays on the ground, thighs and feet
# follow the human's directions, hands follow the wrists relative to the shoulders. Hip and
# shoulder yaws (free to swing when a knee or elbow is nearly straight) have posture weight 1.
robot: humanoid_20dof.yaml
base: floating
base_limits: {linear_velocity: 1.5, linear_acceleration: 6.0, angular_velocity: 3.0,
              angular_acceleration: 15.0, max_tilt: 1.2}
body_scale: {robot: [r_hip_yaw_link, r_foot], human: [RH, RA]}
regularisation: {damping: 0.1, singular_damping: 2}
posture: {l_hip_yaw: 1, r_hip_yaw: 1, l_shoulder_yaw: 1, r_shoulder_yaw: 1}
targets:
  - position: {robot: pelvis, human: root, anchor: floor}
    weight: 2.0
  - direction: {robot: [r_hip_yaw_link, l_hip_yaw_link], human: [RH, LH]}
    weight: 1.0
  - direction: {robot: [pelvis, chest], human: [root, BT]}
    weight: 1.0
  - position: {robot: l_foot, human: LA, anchor: floor, floor: lowest}
    weight: 2.0
  - position: {robot: r_foot, human: RA, anchor: floor, floor: lowest}
    weight: 2.0
  - direction: {robot: [l_thigh, l_shin], human: [LH, LK]}
    weight: 0.5
  - direction: {robot: [r_thigh, r_shin], human: [RH, RK]}
    weight: 0.5
  - direction: {robot: [l_foot, l_toe], human: [LA, LF]}
    weight: 0.3
  - direction: {robot: [r_foot, r_toe], human: [RA, RF]}
    weight: 0.3
  - position: {robot: l_hand, human: LW, anchor: {robot: l_shoulder, human: LS}}
    weight: 1.0
  - position: {robot: r_hand, human: RW, anchor: {robot: r_shoulder, human: RS}}
    weight: 1.0
  - direction: {robot: [l_shoulder, l_forearm], human: [LS, LE]}
    weight: 0.5
  - direction: {robot: [r_shoulder, r_forearm], human: [RS, RE]}
    weight: 0.5
