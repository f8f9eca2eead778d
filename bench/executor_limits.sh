#!/usr/bin/env bash
# Peak commanded velocity and acceleration when coarse trajectories are played at the control
# rate: `jl2p retarget`'s output at 12.5 Hz (the motion's frame rate; for the SO-100 within its
# hardware config's limits) of the shipped model's wave, played on the SO-100 (100 Hz) and on the
# 11-DOF upper body (200 Hz).
#   executor: what `jl2p hw run --allow-limiting --dry-run` commanded (cubic Hermite spline +
#             the second-order limiter), from its summary;
#   linear:   the same points interpolated linearly at the same rate (the executor before), with
#             no limiting: |secant_k - secant_{k-1}| x rate at each point, from rest at the start.
# Also whether the executor refuses the file without --allow-limiting, and a retarget at the
# control rate (what `jl2p run` plays). Not part of ctest.
#   bash bench/executor_limits.sh [build-dir]
set -euo pipefail
build=${1:-build}
jl2p="$build/nodes/jl2p"
[[ -x "$jl2p" ]] || { echo "executor_limits: $jl2p not built" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$jl2p" generate "a person waves with the right hand" --out "$work/wave.csv" >/dev/null 2>&1

# Peak |acceleration| of linear interpolation of a trajectory CSV at `rate` Hz, over all joints.
linear_peak() {  # file rate
  awk -F, -v rate="$2" '
    /^#/ { next }
    !header { for (i = 2; i <= NF; ++i) if ($i ~ /_(velocity|acceleration)$/) break; joints = i - 2; header = 1; next }
    { t[n] = $1; for (j = 1; j <= joints; ++j) p[n, j] = $(j + 1); ++n }
    END {
      peak = 0
      for (j = 1; j <= joints; ++j) {
        before = 0  # at rest before the first point
        for (k = 1; k < n; ++k) {
          s = (p[k, j] - p[k - 1, j]) / (t[k] - t[k - 1])
          a = (s - before) * rate; if (a < 0) a = -a; if (a > peak) peak = a
          before = s
        }
        a = before * rate; if (a < 0) a = -a; if (a > peak) peak = a  # to rest after the end
      }
      printf "%.1f", peak
    }' "$1"
}

# Peak |v| and |a| over joints from a `hw run` / `run` summary table, with the limits.
summary_peaks() {
  # Rows: joint, max |v|, limit, used, max |a|, limit, used, tracking, limited, clamped.
  awk '$1 == "joint" && $2 == "max" { table = 1; next }
       table && NF == 10 { if ($2 + 0 > v + 0) { v = $2; vl = $3 } if ($5 + 0 > a + 0) { a = $5; al = $6 } lim += $9; next }
       { table = 0 }
       END { printf "peak |v| %s rad/s (limit %s), peak |a| %s rad/s^2 (limit %s), limited commands %d", v, vl, a, al, lim }'
}

play() {  # label trajectory robot rate
  local label=$1 file=$2 robot=$3 rate=$4 out refused
  if [[ $robot == so100_arm ]]; then
    out=$("$jl2p" hw run --hardware "$root/config/hardware/so100_feetech.yaml" --robot "$root/config/robots/so100_arm.urdf" \
      --trajectory "$file" --dry-run --allow-limiting)
    refused=$("$jl2p" hw run --hardware "$root/config/hardware/so100_feetech.yaml" --robot "$root/config/robots/so100_arm.urdf" \
      --trajectory "$file" --dry-run 2>&1 >/dev/null | sed 's/.*within the limits at/refused: at/' || true)
  else
    out=$("$jl2p" run --robot "$robot" --trajectory "$file" --dry-run --allow-limiting)
    refused=$("$jl2p" run --robot "$robot" --trajectory "$file" --dry-run 2>&1 >/dev/null | sed 's/.*within the limits at/refused: at/' || true)
  fi
  echo "$label"
  echo "  linear interpolation at $rate Hz: peak |a| $(linear_peak "$file" "$rate") rad/s^2"
  echo "  executor:                     $(echo "$out" | summary_peaks)"
  echo "  without --allow-limiting:     ${refused:-played, not refused}"
}

for robot in so100_arm:100 upper_body_11dof:200; do
  name=${robot%%:*}
  rate=${robot##*:}
  # The SO-100's servos are tighter than its robot model: plan within the hardware config's
  # limits (a file beyond them is refused whatever the interpolation).
  within=()
  [[ $name == so100_arm ]] && within=(--hardware "$root/config/hardware/so100_feetech.yaml")
  "$jl2p" retarget "$work/wave.csv" --robot "$name" "${within[@]}" --out "$work/$name-12.5.csv" --rate 12.5 >/dev/null 2>&1
  "$jl2p" retarget "$work/wave.csv" --robot "$name" "${within[@]}" --out "$work/$name-$rate.csv" --rate "$rate" >/dev/null 2>&1
  play "$name, retarget's 12.5 Hz output, played at $rate Hz:" "$work/$name-12.5.csv" "$name" "$rate"
  play "$name, retargeted at the control rate ($rate Hz):" "$work/$name-$rate.csv" "$name" "$rate"
done
