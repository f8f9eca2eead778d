# Human -> wheeled_arm. The base drives where the human walks (x, y over the floor at scale 1)
# and turns with the hip line; the arm's gripper follows the right wrist relative to the right
# shoulder and its upper arm the human's.
robot: wheeled_arm.yaml
base: planar
base_limits: {linear_velocity: 1.2, linear_acceleration: 1.5, angular_velocity: 1.5,
              angular_acceleration: 3.0}
body_scale: 1.0
regularisation: {damping: 0.1, singular_damping: 2}
targets:
  - position: {robot: base_link, human: root, anchor: floor, axes: xy}
    weight: 2.0
  - direction: {robot: [base_link, base_left], human: [RH, LH]}
    weight: 1.0
  - position: {robot: gripper, human: RW, anchor: {robot: shoulder, human: RS}}
    weight: 1.0
  - direction: {robot: [shoulder, forearm], human: [RS, RE]}
    weight: 0.4
