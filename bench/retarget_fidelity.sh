#!/usr/bin/env bash
# Retargeting fidelity over the shipped model's 8 fidelity sentences (bench/retarget_fidelity.cpp),
# measured beside the earlier pipeline in the same run: the robot mappings of commit
# 961da72 (the last one before this work) run without rigid bones, time scaling or damping.
# Not part of ctest; the figures go to bench/RESULTS.md.
#   bash bench/retarget_fidelity.sh [build-dir]
set -euo pipefail
build=${1:-build}
tool="$build/bench/jl2p_retarget_fidelity"
[[ -x "$tool" ]] || { echo "retarget_fidelity: $tool not built (ninja -C $build jl2p_retarget_fidelity)" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
baseline=$(mktemp -d)
trap 'rm -rf "$baseline"' EXIT
cd "$root"
for file in $(git ls-tree --name-only 961da72 config/robots/); do
  git show "961da72:$file" > "$baseline/$(basename "$file")"
done
"$tool" --baseline-robots "$baseline"
echo
echo "### held-out sentences (not used to tune the mappings)"
"$tool" --baseline-robots "$baseline" --held-out
