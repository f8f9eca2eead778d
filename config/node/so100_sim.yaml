# jl2p_node parameters: the SO-100 desk arm on the simulated hardware (see upper_body_sim.yaml).
robot: so100_arm
hardware: config/hardware/sim.yaml
model: models/plan_procedural.jl2pmodel
execute: true
rate: 50
fit: auto                                 # auto: keep the pace of jogs, runs, paced walks and timed clauses, slow down elsewhere; time; amplitude; none
