#!/usr/bin/env bash
# Keep the rhythm (issue 27): robot-side command following of the shipped model's motions on each
# shipped robot, fitted into the robot's limits by time, by amplitude, both (auto: amplitude where
# the sentence's pace matters, time elsewhere) or not at all, on held-out corpora of seed 4 (never
# trained or tuned on; the keep-timing rule was chosen on corpora of seed 5). One jl2p eval run
# per robot, corpus and fit; the model's own figure on the same samples is in each run's last line.
#   bash bench/fit_modes.sh [BUILD_DIR] [OUT_DIR]
# About 5 minutes on a 2-core machine. One line per run in OUT_DIR/fit_modes.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/held_out_corpora.sh "$@"
corpus canonical --variation canonical --phrasing procedural
corpus commands --variation canonical --meanings commands --phrasing command
: > "$out/fit_modes.txt"
for data in canonical commands; do
  for robot in humanoid_20dof upper_body_11dof so100_arm wheeled_arm; do
    for fit in time auto amplitude none; do
      line=$("$jl2p" -q eval --model models/plan_procedural.jl2pmodel --data "$out/$data" \
        --split test --robot "$robot" --fit "$fit" | grep " follows ")
      echo "$data $robot --fit $fit: $line" | tee -a "$out/fit_modes.txt"
    done
  done
done
