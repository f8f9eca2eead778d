#!/usr/bin/env bash
# Arm, trunk and head commands (issue 30): how a plan model follows the hand-written list
# tests/data/commands/arm_head_commands.tsv (written before any animation, template or check of
# these actions) and shows the actions of the real KIT-ML test-split sentences of these kinds
# (bench/kit_action_sentences.py's committed rule). The list's commands of shaking the head are
# left out of the following figure and counted apart: jl2p has no such action (the 21-joint
# skeleton has no head yaw, jl2p/data/meaning.hpp). Seconds to run.
#   bash bench/arm_head_language.sh [BUILD_DIR] [MODEL]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
model=${2:-models/plan_procedural.jl2pmodel}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
list=tests/data/commands/arm_head_commands.tsv
grep -v '^#' "$list" | tail -n +2 | grep -v 'shake_head' >"$work/expressible.tsv"
shakes=$(grep -v '^#' "$list" | tail -n +2 | grep -c 'shake_head' || true)
python3 bench/kit_action_sentences.py --tsv "$work/kit_all.tsv" >/dev/null
grep -v '^shake_head' "$work/kit_all.tsv" >"$work/kit.tsv" || true
echo "== hand-written: $(wc -l <"$work/expressible.tsv") commands followed or not;" \
  "$shakes of shaking the head left out (no such action)"
"$build/nodes/jl2p" -q eval-commands --model "$model" --commands "$work/expressible.tsv" 2>/dev/null
echo
echo "== KIT-ML test-split sentences of these kinds: $(cut -f3 "$work/kit.tsv" | sort -u | wc -l)" \
  "distinct; $(grep -c '^shake_head' "$work/kit_all.tsv" || true) of shaking the head left out"
"$build/nodes/jl2p" -q eval-commands --model "$model" --kinds "$work/kit.tsv" 2>/dev/null
