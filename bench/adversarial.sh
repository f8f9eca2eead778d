#!/usr/bin/env bash
# Adversarial inputs for the jl2p CLI: about two thousand broken configs, motions, trajectories,
# models, corpora and option values (bench/adversarial_inputs.py makes them from valid files
# that jl2p writes here first), each run once with `timeout 60` in a folder of its own, two at a
# time. A case expected to be refused must exit 2 with exactly one "jl2p: error: " line (not an
# internal error) and leave no file; a valid control must exit 0. Robot motion only ever runs
# with --dry-run (the sim). Not part of ctest.
#   bash bench/adversarial.sh BUILD_DIR [OUT_DIR]     (OUT_DIR default /tmp/jl2p-adversarial)
# Prints a table of outcome counts per kind of input; every case that is not ok is listed, with
# its command, exit code and first stderr line, in OUT_DIR/failures.txt. Exits 0 whatever the
# outcomes (2 only when it cannot run at all).
set -uo pipefail
if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: bash bench/adversarial.sh BUILD_DIR [OUT_DIR]" >&2
  exit 2
fi
build=$(realpath "$1")
out=$(realpath -m "${2:-/tmp/jl2p-adversarial}")
here=$(dirname "$(realpath "$0")")
jl2p="$build/nodes/jl2p"
python=/usr/bin/python3
[[ -x "$jl2p" ]] || { echo "adversarial: $jl2p not built" >&2; exit 2; }
[[ -f /work/shared/data/kit-ml/00001_mmm.xml ]] || echo "adversarial: warning: the KIT-ML sample is missing" >&2

# A copy of the binary, so that a rebuild during the run cannot mix two builds (it finds the
# configs and models through JL2P_DATA_DIR, the source tree).
repo=$(dirname "$here")
export JL2P_DATA_DIR="$repo"

# Per case: 60 s, then SIGTERM (and SIGKILL 5 s later); 4 GiB of address space, so that an
# allocation bomb fails in the case instead of starving the machine.
export CASE_TIMEOUT=60 CASE_MEMORY_KB=$((4 * 1024 * 1024)) OUT="$out"
jobs=2
started=$(date +%s)

# A fresh run: only what this script owns under OUT_DIR is removed.
mkdir -p "$out"
rm -rf "$out/inputs" "$out/runs" "$out/logs" "$out/results" "$out/argv" \
  "$out/cases.tsv" "$out/results.tsv" "$out/failures.txt" "$out/summary.txt"
mkdir -p "$out/inputs/base" "$out/runs" "$out/logs" "$out/results"
base="$out/inputs/base"
snapshot="$out/jl2p"
for attempt in $(seq 30); do  # a rebuild may be relinking it right now: copy one that runs
  built=$(stat -c '%y' "$jl2p" | cut -d. -f1)
  cp "$jl2p" "$snapshot" 2>/dev/null && "$snapshot" --version >/dev/null 2>&1 && break
  sleep 2
done
"$snapshot" --version >/dev/null 2>&1 || { echo "adversarial: cannot run a copy of $jl2p" >&2; exit 2; }

# ---- 1. Valid starting points, written by jl2p itself --------------------------------------
setup() {
  "$snapshot" -q "$@" >>"$out/setup.log" 2>&1 || { echo "adversarial: setup failed: jl2p $*" >&2; tail -3 "$out/setup.log" >&2; exit 2; }
}
: >"$out/setup.log"
for ext in csv json bvh; do setup generate "a person waves" --out "$base/wave.$ext"; done
setup retarget "$base/wave.csv" --robot upper_body_11dof --out "$base/traj.csv"      # 12.5 Hz
setup retarget "$base/wave.csv" --robot upper_body_11dof --out "$base/traj.json"
setup retarget "$base/wave.csv" --robot upper_body_11dof --rate 200 --out "$base/traj200.csv"
setup retarget "$base/wave.csv" --robot upper_body_11dof --rate 200 --out "$base/traj200.json"
setup run "a person waves" --robot upper_body_11dof --no-execute --csv "$base/plan.csv"
setup run "a person waves" --robot upper_body_11dof --no-execute --csv "$base/plan.json"
setup data synth --count 40 --seed 1 --out "$base/corpus"

