# Human -> upper_body_11dof. Hands follow the wrists relative to the shoulders (scaled by arm
# length), upper arms follow the human's, the shoulder line turns the torso, the neck tilts
# the head. Head pan has no human counterpart in the KIT skeleton: it stays at rest.
robot: upper_body_11dof.yaml
base: fixed
regularisation: {damping: 0.1, singular_damping: 2}
posture: {torso_yaw: 2, head_pan: 2, l_shoulder_yaw: 1, r_shoulder_yaw: 1}
targets:
  - position: {robot: l_hand, human: LW, anchor: {robot: l_shoulder, human: LS}}
    weight: 1.0
  - position: {robot: r_hand, human: RW, anchor: {robot: r_shoulder, human: RS}}
    weight: 1.0
  - direction: {robot: [l_shoulder, l_forearm], human: [LS, LE]}
    weight: 0.5
  - direction: {robot: [r_shoulder, r_forearm], human: [RS, RE]}
    weight: 0.5
  - direction: {robot: [r_shoulder, l_shoulder], human: [RS, LS]}
    weight: 10.0
  - direction: {robot: [neck, head_top], human: [BLN, BUN]}
    weight: 0.3
