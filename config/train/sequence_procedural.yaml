# The shipped sequence model (models/sequence_procedural.jl2pmodel): whole-motion decoding with
# time features, attention over the words and a duration head (jl2p_core/model/include/jl2p/model/
# sequence_model.hpp), on the procedural corpus worded as KIT-ML's annotators word things, with
# twice the default share of two-clause samples. Reproduce with scripts/train-shipped-model.sh
# (corpus: jl2p data synth --count 60000 --seed 1 --variation canonical --phrasing kit
# --two-clauses 0.3).
model: sequence
duration_weight: 100    # squared error of ln(seconds), against a sample's summed pose loss
hidden_size: 192        # as the shipped JL2P model
embedding_dim: 128
sentence_layers: 2
batch_size: 100
learning_rate: 1.0e-3
lr_decay: 0.97          # per epoch: the long rollouts train noisily at a high rate
loss: smooth_l1
window: 256             # the longest decoded motion: 20.5 s at 12.5 Hz (longer ones are cut)
curriculum: true
stages: [8, 16, 32, 64, 256]   # decoded frames of each stage (the motions' first frames)
patience: 5             # the validation loss of whole motions is noisy
max_stage_epochs: 4     # stages 8..64; the last until patience, max_epochs or the budget
max_epochs: 67          # all stages together (the shipped run: 67 epochs, about 50 min on 2 cores)
time_budget_s: 0        # none: the epoch count makes the run the same on every machine
seed: 11212
threads: 2
