#!/usr/bin/env bash
# Does what was planned for a hardware config play on it? 20 sentences through the shipped
# default model to the SO-100 on its shipped Feetech config (config/hardware/so100_feetech.yaml),
# dry runs, two ways in the same run:
#   within the hardware: `jl2p run SENTENCE --robot so100_arm --hardware HW --dry-run` (the
#     retarget plans within the tighter of the robot model's and the file's limits);
#   baseline, within the robot model's limits alone (how `run` planned before): `jl2p generate`,
#     `jl2p retarget --rate 100` without --hardware, then `jl2p hw run --hardware HW --dry-run`.
# Prints per sentence whether it played and how many commands the executor limited, then the
# totals. Not part of ctest; the figures go to bench/RESULTS.md.
#   bash bench/hardware_plans.sh [build-dir]
set -euo pipefail
build=${1:-build}
jl2p="$build/nodes/jl2p"
[[ -x $jl2p ]] || { echo "hardware_plans: $jl2p not built (ninja -C $build jl2p)" >&2; exit 2; }
cd "$(dirname "$0")/.."
hardware=config/hardware/so100_feetech.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sentences=(
  "a person waves with the right hand"
  "wave your right hand three times"
  "raise both arms"
  "raise your right arm"
  "a person waves with the left hand"
  "wave twice with your right hand, then raise both arms"
  "walk forward four steps"
  "a person jogs in place"
  "turn left"
  "a person bows"
  "squat down"
  "kneel"
  "jump twice"
  "kick with the right foot"
  "walk backward slowly"
  "run forward"
  "walk in a circle"
  "stand still for three seconds"
  "hop on the left leg"
  "walk forward, then wave your right hand"
)
limited() {  # the executor's count of limited commands in a run's output, or "-" if it did not play
  grep -o 'commands limited: [0-9]*' "$1" | tail -1 | grep -o '[0-9]*$' || echo "-"
}
played_new=0 played_old=0 unlimited_new=0 unlimited_old=0
printf '| sentence | within the hardware: exit, limited | robot limits only: exit, limited |\n'
printf '| --- | ---: | ---: |\n'
for i in "${!sentences[@]}"; do
  s=${sentences[$i]}
  new_exit=0
  "$jl2p" -q run "$s" --robot so100_arm --hardware "$hardware" --dry-run \
    > "$work/new-$i.txt" 2>&1 || new_exit=$?
  old_exit=0
  {
    "$jl2p" -q generate "$s" --out "$work/m-$i.csv" &&
      "$jl2p" -q retarget "$work/m-$i.csv" --robot so100_arm --rate 100 --out "$work/t-$i.csv" &&
      "$jl2p" -q hw run --hardware "$hardware" --robot so100_arm --trajectory "$work/t-$i.csv" \
        --dry-run
  } > "$work/old-$i.txt" 2>&1 || old_exit=$?
  new_limited=$(limited "$work/new-$i.txt")
  old_limited=$(limited "$work/old-$i.txt")
  ((new_exit == 0)) && played_new=$((played_new + 1))
  ((old_exit == 0)) && played_old=$((played_old + 1))
  [[ $new_exit == 0 && $new_limited == 0 ]] && unlimited_new=$((unlimited_new + 1))
  [[ $old_exit == 0 && $old_limited == 0 ]] && unlimited_old=$((unlimited_old + 1))
  printf '| %s | %s, %s | %s, %s |\n' "$s" "$new_exit" "$new_limited" "$old_exit" "$old_limited"
done
n=${#sentences[@]}
printf '| **played / played with 0 commands limited** | **%d / %d of %d** | %d / %d of %d |\n' \
  "$played_new" "$unlimited_new" "$n" "$played_old" "$unlimited_old" "$n"
grep -h "^limits:" "$work/new-0.txt" || true
for i in "${!sentences[@]}"; do
  grep -h "jl2p: error" "$work/old-$i.txt" | head -1 | sed "s/^/baseline, sentence $((i + 1)): /" || true
done