# ---- 2. The adversarial inputs and their command lines -------------------------------------
"$python" "$here/adversarial_inputs.py" "$snapshot" "$out" || { echo "adversarial: input generation failed" >&2; exit 2; }
total=$(wc -l <"$out/cases.tsv")
files=$(find "$out/inputs" -mindepth 1 -not -type d -o -type d -name '*.*' | wc -l)  # files, links, FIFOs, folders posing as files

# ---- 3. Run and classify every case ----------------------------------------------------------
# results/ID: ID, kind, expect, class, exit code, milliseconds, first stderr line, first
# "jl2p: error:" line (tab-separated).
run_case() {
  local id=$1 kind expect name
  IFS=$'\t' read -r _ kind expect name < <(grep -m1 "^$id	" "$OUT/cases.tsv")
  local dir="$OUT/runs/$id" err="$OUT/logs/$id.err" args=()
  rm -rf "$dir" && mkdir -p "$dir"
  mapfile -d '' args <"$OUT/argv/$id"
  local t0 t1 rc attempt
  for attempt in $(seq 60); do
    t0=$(date +%s%N)
    (cd "$dir" && ulimit -v "$CASE_MEMORY_KB" && exec timeout -k 5 "$CASE_TIMEOUT" "${args[@]}") \
      </dev/null >"$OUT/logs/$id.out" 2>"$err"
    rc=$?
    t1=$(date +%s%N)
    # The binary cannot be started while a rebuild relinks it: wait and run the case again.
    ((rc == 126 || rc == 127)) && grep -q '^timeout: failed to run command' "$err" || break
    sleep 2
  done
  local ms=$(((t1 - t0) / 1000000))
  local nerr internal crash_text leftovers tmps
  nerr=$(grep -ac '^jl2p: error: ' "$err")
  internal=$(grep -ac '^jl2p: error: internal error' "$err")
  crash_text=$(grep -acE 'terminate called|Segmentation|AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|: runtime error: |stack smashing|double free|free\(\): invalid|malloc\(\): |core dumped' "$err")
  leftovers=$(find "$dir" -mindepth 1 | wc -l)
  tmps=$(find "$dir" -name '*.tmp*' | wc -l)
  local class
  if ((ms >= CASE_TIMEOUT * 1000 || rc == 124)); then class=hang
  elif (((rc >= 128 && rc != 130) || crash_text > 0)); then class=crash
  elif ((internal > 0)); then class=internal_error
  elif [[ $expect == reject ]]; then
    if ((rc == 0)); then class=silent_acceptance
    elif ((leftovers > 0)); then class=leftover
    elif ((rc != 2 || nerr != 1)); then class=unclear
    else class=ok
    fi
  else
    if ((tmps > 0)); then class=leftover
    elif ((rc != 0)); then class=control_failed
    else class=ok
    fi
  fi
  local first errline
  first=$(head -n1 "$err" | cut -c1-400 | tr -d '\r\n' | LC_ALL=C tr -c '[:print:]' '?')
  errline=$(grep -a -m1 '^jl2p: error: ' "$err" | cut -c1-400 | tr -d '\r\n' | LC_ALL=C tr -c '[:print:]' '?')
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$id" "$kind" "$expect" "$class" "$rc" "$ms" "$first" "$errline" \
    >"$OUT/results/$id"
}
export -f run_case
echo "adversarial: $total cases on $files input files, $jobs at a time, ${CASE_TIMEOUT}s each at most ($jl2p of $built, copied to $snapshot)"
cut -f1 "$out/cases.tsv" | xargs -P "$jobs" -n 1 bash -c 'run_case "$1"' _
while read -r id _; do cat "$out/results/$id"; done <"$out/cases.tsv" >"$out/results.tsv"

