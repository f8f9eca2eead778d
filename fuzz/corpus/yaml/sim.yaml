# jl2p hardware config: the simulated 4-joint arm (the default backend, and what dry runs use).
# Units: radians, rad/s, rad/s^2, seconds. Format: README, section "Hardware".
backend: sim
executor:
  rate_hz: 200               # control rate
  tracking_tolerance: 0.2    # rad: |measured - commanded| beyond this stops the run
  stop_mode: hold            # hold | torque_off: what a stop (and the end of a run) does
  fault_deadline_s: 0.02     # a failing read/write is retried for at most this long...
  max_attempts: 3            # ...and at most this many times
sim:
  seed: 1
  noise_stddev: 0.0          # rad, Gaussian noise on measured positions
  latency_s: 0.0             # delay before a command takes effect
joints:
  - name: shoulder_pitch
    limits: {lower: -1.57, upper: 1.57, velocity: 2.0, acceleration: 10.0}
    sim: {time_constant_s: 0.03}
  - name: shoulder_roll
    limits: {lower: -0.5, upper: 2.5, velocity: 2.0, acceleration: 10.0}
    sim: {time_constant_s: 0.03}
  - name: elbow
    limits: {lower: 0.0, upper: 2.4, velocity: 3.0, acceleration: 15.0}
    sim: {time_constant_s: 0.02}
  - name: wrist
    limits: {lower: -1.57, upper: 1.57, velocity: 4.0, acceleration: 20.0}
    sim: {time_constant_s: 0.01}
