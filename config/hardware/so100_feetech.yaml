# jl2p hardware config: the SO-100 arm (config/robots/so100_arm.yaml) on its Feetech STS3215
# servos, ids 1-5 from the base up, through a USB serial adapter at 1 Mbaud.
# Units: radians, rad/s, rad/s^2, seconds; servo positions in counts (4096 a revolution, 2048 = 0 rad).
# Check it:  jl2p hw check --hardware config/hardware/so100_feetech.yaml \
#                          --robot config/robots/so100_arm.yaml
backend: feetech
feetech:
  device: /dev/ttyACM0
  baud: 1000000
  series: sts                # sts (little-endian STS/SMS) | scs (big-endian SCS)
  reply_timeout_s: 0.01      # per status packet
  sync_read: true
executor: {rate_hz: 100, tracking_tolerance: 0.2, stop_mode: hold, fault_deadline_s: 0.03}
joints:                      # limits: the tighter of these and the robot model's
  - {name: shoulder_pan, id: 1, limits: {lower: -2.0, upper: 2.0, velocity: 3.0, acceleration: 15.0}}
  - {name: shoulder_lift, id: 2, limits: {lower: -1.8, upper: 1.8, velocity: 3.0, acceleration: 15.0}}
  - {name: elbow_flex, id: 3, direction: -1, limits: {lower: -1.7, upper: 1.7, velocity: 3.0, acceleration: 15.0}}
  - {name: wrist_flex, id: 4, limits: {lower: -1.8, upper: 1.8, velocity: 3.0, acceleration: 15.0}}
  - {name: wrist_roll, id: 5, limits: {lower: -2.8, upper: 2.8, velocity: 4.0, acceleration: 20.0}}