# ---- 4. Summary table and the list of failures ------------------------------------------------
classes="ok hang crash internal_error leftover silent_acceptance unclear control_failed"
awk -F'\t' -v classes="$classes" '
  BEGIN { n = split(classes, cls, " ") }
  { if (!($2 in seen)) { seen[$2] = 1; kinds[++k] = $2 }
    count[$2, $4]++; total[$4]++; cases[$2]++; controls[$2] += ($3 == "accept"); all++ }
  END {
    printf "| kind | cases (controls) |"; for (i = 1; i <= n; i++) printf " %s |", cls[i]; printf "\n"
    printf "| --- | ---: |"; for (i = 1; i <= n; i++) printf " ---: |"; printf "\n"
    for (j = 1; j <= k; j++) {
      printf "| %s | %d (%d) |", kinds[j], cases[kinds[j]], controls[kinds[j]]
      for (i = 1; i <= n; i++) printf " %d |", count[kinds[j], cls[i]]
      printf "\n"; ctl += controls[kinds[j]]
    }
    printf "| total | %d (%d) |", all, ctl; for (i = 1; i <= n; i++) printf " %d |", total[cls[i]]; printf "\n"
  }' "$out/results.tsv" | tee "$out/summary.txt"

# A command for the list: each argument shell-quoted, long ones shortened, the copy of the
# binary named as the build's.
show_command() {
  local a q line=""
  mapfile -d '' args <"$out/argv/$1"
  args[0]=$jl2p
  for a in "${args[@]}"; do
    if ((${#a} > 160)); then a="${a:0:60}...(${#a} characters)...${a: -40}"; fi
    printf -v q '%q' "$a"
    line+="$q "
  done
  echo "${line% }"
}
{
  echo "# jl2p adversarial inputs: every case that is not ok, by kind and class"
  echo "# $jl2p built $built (run as the copy $snapshot with JL2P_DATA_DIR=$repo)"
  echo "# $(date -u '+%Y-%m-%d %H:%M UTC'), $total cases; classes: $classes"
  echo "# (stderr files: $out/logs/ID.err; the case's folder: $out/runs/ID)"
  for kind in $(cut -f2 "$out/results.tsv" | awk '!s[$0]++'); do
    awk -F'\t' -v k="$kind" '$2 == k && $4 != "ok"' "$out/results.tsv" | sort -t$'\t' -k4,4 -s >"$out/.failures.tmp"
    [[ -s "$out/.failures.tmp" ]] || continue
    echo
    echo "## $kind ($(wc -l <"$out/.failures.tmp") not ok)"
    while IFS=$'\t' read -r id _ expect class rc ms first errline; do
      name=$(grep -m1 "^$id	" "$out/cases.tsv" | cut -f4)
      echo "- [$class] $id (expected $expect; exit $rc; $ms ms): $name"
      echo "    command: $(show_command "$id")"
      echo "    stderr:  $first"
      [[ -n "$errline" && "$errline" != "$first" ]] && echo "    error:   $errline"
      if [[ $class == leftover ]]; then
        echo "    left:    $(cd "$out/runs/$id" && find . -mindepth 1 | head -5 | tr '\n' ' ')"
      fi
    done <"$out/.failures.tmp"
  done
} >"$out/failures.txt"
rm -f "$out/.failures.tmp"

elapsed=$(($(date +%s) - started))
not_ok=$(awk -F'\t' '$4 != "ok"' "$out/results.tsv" | wc -l)
echo
echo "adversarial: $total cases ($files input files) in ${elapsed}s; $not_ok not ok, listed in $out/failures.txt"
echo "slowest cases:"
sort -t$'\t' -k6,6nr "$out/results.tsv" | head -5 | awk -F'\t' '{ printf "  %s %s %d ms (%s)\n", $1, $4, $6, $3 }'
if ! cmp -s "$jl2p" "$snapshot"; then
  echo "adversarial: note: $jl2p was rebuilt during the run; the results are those of the copy of $built"
fi
exit 0
