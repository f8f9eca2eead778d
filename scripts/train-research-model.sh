#!/usr/bin/env bash
# Trains the research plan model (config/train/plan_research.yaml), the one that measures
# generalisation to unseen combinations: the shipped plan model's corpus (60k samples of seed 1,
# the commands' meanings in every phrasing) but with the held-out combinations kept out of
# training, then evaluates it on the compositional split of a corpus of another seed (4).
#   bash scripts/train-research-model.sh [BUILD_DIR] [OUT]
# OUT defaults to BUILD_DIR/plan_research.jl2pmodel (the research model is not shipped); the
# evaluation goes to OUT with -eval.md for .jl2pmodel. About 40 minutes on a 2-core machine.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-$build/plan_research.jl2pmodel}
[[ -x $build/nodes/jl2p ]] || { cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C "$build" jl2p; }
corpus=$build/corpus-commands-mixed-canonical-60k
[[ -f $corpus/corpus.json ]] || "$build/nodes/jl2p" data synth --count 60000 --seed 1 \
  --variation canonical --meanings commands --phrasing mixed --out "$corpus"
"$build/nodes/jl2p" train --data "$corpus" --config config/train/plan_research.yaml \
  --out "$out" --force
# The held-out corpora of bench/language.sh (seed 4, never trained or tuned on): their
# compositional splits, the research model beside the shipped one (which trained on them all).
eval_dir=$build/language
for name in canonical commands; do
  dir=$eval_dir/$name
  options=(--variation canonical --phrasing procedural)
  [[ $name == commands ]] && options=(--variation canonical --meanings commands --phrasing command)
  [[ -f $dir/corpus.json ]] || "$build/nodes/jl2p" -q data synth --count 5000 --seed 4 \
    "${options[@]}" --out "$dir"
  echo "== $name, compositional split"
  "$build/nodes/jl2p" -q eval --model "$out" --model models/plan_procedural.jl2pmodel \
    --data "$dir" --split compositional
done | tee "${out%.jl2pmodel}-eval.md"
