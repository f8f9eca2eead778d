# The shipped sequence model (models/sequence_procedural.jl2pmodel): whole-motion decoding with
# time features, attention over the words and a duration head (jl2p_core/include/jl2p/model/
# sequence_model.hpp), on the same corpus as the shipped JL2P model. Reproduce with
# scripts/train-shipped-model.sh (corpus: jl2p data synth --count 60000 --seed 1 --variation
# canonical).
model: sequence
duration_weight: 100    # squared error of ln(seconds), against a sample's summed pose loss
hidden_size: 192        # as the shipped JL2P model
embedding_dim: 128
sentence_layers: 2
batch_size: 100
learning_rate: 1.0e-3
lr_decay: 0.99
loss: smooth_l1
window: 256             # the longest decoded motion: 20.5 s at 12.5 Hz (longer ones are cut)
curriculum: true
stages: [8, 16, 32, 64, 256]   # decoded frames of each stage (the motions' first frames)
patience: 3
max_stage_epochs: 5
max_epochs: 60
seed: 11212
threads: 2
