# Human right wrist -> the SO-100-class desk arm (loaded from its URDF). The gripper tip
# follows the wrist relative to the right shoulder, at a fixed 0.35 scale and moved forward and
# up (0.1 m, 0.2 m) so that the human's reach, a raised arm and a forearm hanging by the side
# included, falls inside the arm's (chosen on the fidelity sentences; bench/RESULTS.md, "The
# SO-100's gripper within its own plane"); the gripper points along the
# forearm as far as the arm can: within the vertical plane its shoulder pan turns to (the arm's
# pitch joints cannot point it out of that plane). Wrist roll has no human counterpart here: it
# stays at rest.
robot: so100_arm.urdf
base: fixed
regularisation: {damping: 0.1, singular_damping: 2}
targets:
  - position: {robot: gripper_tip, human: RW, anchor: {robot: upper_arm, human: RS},
               scale: 0.35, offset: [0.1, 0, 0.2]}
    weight: 1.0
  - direction: {robot: [wrist, gripper_tip], human: [RE, RW], vertical_plane_of: gripper_tip}
    weight: 0.2
