# jl2p_node parameters: the SO-100 desk arm on the simulated hardware (see upper_body_sim.yaml).
robot: so100_arm
hardware: config/hardware/sim.yaml
model: models/plan_procedural.jl2pmodel
execute: true
rate: 50
fit: auto                                 # auto: keep the beat of jogs, paces and counted waves, slow down elsewhere; time; amplitude; none
