#!/usr/bin/env bash
# Arm and head commands (issue 30): how the shipped plan model treats the hand-written list
# tests/data/commands/arm_head_commands.tsv (written before any template of these actions) and
# the real KIT-ML test-split sentences of these kinds (bench/kit_action_sentences.py's committed
# rule). Until the corpus has the actions, the model should refuse every one of them: the figure
# is the share refused, and the list of those it would play as something else. Seconds to run.
#   bash bench/arm_head_language.sh [BUILD_DIR] [MODEL]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
model=${2:-models/plan_procedural.jl2pmodel}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grep -v '^#' tests/data/commands/arm_head_commands.tsv | tail -n +2 | cut -f1 >"$work/hand_written.txt"
python3 bench/kit_action_sentences.py --tsv "$work/kit.tsv" --sentences "$work/kit.txt"
for list in hand_written kit; do
  echo "== $list: $(wc -l <"$work/$list.txt") sentences"
  # --commands: the operator list, which the report needs; only the refusal column is this list's.
  "$build/nodes/jl2p" -q eval-commands --model "$model" \
    --commands tests/data/commands/operator_commands.tsv --refuse "$work/$list.txt" 2>/dev/null |
    sed -n '/| Model/,/^$/p;/should refuse but would play/,$p'
done
