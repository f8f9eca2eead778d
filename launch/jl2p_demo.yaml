# The README's main job without ROS: three sentences in a row on the 11-DOF upper body, sim.
#   jl2p run --launch launch/jl2p_demo.yaml --csv traj.csv --log run.csv
parameters: ../config/node/upper_body_sim.yaml
sentences:
  - a person walks forward, then waves with the right hand
  - a person raises both arms
  - someone turns to the left
