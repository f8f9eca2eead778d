#!/usr/bin/env bash
# Runs the main commands of a jl2p build under valgrind's memcheck: generate, retarget, hw run
# and run with the shipped model on the sim, and a short train (a tiny model, one epoch); then
# the retargeting fidelity tests, which generate with the model inside the binary that links
# Ceres (where two Eigen ABIs once read before a block). Each must end with 0 errors and 0
# definitely lost blocks (valgrind's --error-exitcode). valgrind runs no AVX-512, so the
# program picks its AVX2 kernels there (jl2p/nn/kernels.hpp); generate also runs with the
# generic ones. Part of the test command (scripts/test.sh), under a minute.
#   bash scripts/check-valgrind.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
jl2p=$build/nodes/jl2p
[[ -x $jl2p ]] || { echo "check-valgrind: $jl2p not built" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "check-valgrind: valgrind not found" \
  "(scripts/install-deps.sh installs it)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
sentence="a person waves with the right hand"

memcheck() {  # label, command...
  local label=$1
  shift
  local start=$SECONDS
  if ! valgrind --quiet --error-exitcode=99 --leak-check=full --show-leak-kinds=definite \
      --errors-for-leak-kinds=definite --log-file="$tmp/$label.valgrind" "$@" \
      >"$tmp/$label.out" 2>&1; then
    echo "check-valgrind: $label failed under valgrind: $*" >&2
    tail -5 "$tmp/$label.out" >&2
    head -40 "$tmp/$label.valgrind" >&2
    exit 1
  fi
  echo "check-valgrind: $label: 0 errors, 0 definite leaks ($((SECONDS - start)) s)"
}

memcheck version "$jl2p" version
grep -q "^kernels: avx2 \|^kernels: generic " "$tmp/version.out" ||
  { echo "check-valgrind: unexpected kernels under valgrind: $(grep kernels "$tmp/version.out")" >&2; exit 1; }
memcheck generate "$jl2p" -q generate "$sentence" --out wave.bvh
JL2P_KERNELS=generic memcheck version-generic "$jl2p" version
grep -q "^kernels: generic " "$tmp/version-generic.out" ||
  { echo "check-valgrind: JL2P_KERNELS=generic did not choose the generic kernels" >&2; exit 1; }
JL2P_KERNELS=generic memcheck generate-generic "$jl2p" -q generate "$sentence" --out wave_generic.bvh
memcheck retarget "$jl2p" -q retarget wave.bvh --robot so100_arm --out wave.json --rate 50
memcheck hw-run "$jl2p" -q hw run --robot so100_arm --trajectory wave.json --dry-run
memcheck run "$jl2p" -q run "$sentence" --robot upper_body_11dof --dry-run --csv run.csv
"$jl2p" -q data synth --out corpus --count 24 >/dev/null
printf 'hidden_size: 16\nembedding_dim: 8\nbatch_size: 8\nwindow: 8\nmax_epochs: 1\nthreads: 2\n' \
  >tiny.yaml
memcheck train "$jl2p" -q train --data corpus --config tiny.yaml --out tiny.jl2pmodel
fidelity=$build/retarget/tests/jl2p_retarget_tests
if [[ -x $fidelity ]]; then
  memcheck retarget-fidelity-tests "$fidelity" --gtest_filter='RetargetFidelity.*'
else
  echo "check-valgrind: $fidelity not built (JL2P_BUILD_TESTS=OFF): fidelity tests skipped"
fi
