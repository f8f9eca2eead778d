#!/usr/bin/env bash
# The paper's Table 1 at full scale on the procedural corpus (docs/evaluation.md, "Table 1 at full scale"):
# JL2P, its three ablations and Lin et al. (jl2p ablate) and the sequence model, all with the
# shipped configurations, trained on one 20k canonical corpus (seed 1), then evaluated in one
# jl2p eval run per held-out corpus of seed 2 that no model was trained or tuned on: canonical
# test, varied test and the compositional split; t-tests against JL2P.
#   bash bench/table1.sh [BUILD_DIR] [OUT_DIR]
# About 55 minutes on a 2-core machine (five JL2P models about 30, the sequence model about 25).
# A finished step is not redone (delete OUT_DIR to start over).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-$build/table1}
jl2p=$build/nodes/jl2p
[[ -x $jl2p ]] || { cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C "$build" jl2p; }
mkdir -p "$out"
corpus() {  # DIR SEED VARIATION COUNT
  [[ -f $1/corpus.json ]] || "$jl2p" -q data synth --count "$4" --seed "$2" --variation "$3" --out "$1"
}
corpus "$out/train-canonical-20k" 1 canonical 20000
corpus "$out/heldout-canonical" 2 canonical 5000
corpus "$out/heldout-varied" 2 varied 5000
[[ -f $out/ablate/table.md ]] ||
  "$jl2p" ablate --data "$out/train-canonical-20k" --config config/train/jl2p_procedural.yaml \
    --budget-seconds 0 --out "$out/ablate" --force
[[ -f $out/sequence.jl2pmodel ]] ||
  "$jl2p" train --data "$out/train-canonical-20k" --config config/train/sequence_procedural.yaml \
    --out "$out/sequence.jl2pmodel" --force
models=()
for name in jl2p no_curriculum l2_loss no_joint lin; do models+=(--model "$out/ablate/$name.jl2pmodel"); done
models+=(--model "$out/sequence.jl2pmodel")
evaluate() {  # NAME CORPUS SPLIT
  "$jl2p" eval "${models[@]}" --data "$2" --split "$3" --reference --out "$out/eval-$1" --force \
    | tee "$out/eval-$1.md"
}
evaluate canonical "$out/heldout-canonical" test
evaluate varied "$out/heldout-varied" test
evaluate compositional "$out/heldout-canonical" compositional
