# The shipped model (models/jl2p_procedural.jl2pmodel): JL2P on the procedural corpus in
# canonical variation. Reproduce with scripts/train-shipped-model.sh (corpus: jl2p data synth
# --count 60000 --seed 1 --variation canonical).
# Sizes are smaller than the authors' KIT-ML run (hidden 1024, word2vec 300) because the
# corpus has a 200-word vocabulary and the model must generate 4 s in under 1 ms on one core.
hidden_size: 192        # LSTM, GRU and decoder state = size of z
embedding_dim: 128      # learned word vectors
sentence_layers: 2
batch_size: 100         # as the authors
learning_rate: 1.0e-3
lr_decay: 0.99          # per epoch
loss: smooth_l1
schedule: joint         # coin flip per batch between the sentence and the pose encoder
window: 32              # T: 2.56 s at 12.5 Hz; 91% of the corpus's motions hold a window
curriculum: true        # stages 2, 4, 8, 16, 32
patience: 3             # epochs of rising validation loss that end a stage
max_stage_epochs: 6     # stages 2..16 at most 6 epochs each; the last until patience or budget
max_epochs: 70          # all stages together (the shipped run: 70 epochs, 16 min)
seed: 11212
threads: 2
