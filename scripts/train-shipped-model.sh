#!/usr/bin/env bash
# Rebuilds the shipped models from scratch: a procedural corpus in canonical variation (60k
# samples of seed 1, every detail no sentence states fixed; see docs/data.md), then
# training.
#   jl2p      models/jl2p_procedural.jl2pmodel with config/train/jl2p_procedural.yaml (the
#             paper's model: about 16 minutes on a 2-core machine with AVX-512, 70 epochs at
#             most), on the corpus in the procedural wording of the 14 whole-body actions
#             (--actions whole-body: the shipped file predates the arm, trunk and head actions)
#   sequence  models/sequence_procedural.jl2pmodel with config/train/sequence_procedural.yaml
#             (the default model: 67 epochs, under an hour on a 2-core machine), on a corpus
#             worded as KIT-ML's annotators word things (--phrasing kit) with twice the share
#             of two-clause samples (--two-clauses 0.3)
#   plan      models/plan_procedural.jl2pmodel with config/train/plan_procedural.yaml (the plan
#             model: the command parser, the plan and its decoder; see docs/model.md), on a corpus
#             of the commands' meanings (--meanings commands: durations, stepping in place, up to
#             three clauses) in every phrasing (--phrasing mixed), every combination included
#             (--all-combinations: the held-out ones too), of every action (the arm, trunk and
#             head ones too)
#   plan-parser  the plan model's parser, tables and refusal trained anew on that corpus onto the
#             decoder of models/plan_procedural.jl2pmodel, kept bit for bit (`jl2p train
#             --keep-decoder`: the decoder reads no word, so a change of wording needs no new
#             decoder; a few minutes)
#   bash scripts/train-shipped-model.sh [BUILD_DIR] [jl2p|sequence|plan|plan-parser|all] [OUT]
# OUT replaces the model's path in models/ (one model only). The shipped JL2P file predates the
# wider held-out set (docs/model.md, "The shipped models"): a rerun trains it without those samples.
# The shipped plan file's decoder predates the kernels' fixed blocking: `plan` remakes its
# motions and recipe, not its weights (the same weights on every CPU of one kernel set);
# `plan-parser` remakes the file from itself.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
which=${2:-all}
out=${3:-}
case $which in
  jl2p | sequence | plan | plan-parser) ;;
  all) [[ -z $out ]] || { echo "train-shipped-model.sh: OUT needs one model, not all" >&2; exit 2; } ;;
  *) echo "train-shipped-model.sh: expected jl2p, sequence, plan, plan-parser or all, got '$which'" >&2; exit 2 ;;
esac
[[ -x $build/nodes/jl2p ]] || { cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C "$build" jl2p; }
train() {  # NAME PHRASING TWO_CLAUSE_SHARE: config/train/NAME_procedural.yaml -> models/NAME_...
  local corpus=$build/corpus-$2-canonical-60k-two$3-whole-body
  [[ -f $corpus/corpus.json ]] || "$build/nodes/jl2p" data synth --count 60000 --seed 1 \
    --variation canonical --phrasing "$2" --two-clauses "$3" --actions whole-body --out "$corpus"
  "$build/nodes/jl2p" train --data "$corpus" --config "config/train/$1_procedural.yaml" \
    --out "${out:-models/$1_procedural.jl2pmodel}" --force
}
[[ $which == jl2p || $which == all ]] && train jl2p procedural 0.15
[[ $which == sequence || $which == all ]] && train sequence kit 0.3
if [[ $which == plan || $which == plan-parser || $which == all ]]; then
  corpus=$build/corpus-commands-mixed-canonical-all-60k-every-action
  [[ -f $corpus/corpus.json ]] || "$build/nodes/jl2p" data synth --count 60000 --seed 1 \
    --variation canonical --meanings commands --phrasing mixed --all-combinations --out "$corpus"
  keep=()
  [[ $which == plan-parser ]] && keep=(--keep-decoder models/plan_procedural.jl2pmodel)
  "$build/nodes/jl2p" train --data "$corpus" --config config/train/plan_procedural.yaml \
    "${keep[@]}" --out "${out:-models/plan_procedural.jl2pmodel}" --force
fi
exit 0
