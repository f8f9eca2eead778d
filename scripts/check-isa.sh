#!/usr/bin/env bash
# Checks that a jl2p program runs on every x86-64-v2 CPU: no function outside the AVX kernel
# sets (jl2p_core/src/nn/kernels/kernel_set.inc: namespaces jl2p::nn::kernels::avx2/avx512 and
# their private Eigen, jl2p_eigen_avx2/avx512) holds an instruction of AVX or later (a VEX or
# EVEX instruction, a ymm/zmm/mask register, or BMI, LZCNT, MOVBE). Such a function would be
# reached before the kernels are chosen and end the program with SIGILL on an older CPU.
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
      functions++; next
    }
    private || NF < 2 { next }
    {
      line = $0; sub(/^[ \t]*[0-9a-f]+:[ \t]*/, "", line)
      split(line, word, /[ \t]+/); op = word[1]
      if (op ~ /^(rex|lock|rep|repz|repnz|notrack|bnd|data16|addr32|cs|ds|ss|es|fs|gs)$/) op = word[2]
      if ((op ~ /^v/ && op !~ /^ver[rw]$/) || line ~ /%[yz]mm|%k[0-7]/ ||
          op ~ /^(andn|bextr|blsi|blsmsk|blsr|bzhi|lzcnt|tzcnt|mulx|pdep|pext|rorx|sarx|shlx|shrx|movbe)$/) {
        if (!(name in seen)) { seen[name] = line; bad++ }
      }
    }
    END {
      for (n in seen) print "  " n ": " seen[n]
      printf "%d functions, %d outside the AVX kernels use AVX or later\n", functions, bad
    }')
  summary=$(tail -1 <<<"$report")
  if [[ $summary != *", 0 outside"* ]]; then
    echo "check-isa: $program: $summary:" >&2
    head -20 <<<"$report" >&2
    status=1
  else
    echo "check-isa: $program: $summary"
  fi
done
exit $status
