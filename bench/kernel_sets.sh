#!/usr/bin/env bash
# The model benchmarks (jl2p_bench_model) under every kernel set this CPU runs
# (JL2P_KERNELS=generic|avx2|avx512, jl2p/nn/kernels.hpp) and, when given, under a baseline
# build, interleaved round by round in one run so that the machine's drift hits all alike.
# Prints, per benchmark, the median of the rounds for each column (training: samples/s;
# generation: ms per call) and each column's ratio to the baseline.
#
# Usage: bench/kernel_sets.sh [--build DIR] [--baseline DIR] [--rounds N] [--filter REGEX]
#   --build DIR      build tree with bench/jl2p_bench_model (default: build)
#   --baseline DIR   another build tree to measure beside it (e.g. the previous commit's)
#   --rounds N       rounds of every column (default 3)
#   --filter REGEX   Google Benchmark filter (default: the torch_reference.sh set)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$repo/build
baseline=""
rounds=3
filter='BM_TrainingStep/.*/threads:2/|BM_Generate'
while (($#)); do
  case $1 in
    --build) build=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --filter) filter=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "kernel_sets.sh: error: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ $rounds =~ ^[1-9][0-9]?$ ]] || { echo "kernel_sets.sh: error: --rounds $rounds: 1 to 99" >&2; exit 2; }
for dir in "$build" ${baseline:+"$baseline"}; do
  [[ -x $dir/bench/jl2p_bench_model ]] ||
    { echo "kernel_sets.sh: error: $dir/bench/jl2p_bench_model not built" >&2; exit 2; }
done
sets=$("$build/nodes/jl2p" version | sed -n 's/^kernels: .*this CPU runs: //p' | tr -d ',')
[[ -n $sets ]] || { echo "kernel_sets.sh: error: $build/nodes/jl2p version names no kernels" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/jl2p-kernel-sets.XXXXXX")
trap 'rm -rf "$work"' EXIT
echo "== $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== columns: ${baseline:+baseline ($baseline) }$sets; $rounds rounds"
measure() {  # column, round, benchmark program (JL2P_KERNELS as set by the caller)
  "$3" --benchmark_filter="$filter" --benchmark_min_time=3 --benchmark_format=json \
    >"$work/$1.$2.json" 2>"$work/$1.$2.log" ||
    { echo "kernel_sets.sh: error: $1, round $2: $3 failed:" >&2; tail -5 "$work/$1.$2.log" >&2; exit 1; }
}
for ((r = 1; r <= rounds; ++r)); do
  [[ -z $baseline ]] || measure baseline "$r" "$baseline/bench/jl2p_bench_model"
  for set in $sets; do
    JL2P_KERNELS=$set measure "$set" "$r" "$build/bench/jl2p_bench_model"
  done
  echo "== round $r done (load $(cut -d' ' -f1-3 /proc/loadavg))"
done
/usr/bin/python3 - "$work" "$rounds" ${baseline:+baseline} $sets <<'PY'
import json, statistics, sys
work, rounds, columns = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
def figure(b):  # samples/s for training, ms per call for generation
    if "items_per_second" in b and "Training" in b["name"]:
        return b["items_per_second"], "samples/s"
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
    return b["real_time"] * scale, "ms"
table = {}
for c in columns:
    for r in range(1, rounds + 1):
        for b in json.load(open(f"{work}/{c}.{r}.json"))["benchmarks"]:
            value, unit = figure(b)
            table.setdefault((b["name"], unit), {}).setdefault(c, []).append(value)
head = "| benchmark | unit | " + " | ".join(f"{c} (median; rounds)" for c in columns)
print(head + (" | " + " | ".join(f"{c} / baseline" for c in columns if c != "baseline") if "baseline" in columns else "") + " |")
print("|" + "---|" * (head.count("|")) + ("---|" * (len(columns) - 1) if "baseline" in columns else ""))
for (name, unit), values in table.items():
    med = {c: statistics.median(v) for c, v in values.items()}
    cells = [f"{med[c]:.4g} ({', '.join(f'{x:.4g}' for x in values[c])})" if c in med else "-"
             for c in columns]
    ratios = []
    if "baseline" in columns:
        for c in columns:
            if c == "baseline": continue
            if c not in med or "baseline" not in med:
                ratios.append("-")
                continue
            ratio = med[c] / med["baseline"] if unit == "samples/s" else med["baseline"] / med[c]
            ratios.append(f"{ratio:.3f}")
    print(f"| {name} | {unit} | " + " | ".join(cells + ratios) + " |")
print("(ratio > 1: faster than the baseline)")
PY
