#!/usr/bin/env bash
# Checks that a jl2p program runs on every x86-64-v2 CPU: no function outside the AVX kernel
# sets (jl2p_core/nn/src/kernels/kernel_set.inc: namespaces jl2p::nn::kernels::avx2/avx512 and
# their private Eigen, jl2p_eigen_avx2/avx512) holds an instruction of AVX or later (a VEX or
# EVEX instruction, a ymm/zmm/mask register, or BMI, LZCNT, MOVBE). Such a function would be
# reached before the kernels are chosen and end the program with SIGILL on an older CPU. And
# the other way round, that the AVX2 set holds ymm code and the AVX-512 set zmm code (a build
# that lost their -march would pass the first check and run 2-3x slower).
# TZCNT is not counted: GCC emits `rep bsf` for a count of trailing zeros (libstdc++'s from_chars
# has one), which has TZCNT's encoding (f3 0f bc) and runs as BSF on a CPU without BMI1; a
# program built for x86-64-v2 emits no other TZCNT.
# Part of the test command (scripts/test.sh); x86-64 only.
#   bash scripts/check-isa.sh PROGRAM...
set -euo pipefail
(($#)) || { echo "usage: check-isa.sh PROGRAM..." >&2; exit 2; }
status=0
for program in "$@"; do
  [[ -x $program ]] || { echo "check-isa: $program: no such program" >&2; exit 2; }
  report=$(objdump -d --no-show-raw-insn -C "$program" | awk '
    # A function label: "0000000000401000 <name>:"
    /^[0-9a-f]+ <.*>:$/ {
      name = substr($0, index($0, "<") + 1); sub(/>:$/, "", name)
      private = name ~ /(jl2p_eigen_avx(2|512)::|jl2p::nn::kernels::avx(2|512)::)/
      set = name ~ /(jl2p_eigen_avx512::|jl2p::nn::kernels::avx512::)/ ? "avx512" : "avx2"
      functions++; next
    }
    NF < 2 { next }
    private {
      if (set == "avx2" && $0 ~ /%ymm/) wide["avx2"]++
      if (set == "avx512" && $0 ~ /%zmm/) wide["avx512"]++
      next
    }
    {
      line = $0; sub(/^[ \t]*[0-9a-f]+:[ \t]*/, "", line)
      n = split(line, word, /[ \t]+/); w = 1
      # Skip every prefix: rex.W, {vex}, {evex}, lock, rep, xacquire, segment overrides, ...
      while (w < n && word[w] ~ /^(rex(\.[WRXB]+)?|\{e?vex[23]?\}|lock|rep|repz|repnz|repe|repne|notrack|bnd|data16|addr32|xacquire|xrelease|cs|ds|ss|es|fs|gs)$/) w++
      op = word[w]
      if ((op ~ /^v/ && op !~ /^ver[rw]$/) || line ~ /%[yz]mm|%k[0-7]|\{vex|\{evex/ ||
          op ~ /^(andn|bextr|blsi|blsmsk|blsr|bzhi|lzcnt|mulx|pdep|pext|rorx|sarx|shlx|shrx|movbe)$/) {
        if (!(name in seen)) { seen[name] = line; bad++ }
      }
    }
    END {
      for (n in seen) print "  " n ": " seen[n]
      printf "%d functions, %d outside the AVX kernels use AVX or later; AVX2 set: %d ymm " \
        "instructions, AVX-512 set: %d zmm\n", functions, bad, wide["avx2"], wide["avx512"]
    }')
  summary=$(tail -1 <<<"$report")
  read -r functions avx2 avx512 < <(sed -E 's/^([0-9]+) functions.*AVX2 set: ([0-9]+) ymm.*: ([0-9]+) zmm$/\1 \2 \3/' <<<"$summary")
  if [[ $summary != *", 0 outside"* ]] || ((functions == 0)); then
    echo "check-isa: $program: $summary:" >&2
    head -20 <<<"$report" >&2
    status=1
  elif ((avx2 == 0 || avx512 == 0)); then
    echo "check-isa: $program: $summary: a kernel set lacks its instructions (lost -march?)" >&2
    status=1
  else
    echo "check-isa: $program: $summary"
  fi
done
exit $status
