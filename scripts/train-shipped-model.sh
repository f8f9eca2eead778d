#!/usr/bin/env bash
# Rebuilds the shipped models from scratch: the procedural corpus in canonical variation (60k
# samples, every detail no sentence states fixed) worded as KIT-ML's annotators word things
# (--phrasing kit; see README, "Motion data"), then training.
#   jl2p      models/jl2p_procedural.jl2pmodel with config/train/jl2p_procedural.yaml (the
#             paper's model: about 16 minutes on a 2-core machine with AVX-512, 70 epochs)
#   sequence  models/sequence_procedural.jl2pmodel with config/train/sequence_procedural.yaml
#             (the default model: 67 epochs, about 50 minutes on a 2-core machine)
#   bash scripts/train-shipped-model.sh [BUILD_DIR] [jl2p|sequence|all] [OUT]
# OUT replaces the model's path in models/ (one model only).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
which=${2:-all}
out=${3:-}
corpus=${CORPUS:-$build/corpus-kit-canonical-60k}
case $which in
  jl2p | sequence) ;;
  all) [[ -z $out ]] || { echo "train-shipped-model.sh: OUT needs one model, not all" >&2; exit 2; } ;;
  *) echo "train-shipped-model.sh: expected jl2p, sequence or all, got '$which'" >&2; exit 2 ;;
esac
[[ -x $build/nodes/jl2p ]] || { cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C "$build" jl2p; }
[[ -f $corpus/corpus.json ]] || "$build/nodes/jl2p" data synth --count 60000 --seed 1 --variation canonical --phrasing kit \
  --out "$corpus"
train() {  # NAME: config/train/NAME_procedural.yaml -> models/NAME_procedural.jl2pmodel
  "$build/nodes/jl2p" train --data "$corpus" --config "config/train/$1_procedural.yaml" \
    --out "${out:-models/$1_procedural.jl2pmodel}" --force
}
[[ $which == sequence ]] || train jl2p
[[ $which == jl2p ]] || train sequence
