# The research plan model: config/train/plan_procedural.yaml's settings with left-right mirroring
# and gradient clipping added, trained on a corpus that holds the compositional combinations out
# (jog / run backward, hop right, kick left, kick then walk; they make its test_compositional
# split), mirroring never making one of them. It measures what the plan model does with
# combinations it has never seen; it is not shipped. Reproduce with
# scripts/train-research-model.sh.
model: plan
mirror: true            # left-right mirroring as augmentation (docs/model.md)
hidden_size: 256
batch_size: 100
learning_rate: 1.0e-3
clip_norm: 1.0e6        # about 4x the mean gradient norm at 320 frames: only the spikes
lr_decay: 0.97
loss: smooth_l1
window: 320
curriculum: true
stages: [8, 16, 32, 64, 128, 320]
patience: 4
max_stage_epochs: 3
max_epochs: 36
time_budget_s: 0
seed: 11212
threads: 2
parser_epochs: 12
parser_hidden_size: 96
parser_embedding_dim: 64
parser_slot_size: 128
