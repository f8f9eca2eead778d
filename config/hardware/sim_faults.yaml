# jl2p hardware config: the sim with injected faults, to see the executor stop the arm.
# Try: jl2p hw run --hardware config/hardware/sim_faults.yaml --trajectory T.csv --log run.csv
backend: sim
executor: {rate_hz: 200, tracking_tolerance: 0.1, stop_mode: torque_off}
sim:
  seed: 7
  noise_stddev: 0.001
  latency_s: 0.005
  faults:
    stuck_joint: {joint: elbow, after_cycles: 100}   # elbow jams 0.5 s into the run
joints:
  - name: shoulder_pitch
    limits: {lower: -1.57, upper: 1.57, velocity: 2.0, acceleration: 10.0}
  - name: elbow
    limits: {lower: 0.0, upper: 2.4, velocity: 3.0, acceleration: 15.0}
