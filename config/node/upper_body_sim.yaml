# jl2p_node parameters: the 11-DOF upper body on the simulated hardware. Loaded into the node's
# private namespace by launch/jl2p_sim.launch, and read by `jl2p run --launch launch/jl2p_sim.yaml`.
# Relative paths are relative to the jl2p package root (the folder holding package.xml).
robot: upper_body_11dof                   # robot name (config/robots/NAME_mapping.yaml) or mapping .yaml
hardware: config/hardware/sim.yaml        # hardware config; a sim simulates the robot's own joints
model: models/plan_procedural.jl2pmodel   # trained model (models/sequence_procedural.jl2pmodel: the sequence model; models/jl2p_procedural.jl2pmodel: the paper's JL2P)
execute: true                             # false: plan and publish joint_trajectory, never move
rate: 50                                  # Hz: joint_states publication
fit: auto                                 # auto: keep the pace of jogs, runs, paced walks and timed clauses, slow down elsewhere; time; amplitude; none
