#!/usr/bin/env bash
# The hot paths' benchmarks of two builds in one run, interleaved round by round (so that the
# machine's drift hits both alike): the training steps and generation (jl2p_bench_model),
# retargeting whole motions and forward kinematics (jl2p_bench_retarget), the control loop
# (jl2p_bench_hw) and sentence to trajectory (jl2p_bench_run). Prints per benchmark the median
# and the minimum of each build over the rounds, and after / before of the medians.
# Usage: bash bench/compare_builds.sh BEFORE_BUILD AFTER_BUILD [ROUNDS]   (default 5 rounds)
set -euo pipefail
before=$(cd "$1" && pwd)
after=$(cd "$2" && pwd)
rounds=${3:-5}
out=$(mktemp -d)
run_round() {  # build label round
  local build=$1 label=$2 round=$3
  "$build/bench/jl2p_bench_model" --benchmark_min_time=1 --benchmark_format=csv \
    --benchmark_filter='BM_TrainingStep/hidden:256/batch:64/T:32/threads:2|BM_GenerateShippedConfig|BM_SequenceGenerate|BM_SequenceTrainingStep|BM_PlanTrainingStep|BM_PlanGenerate' \
    2>/dev/null >"$out/$label.model.$round.csv"
  "$build/bench/jl2p_bench_retarget" --benchmark_format=csv \
    --benchmark_filter='BM_Humanoid20Dof_Walk$|BM_UpperBody11Dof_Wave|BM_ForwardKinematics_Humanoid' \
    2>/dev/null >"$out/$label.retarget.$round.csv"
  "$build/bench/jl2p_bench_hw" --benchmark_format=csv --benchmark_filter=BM_ExecutorCycle \
    2>/dev/null >"$out/$label.hw.$round.csv"
  "$build/bench/jl2p_bench_run" --benchmark_format=csv 2>/dev/null >"$out/$label.run.$round.csv"
}
for round in $(seq 1 "$rounds"); do
  run_round "$before" before "$round"
  run_round "$after" after "$round"
done
/usr/bin/python3 - "$out" "$rounds" <<'EOF'
import csv, glob, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
times = {}  # (label, benchmark) -> [real time in ms]
for path in glob.glob(f"{out}/*.csv"):
    label = path.rsplit("/", 1)[1].split(".")[0]
    with open(path) as f:
        lines = [l for l in f if l.startswith("name,") or l.startswith('"')]
    for row in csv.DictReader(lines):
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[row["time_unit"]]
        times.setdefault((label, row["name"]), []).append(float(row["real_time"]) * scale)
names = sorted({name for _, name in times})
print(f"| benchmark | before, median | after, median | after / before | before, min | after, min |")
print("|---|---:|---:|---:|---:|---:|")
for name in names:
    b, a = times.get(("before", name), []), times.get(("after", name), [])
    if not b or not a:
        print(f"| {name} | {'-' if not b else ''} | {'-' if not a else ''} | only in one build | | |")
        continue
    mb, ma = statistics.median(b), statistics.median(a)
    print(f"| {name} | {mb:.3g} ms | {ma:.3g} ms | {ma / mb:.2f} | {min(b):.3g} ms | {min(a):.3g} ms |")
print(f"({rounds} rounds each, interleaved)")
EOF
