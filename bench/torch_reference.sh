#!/usr/bin/env bash
# The PyTorch cross-check of a model and the speed baseline of the JL2P model, in one run:
#   1. jl2p_model_reference_dump + torch_reference.py check: jl2p (double and float) against
#      PyTorch float64 on one batch of MODEL, of any kind (JL2P, sequence, or plan: its parser
#      and decoder; default: the shipped JL2P model, else a fresh hidden-192 / embedding-128
#      JL2P model), with the planted bugs of --sensitivity; exits non-zero on disagreement.
#   2. PyTorch speed (torch_reference.py speed), then jl2p's Google Benchmark
#      (jl2p_bench_model: BM_TrainingStep at 2 threads, BM_Generate, BM_GenerateShippedConfig),
#      then the side-by-side table with the ratios. JL2P only, whatever MODEL's kind: these
#      are fixed workloads of fresh JL2P models, not of MODEL.
# PyTorch runs at its best: Debian's python3-torch on libopenblas0-pthread, OPENBLAS_CORETYPE
# and OPENBLAS_L2_SIZE unset, torch.set_num_threads(2) for training and 1 for generation.
#
# Usage: bench/torch_reference.sh [--build DIR] [--model FILE] [--check-only]
#   --build DIR   build tree with jl2p_bench_model and jl2p_model_reference_dump
#                 (default: build-torch, else build, next to this script's repository)
#   --model FILE  the model file to cross-check, JL2P, sequence or plan
#   --check-only  stop after the cross-check (step 1)
set -euo pipefail
unset OPENBLAS_CORETYPE OPENBLAS_L2_SIZE OPENBLAS_NUM_THREADS OMP_NUM_THREADS

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
python=/usr/bin/python3
build=""
model=""
check_only=0
while (($#)); do
  case $1 in
    --build) build=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --check-only) check_only=1; shift ;;
    -h|--help) sed -n '2,18p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "torch_reference.sh: error: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
# --check-only needs only the dump tool, the speed run also the benchmark.
needed=(jl2p_model_reference_dump)
((check_only)) || needed+=(jl2p_bench_model)
if [[ -z $build ]]; then
  for candidate in "$repo/build-torch" "$repo/build"; do
    [[ -x $candidate/bench/${needed[-1]} ]] && { build=$candidate; break; }
  done
fi
dump_tool=$build/bench/jl2p_model_reference_dump
bench=$build/bench/jl2p_bench_model
for tool in "${needed[@]}"; do
  if [[ ! -x $build/bench/$tool ]]; then
    echo "torch_reference.sh: error: $build/bench/$tool not built (ninja -C BUILD" \
         "${needed[*]}; or pass --build DIR)" >&2
    exit 2
  fi
done
if ! "$python" -c 'import torch' 2>/dev/null; then
  echo "torch_reference.sh: error: $python cannot import torch (bash scripts/install-deps.sh" \
       "installs python3-torch and libopenblas0-pthread)" >&2
  exit 2
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/jl2p-torch-reference.XXXXXX")
trap 'rm -rf "$work"' EXIT

echo "== machine: $(nproc) CPUs, $(uptime | sed 's/.*load average/load average/')"
echo "== BLAS: $(readlink -f /etc/alternatives/libblas.so.3-* 2>/dev/null | head -1)"

echo "== cross-check: jl2p vs PyTorch on one batch"
make_model=()
if [[ -z $model ]]; then
  if [[ -f $repo/models/jl2p_procedural.jl2pmodel ]]; then
    model=$repo/models/jl2p_procedural.jl2pmodel
  else
    model=$work/fresh.jl2pmodel
    make_model=(--make-model --vocabulary 200 --embedding 128 --hidden 192)
  fi
fi
"$dump_tool" "$model" "$work/dump.bin" "${make_model[@]}" --batch 16 --steps 32 --seed 1
"$python" "$repo/bench/torch_reference.py" check "$model" "$work/dump.bin" --sensitivity
((check_only)) && exit 0

echo "== speed: PyTorch"
"$python" "$repo/bench/torch_reference.py" speed --out "$work/torch.json"
echo "== speed: jl2p (Google Benchmark)"
"$bench" --benchmark_filter='BM_TrainingStep/.*/threads:2/|BM_Generate' \
  --benchmark_min_time=3 --benchmark_out="$work/jl2p.json" --benchmark_out_format=json
echo "== side by side (load now: $(uptime | sed 's/.*load average: //'))"
"$python" "$repo/bench/torch_reference.py" compare "$work/torch.json" "$work/jl2p.json"
