#!/usr/bin/env bash
# Robot-side command following per action (issue 30): the shipped plan model's motions on the
# commands corpus of seed 4 (no model was trained or tuned on it), shown on the upper body
# (upper_body_11dof) and the SO-100 arm (so100_arm) as `jl2p eval --robot` judges them: the
# robot's motion seen as a person, checked against the sentence. The corpus is the one of
# bench/arm_head_following.sh (made here if missing). Per robot, the per-action table (the
# robot's clauses, the model's share of them, the robot's) and the summary line; the reports in
# OUT_DIR/robot-*.md, the per-sample verdicts (with what failed) in OUT_DIR/robot-*/. Then the
# summary lines on the whole-body corpora of bench/arm_head_following.sh (the 14 actions before
# issue 30: commands and canonical descriptions), which the robots' figures in
# docs/evaluation.md are of. About 1.5 minutes on 2 cores (the corpora made: 2 more).
#   bash bench/robot_arm_head.sh BUILD_DIR OUT_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?BUILD_DIR}
out=${2:?OUT_DIR}
jl2p=$build/nodes/jl2p
corpus=$out/commands-every-action
mkdir -p "$out"
[[ -f $corpus/corpus.json ]] || "$jl2p" -q data synth --count 5000 --seed 4 --variation canonical \
  --meanings commands --phrasing command --out "$corpus"
for robot in upper_body_11dof so100_arm; do
  "$jl2p" -q eval --model models/plan_procedural.jl2pmodel --data "$corpus" --split test \
    --robot "$robot" --out "$out/robot-$robot" --force >"$out/robot-$robot.md"
  echo "== $robot"
  # The per-action rows the robot has clauses of (its clause count, the 5th column, above 0).
  awk -F'|' 'p && /^###/ { exit } /^### Command following per action:/ { p = 1; next }
             p && /^\| (Action|---)/ { print; next }
             p && /^\|/ && $6 + 0 > 0 { print }' "$out/robot-$robot.md"
  tail -n 1 "$out/robot-$robot.md"
done
for split in commands-whole-body canonical-whole-body; do
  dir=$out/$split
  phrasing=(--meanings commands --phrasing command)
  [[ $split == canonical-* ]] && phrasing=(--phrasing procedural)
  [[ -f $dir/corpus.json ]] || "$jl2p" -q data synth --count 5000 --seed 4 --variation canonical \
    "${phrasing[@]}" --actions whole-body --out "$dir"
  for robot in upper_body_11dof so100_arm; do
    # Not inside echo's arguments: set -e would not see a failing eval there.
    summary=$("$jl2p" -q eval --model models/plan_procedural.jl2pmodel --data "$dir" \
      --split test --robot "$robot" | tail -n 1)
    echo "== $split: $summary"
  done
done
