#!/usr/bin/env bash
# Commands as people say them (issue 26): the shipped plan model beside the sequence model on
# held-out corpora of seed 4 (no model was trained or tuned on it), each in one jl2p eval run,
# and on the hand-written command lists (tests/data/commands, written before the templates and
# never read by training).
#   bash bench/language.sh [BUILD_DIR] [OUT_DIR]
# Corpora (5000 samples each; a finished one is not made again):
#   canonical   the classic meanings in the procedural wording, canonical (the split of the old figures)
#   kit         the same meanings worded as KIT-ML's annotators word things
#   varied      the classic meanings, every unstated detail drawn at random
#   commands    the commands' meanings (durations, in place, three clauses) as operators say them
# About 5 minutes on a 2-core machine. Tables in OUT_DIR/*.md.
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/held_out_corpora.sh "$@"
# The 14 whole-body actions (--actions whole-body), as these figures were first measured on: the
# arm, trunk and head actions are measured by bench/arm_head_following.sh.
corpus canonical --variation canonical --phrasing procedural --actions whole-body
corpus kit --variation canonical --phrasing kit --actions whole-body
corpus varied --variation varied --phrasing procedural --actions whole-body
corpus commands --variation canonical --meanings commands --phrasing command --actions whole-body
models=(--model models/plan_procedural.jl2pmodel --model models/sequence_procedural.jl2pmodel)
for split in canonical kit varied commands; do
  "$jl2p" -q eval "${models[@]}" --data "$out/$split" --split test > "$out/$split.md"
  echo "== $split"; sed -n '/Command following/,$p' "$out/$split.md"
done
"$jl2p" -q eval "${models[@]}" --data "$out/canonical" --split compositional > "$out/compositional.md"
"$jl2p" -q eval-commands "${models[@]}" --commands tests/data/commands/operator_commands.tsv \
  --refuse tests/data/commands/out_of_scope_commands.txt --out "$out/hand_written.md" --force
echo "== hand-written lists"; sed -n '1,8p' "$out/hand_written.md"
