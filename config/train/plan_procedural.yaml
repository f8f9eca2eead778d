# The plan model (jl2p_core/model/include/jl2p/model/plan_decoder.hpp, command_parser.hpp): the
# command parser reads a sentence into clauses, the plan puts them on a timeline, the plan decoder
# makes the motion clause by clause. Trained on the commands corpus in every phrasing. Reproduce with
# scripts/train-shipped-model.sh plan.
model: plan
hidden_size: 256        # the plan decoder's GRU state
batch_size: 100
learning_rate: 1.0e-3
lr_decay: 0.97
loss: smooth_l1
window: 320             # the longest decoded motion: 25.6 s at 12.5 Hz (longer ones are cut)
curriculum: true
stages: [8, 16, 32, 64, 128, 320]
patience: 4
max_stage_epochs: 3
max_epochs: 36
time_budget_s: 0
seed: 11212
# The parser's own seed: of seeds 1-8 and 11212 trained onto the shipped decoder, the best mean
# of the development list (KIT-ML train-split sentences of the arm, trunk and head kinds:
# bench/kit_action_sentences.py --split train) and the commands followed on a corpus of seed 5
# in every phrasing (bench/RESULTS.md, issue 30, step 12).
parser_seed: 2
threads: 2
parser_epochs: 12
parser_hidden_size: 96
parser_embedding_dim: 64
parser_slot_size: 128
