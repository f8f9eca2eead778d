#!/usr/bin/env bash
# Redraws the README's pictures in docs/images/ with the shipped model and this build:
#   viewer.png          jl2p render of a sentence on the 11-DOF upper body, shot by headless
#                       Chromium (a WebGL-free 2D canvas page, so software rendering is enough)
#   walk_joints.png     jl2p plot joints of a humanoid walk, with the joints' limits
#   trajectories.png    jl2p plot trajectory of four walks (the paper's Fig. 3, one row)
#   bash scripts/make-readme-pictures.sh [BUILD_DIR]      (default: build; needs chromium)
set -euo pipefail
cd "$(dirname "$0")/.."
jl2p=$(realpath "${1:-build}")/nodes/jl2p
out=docs/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"

"$jl2p" render "a person waves with the right hand" --robot upper_body_11dof \
  --out "$tmp/view.html" -q
chromium --headless --disable-gpu --no-sandbox --no-first-run --hide-scrollbars \
  --user-data-dir="$tmp/profile" --window-size=1200,720 --virtual-time-budget=1500 \
  --screenshot="$tmp/viewer.png" "file://$tmp/view.html" 2>/dev/null
cp "$tmp/viewer.png" "$out/viewer.png"

"$jl2p" run "a person walks forward, then turns left" --robot humanoid_20dof --dry-run \
  --no-execute --csv "$tmp/walk.csv" -q >/dev/null
# The legs and the base: the joints that move in a walk (a 26-joint picture is very tall).
"$jl2p" plot joints "$tmp/walk.csv" --robot humanoid_20dof --out "$tmp/walk_joints.png" -q \
  --joints base_x,base_yaw,r_hip_pitch,r_knee,r_ankle_pitch
cp "$tmp/walk_joints.png" "$out/walk_joints.png"

# Each file is named by its sentence: the column titles.
sentences=("a person walks forward" "a person walks forward slowly, then turns left"
  "a person walks backward" "a person walks in a circle")
names=("walks_forward" "walks_slowly_then_turns_left" "walks_backward" "walks_in_a_circle")
files=()
for i in "${!sentences[@]}"; do
  "$jl2p" generate "${sentences[$i]}" --out "$tmp/${names[$i]}.json" -q
  files+=("$tmp/${names[$i]}.json")
done
"$jl2p" plot trajectory "${files[@]}" --label "sequence model" --out "$tmp/trajectories.png" -q
cp "$tmp/trajectories.png" "$out/trajectories.png"
ls -l "$out"
