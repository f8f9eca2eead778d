#!/usr/bin/env bash
# Data-parallel training on this machine (issue 17): `jl2p train` as 1 rank x 2 threads against
# 2 ranks x 1 thread (mpirun on loopback), interleaved in one run, at hidden 192 and 1024; the
# samples/s of each epoch and the time rank 0 spent summing the gradients across ranks. Then the
# projection to N machines: gradient bytes per step, a ring all-reduce on 10 GbE, compute per
# step. Not part of ctest; the figures go to bench/RESULTS.md.
#   bash bench/mpi_train.sh [build-dir] [rounds]
set -euo pipefail
build=$(realpath "${1:-build}")
rounds=${2:-2}
jl2p="$build/nodes/jl2p"
[[ -x "$jl2p" ]] || { echo "mpi_train: $jl2p not built" >&2; exit 2; }
"$jl2p" version | grep -q 'data-parallel training.*: built' ||
  { echo "mpi_train: $jl2p is built without MPI" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun=(mpirun --oversubscribe --bind-to none --mca pml ob1 --mca btl self,vader,tcp
  --mca btl_vader_single_copy_mechanism none)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$jl2p" -q data synth --out "$tmp/corpus" --count 1000 --seed 17

# train HIDDEN SAMPLES EPOCHS RANKS THREADS: prints "samples/s communication_s train_s batches"
train() {
  local hidden=$1 samples=$2 epochs=$3 ranks=$4 threads=$5 log="$tmp/log"
  local cmd=("$jl2p" train --data "$tmp/corpus" --out "$tmp/m.jl2pmodel" --force --hidden "$hidden"
    --max-samples "$samples" --max-epochs "$epochs" --no-curriculum --threads "$threads")
  if ((ranks > 1)); then cmd=("${mpirun[@]}" -np "$ranks" "${cmd[@]}"); fi
  "${cmd[@]}" 2>"$log" >/dev/null
  # Epoch lines: "... 1234 samples/s  5.6 s ...": the mean rate over the epochs after the first.
  local rate
  rate=$(grep -o '[0-9]* samples/s' "$log" | awk 'NR > 1 { s += $1; n++ } END { printf "%.0f", n ? s / n : 0 }')
  local comm=0 total=0
  if grep -q 'summing the gradients took' "$log"; then
    read -r comm total < <(sed -n 's/.*summing the gradients took \([0-9.e-]*\) s of \([0-9.e-]*\) s.*/\1 \2/p' "$log")
  fi
  echo "$rate $comm $total $(((samples + 99) / 100 * epochs))"
}

declare -A alone_sum weights
printf '| hidden | layout | round | samples/s | gradient sums per step (ms) | share of the step |\n'
printf '| ---: | --- | ---: | ---: | ---: | ---: |\n'
for hidden in 192 1024; do
  if ((hidden == 192)); then samples=3000 epochs=4; else samples=600 epochs=3; fi
  for round in $(seq "$rounds"); do
    for layout in "1 2" "2 1"; do
      read -r ranks threads <<<"$layout"
      read -r rate comm total batches < <(train "$hidden" "$samples" "$epochs" "$ranks" "$threads")
      per_step=$(awk -v c="$comm" -v b="$batches" 'BEGIN { printf "%.2f", 1000 * c / b }')
      # The step: a batch of 100 at this run's rate; the sums' share of it.
      share=$(awk -v p="$per_step" -v r="$rate" 'BEGIN { printf "%.1f%%", (r > 0 ? 100 * p / (1e5 / r) : 0) }')
      if ((ranks == 1)); then
        per_step="-" share="-"
        alone_sum[$hidden]=$((${alone_sum[$hidden]:-0} + rate))
      fi
      printf '| %s | %s ranks x %s threads | %s | %s | %s | %s |\n' "$hidden" "$ranks" "$threads" \
        "$round" "$rate" "$per_step" "$share"
    done
  done
done
# Weights per size, for the projection ("wrote ... (1 epochs, N weights)").
for hidden in 192 1024; do
  weights[$hidden]=$("$jl2p" train --data "$tmp/corpus" --out "$tmp/w.jl2pmodel" --force --hidden "$hidden" \
    --max-samples 100 --max-epochs 1 --no-curriculum 2>&1 | sed -n 's/.* epochs, \([0-9]*\) weights).*/\1/p')
  echo "hidden $hidden: ${weights[$hidden]} weights, $((weights[$hidden] * 4)) gradient bytes per slice"
done

# Projection to N machines of this kind, one rank of 2 threads each, on a 10 GbE ring
# (1.25 GB/s, 50 us per message): per rank the reduce-scatter sends 2 slices' parts and the
# all-gather one (1.5 x a ring all-reduce's 2 (N - 1) / N of the gradient); compute per step is
# the mean 1 x 2 threads rate above over the batch share of one machine.
echo
printf '| hidden | machines | batch per machine | compute per step (ms) | sums per step (ms) | communication share | speed-up over one machine |\n'
printf '| ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n'
for hidden in 192 1024; do
  for n in 2 4 8 16; do
    for per_machine in 12.5 100 200; do
      [[ $per_machine == 12.5 && $n != 8 ]] && continue  # the paper's batch of 100 over 8
      awk -v h="$hidden" -v n="$n" -v b="$per_machine" -v r="$((alone_sum[$hidden] / rounds))" \
        -v w="${weights[$hidden]}" 'BEGIN {
          compute = 1000 * b / r
          bytes = 1.5 * 2 * (n - 1) / n * 4 * w
          comm = 1000 * bytes / 1.25e9 + 2 * (n - 1) * 0.05
          printf "| %d | %d | %s | %.1f | %.1f | %.1f%% | %.2fx |\n", h, n, b, compute, comm,
                 100 * comm / (compute + comm), n * compute / (compute + comm)
        }'
    done
  done
done
