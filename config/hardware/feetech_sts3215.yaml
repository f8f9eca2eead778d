# jl2p hardware config: a 3-joint arm of Feetech STS3215 servos (SCS/STS protocol) on a
# Waveshare/URT-1 adapter. Units: radians, rad/s, seconds; servo positions in counts
# (4096 a revolution, 2048 at 0 rad by default).
backend: feetech
feetech:
  device: /dev/ttyACM0
  baud: 1000000
  series: sts                # sts (little-endian, STS/SMS) | scs (big-endian, SCS)
  reply_timeout_s: 0.01
executor: {rate_hz: 100, tracking_tolerance: 0.2, stop_mode: torque_off}
joints:
  - {name: shoulder_pitch, id: 1, limits: {lower: -1.5, upper: 1.5, velocity: 2.0}}
  - {name: elbow, id: 2, direction: -1, limits: {lower: 0.0, upper: 2.4, velocity: 2.0}}
  - {name: wrist, id: 3, limits: {lower: -1.5, upper: 1.5, velocity: 3.0}}
