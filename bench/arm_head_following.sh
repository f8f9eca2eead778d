#!/usr/bin/env bash
# Command following per action (issue 30) on held-out corpora of seed 4 (no model was trained or
# tuned on it): the shipped plan model on the commands of every action, and on the commands and
# descriptions of the 14 whole-body actions beside the plan model before the arm, trunk and head
# actions (BASE_BUILD/nodes/jl2p with BASE_MODEL: a build of the commit before them, whose
# binary reads neither the new notation nor the new dataset files, so the whole-body corpora are
# made by it). 5000 samples each; the tables in OUT_DIR/*.md. About 10 minutes on 2 cores.
#   bash bench/arm_head_following.sh BUILD_DIR OUT_DIR [BASE_BUILD BASE_MODEL]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?BUILD_DIR}
out=${2:?OUT_DIR}
base_build=${3:-}
base_model=${4:-}
jl2p=$build/nodes/jl2p
maker=$jl2p
whole_body=(--actions whole-body)  # the old binary draws nothing else and knows no such option
[[ -z $base_build ]] || { maker=$base_build/nodes/jl2p; whole_body=(); }
mkdir -p "$out"
table() {  # HEADING FILE: the report's table under the heading that contains HEADING
  awk -v h="$1" 'index($0, h) { p = 1; n = 0 } p { print; if ($0 == "" && ++n == 2) exit }' "$2"
}
corpus() {  # NAME MAKER SYNTH_OPTIONS...
  local dir=$out/$1 make=$2
  shift 2
  [[ -f $dir/corpus.json ]] || "$make" -q data synth --count 5000 --seed 4 "$@" --out "$dir"
}
corpus commands-every-action "$jl2p" --variation canonical --meanings commands --phrasing command
corpus commands-whole-body "$maker" --variation canonical --meanings commands --phrasing command \
  "${whole_body[@]}"
corpus canonical-whole-body "$maker" --variation canonical --phrasing procedural "${whole_body[@]}"
"$jl2p" -q eval --model models/plan_procedural.jl2pmodel --data "$out/commands-every-action" \
  --split test >"$out/commands-every-action.md"
echo "== commands of every action"
table "Command following per action:" "$out/commands-every-action.md"
table "Command following per action, as stated" "$out/commands-every-action.md"
for split in commands-whole-body canonical-whole-body; do
  "$jl2p" -q eval --model models/plan_procedural.jl2pmodel --data "$out/$split" --split test \
    >"$out/$split.md"
  echo "== $split: the plan model"
  table "share of checks passed" "$out/$split.md"
  if [[ -n $base_build ]]; then
    "$base_build/nodes/jl2p" -q eval --model "$base_model" --data "$out/$split" --split test \
      >"$out/$split-base.md"
    echo "== $split: the plan model before the arm, trunk and head actions"
    table "share of checks passed" "$out/$split-base.md"
  fi
done
