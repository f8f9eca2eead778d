# Standalone equivalent of launch/jl2p_sim.launch for machines without ROS:
#   jl2p run --launch launch/jl2p_sim.yaml            (sentences from stdin, one per line)
#   jl2p run --launch launch/jl2p_sim.yaml --robot so100_arm
# Keys: parameters (a config/node file, relative to this file), any of its keys to override
# (robot, hardware, model, execute, rate, seconds, fit), sentences (a list; without it: stdin).
parameters: ../config/node/upper_body_sim.yaml
