#!/usr/bin/env bash
# Real mocap to every shipped robot: the KIT-ML release motion 00001 ("A person is walking
# forwards.", MMM XML, 100 Hz) read directly and retargeted, beside the shipped model's
# generated "a person walks forward" (12.5 Hz) in the same run: keypoint error, unreachable
# frames, the verdict and the wall time of each `jl2p retarget`. Not part of ctest; the figures
# go to bench/RESULTS.md.
#   bash bench/mocap_retarget.sh [build-dir] [shared-data-dir]
set -euo pipefail
build=$(realpath "${1:-build}")
data=$(realpath "${2:-$(dirname "$0")/../../shared/data}")
jl2p="$build/nodes/jl2p"
[[ -x "$jl2p" ]] || { echo "mocap_retarget: $jl2p not built" >&2; exit 2; }
[[ -f "$data/kit-ml/00001_mmm.xml" ]] || { echo "mocap_retarget: $data/kit-ml/00001_mmm.xml not found" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$jl2p" generate "a person walks forward" --out "$tmp/generated.json" -q
printf '| robot | motion | keypoint error (mm) | unreachable frames | follows | wall time (s) |\n'
printf '| --- | --- | --- | --- | --- | ---: |\n'
for robot in $("$jl2p" robot list); do
  for motion in "$data/kit-ml/00001_mmm.xml" "$tmp/generated.json"; do
    start=$(date +%s%N)
    out=$("$jl2p" retarget "$motion" --robot "$robot" --out "$tmp/t.csv" --force -q)
    end=$(date +%s%N)
    error=$(grep -o 'median [0-9.]*, p95 [0-9.]*, max [0-9.]*' <<<"$out")
    unreachable=$(grep -o 'unreachable frames: [0-9]* of [0-9]*' <<<"$out" | sed 's/unreachable frames: //')
    follows=$(grep -o 'follows the human motion: [a-z]*' <<<"$out" | sed 's/.*: //')
    ms=$(((end - start) / 1000000))
    printf '| %s | %s | %s | %s | %s | %d.%02d |\n' "$robot" "$(basename "$motion")" "$error" \
      "$unreachable" "$follows" $((ms / 1000)) $((ms % 1000 / 10))
  done
done
