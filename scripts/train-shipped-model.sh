#!/usr/bin/env bash
# Rebuilds models/jl2p_procedural.jl2pmodel from scratch: the procedural corpus in canonical
# variation (60k samples, every detail no sentence states fixed; see README, "Motion data"),
# then training with config/train/jl2p_procedural.yaml (about 16 minutes on a 2-core machine
# with AVX-512, 70 epochs).
#   bash scripts/train-shipped-model.sh [BUILD_DIR] [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-models/jl2p_procedural.jl2pmodel}
corpus=${CORPUS:-$build/corpus-procedural-canonical-60k}
[[ -x $build/nodes/jl2p ]] || { cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C "$build" jl2p; }
[[ -f $corpus/corpus.json ]] || "$build/nodes/jl2p" data synth --count 60000 --seed 1 --variation canonical --out "$corpus"
"$build/nodes/jl2p" train --data "$corpus" --config config/train/jl2p_procedural.yaml --out "$out" --force
