#!/usr/bin/env bash
# Achieved control rate and deadline misses of `jl2p hw run` in real time (not a dry run):
# 20 sim joints at 500 Hz for 60 s by default. Not part of ctest (it takes the whole minute).
#   bash bench/hw_realtime.sh [build-dir] [seconds] [rate_hz]
set -euo pipefail
build=${1:-build}
seconds=${2:-60}
rate=${3:-500}
jl2p="$build/nodes/jl2p"
[[ -x "$jl2p" ]] || { echo "hw_realtime: $jl2p not built" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

{
  echo "backend: sim"
  echo "executor: {rate_hz: $rate, tracking_tolerance: 0.5, stop_mode: hold}"
  echo "joints:"
  for j in $(seq 0 19); do
    echo "  - {name: joint$j, limits: {lower: -1, upper: 1, velocity: 3, acceleration: 15}, sim: {time_constant_s: 0.02}}"
  done
} > "$work/sim20.yaml"

# A smooth 20-joint trajectory sampled at 100 Hz (radians).
awk -v seconds="$seconds" 'BEGIN {
  printf "time_s"; for (j = 0; j < 20; ++j) printf ",joint%d", j; printf "\n";
  for (k = 0; k <= seconds * 100; ++k) {
    t = k / 100.0; printf "%.2f", t;
    for (j = 0; j < 20; ++j) printf ",%.6f", 0.5 * sin(t * (1 + 0.1 * j));
    printf "\n";
  }
}' > "$work/trajectory.csv"

echo "hw_realtime: 20 joints on the sim, $rate Hz, $seconds s (real time)"
"$jl2p" hw run --hardware "$work/sim20.yaml" --trajectory "$work/trajectory.csv" \
  --log "$work/log.csv"
