#!/usr/bin/env bash
# ctest torch_cross_check: jl2p's models (double and float) against PyTorch on a tiny fresh
# model of each kind, JL2P, sequence and plan (vocabulary 40, embedding 12, hidden 16, 2 LSTM
# layers; the plan model's parser: 40 keys of 12 values, LSTM 10 per direction, slot 14, its
# decoder hidden 16; batch 6 x 8 frames), plus: planted bugs (swapped gates; for the sequence
# model also the attention scale and the time features; for the plan model the parser's LSTM
# and the decoder's GRU gates, the parser's attention scale and pointer mask, the decoder's
# conditions one frame early) must be detected, a truncated dump must be a clear error (exit 2),
# a dump of another kind is refused (exit 2), and the dump tool must refuse to replace an
# existing file without --force.
# Usage: torch_cross_check.sh DUMP_TOOL TORCH_REFERENCE_PY. Exit 77 = skipped (no torch).
set -euo pipefail
dump_tool=$1
reference=$2
python=/usr/bin/python3

if ! "$python" -c 'import torch' 2>/dev/null; then
  echo "SKIPPED: $python cannot import torch (install python3-torch: bash scripts/install-deps.sh)"
  exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/jl2p-torch-check.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*"; exit 1; }

for kind in jl2p sequence plan; do
  echo "== $kind model"
  parser_sizes=()
  [[ $kind != plan ]] || parser_sizes=(--parser-hidden 10 --slot 14)
  "$dump_tool" "$work/$kind.jl2pmodel" "$work/$kind.bin" --make-model --kind "$kind" \
    --vocabulary 40 --embedding 12 --hidden 16 "${parser_sizes[@]}" --batch 6 --steps 8 --seed 3
  "$python" "$reference" check "$work/$kind.jl2pmodel" "$work/$kind.bin" --sensitivity
done

# Existing output, no --force: exit 2, the file is untouched.
before=$(cksum < "$work/jl2p.bin")
set +e
"$dump_tool" "$work/jl2p.jl2pmodel" "$work/jl2p.bin" 2> "$work/refuse.err"
status=$?
set -e
[[ $status -eq 2 ]] || fail "dump over an existing file exited $status, expected 2"
[[ "$(cksum < "$work/jl2p.bin")" == "$before" ]] || fail "existing dump was modified"
grep -q "jl2p.bin" "$work/refuse.err" || fail "refusal does not name the file: $(cat "$work/refuse.err")"

# A truncated dump: one error line naming the file, exit 2.
head -c 1000 "$work/jl2p.bin" > "$work/truncated.bin"
set +e
"$python" "$reference" check "$work/jl2p.jl2pmodel" "$work/truncated.bin" > "$work/trunc.out" 2> "$work/trunc.err"
status=$?
set -e
[[ $status -eq 2 ]] || fail "truncated dump exited $status, expected 2"
grep -q "truncated.bin" "$work/trunc.err" || fail "error does not name the file: $(cat "$work/trunc.err")"

# A dump of the other kind: a clear error (exit 2), not a comparison.
for pair in "sequence jl2p" "plan jl2p" "jl2p plan"; do
  read -r model dump <<< "$pair"
  set +e
  "$python" "$reference" check "$work/$model.jl2pmodel" "$work/$dump.bin" \
    > "$work/kind.out" 2> "$work/kind.err"
  status=$?
  set -e
  [[ $status -eq 2 ]] || fail "a $dump dump against a $model model exited $status, expected 2"
done
echo "torch_cross_check: ok"
