#!/usr/bin/env bash
# Checks that jl2p works installed: `cmake --install` of a build into a temporary prefix, the
# installed jl2p run on the sim from an unrelated folder (it finds its shipped files in
# PREFIX/share/jl2p), the prefix moved elsewhere, a copied binary without its share folder
# (one error naming where it looked), and the Debian package from `cpack -G DEB` unpacked into a
# clean prefix; on x86-64, that package on CPUs without AVX-512 and without AVX (qemu-user): it
# names its fallback kernels, refuses a set the CPU lacks, and plays the main job's trajectory
# as the native run does, within rounding. Part of the test command (scripts/test.sh).
#   bash scripts/check-install.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
unset JL2P_KERNELS  # each run below picks its kernels from the CPU
build=$(realpath "${1:-build}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sentence="a person waves with the right hand"

fail() {
  echo "check-install: $*" >&2
  exit 1
}

# A dry run of the main job with the installed program in PREFIX, from an empty folder; the
# folder (with its out.csv) is left in $work.
run_installed() {  # prefix, label
  local prefix=$1
  work=$(mktemp -d -p "$tmp")
  (cd "$work" && "$prefix/bin/jl2p" version) | grep -q "shipped files: $prefix/share/jl2p (installed)" ||
    fail "$2: jl2p version does not name $prefix/share/jl2p"
  (cd "$work" && "$prefix/bin/jl2p" run "$sentence" --robot upper_body_11dof --dry-run --csv out.csv \
    >run.log 2>&1) ||
    fail "$2: jl2p run failed: $(tail -3 "$work/run.log")"
  [[ -s "$work/out.csv" ]] || fail "$2: no trajectory written"
  echo "check-install: $2: jl2p run on the sim works ($(grep -c . "$work/out.csv") lines of trajectory)"
}

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
[[ -f "$tmp/prefix/share/jl2p/models/plan_procedural.jl2pmodel" ]] || fail "models not installed"
[[ -f "$tmp/prefix/share/jl2p/launch/jl2p_sim.launch" ]] || fail "launch files not installed"
run_installed "$tmp/prefix" "cmake --install"

mv "$tmp/prefix" "$tmp/moved"
run_installed "$tmp/moved" "moved prefix"

mkdir -p "$tmp/lone/bin"
cp "$tmp/moved/bin/jl2p" "$tmp/lone/bin/jl2p"
set +e
message=$(cd "$tmp" && "$tmp/lone/bin/jl2p" run "$sentence" --robot upper_body_11dof --dry-run 2>&1)
status=$?
set -e
((status != 0)) || fail "a copied binary without its share folder ran"
[[ "$message" == *"$tmp/lone/share/jl2p/"* ]] || fail "the copied binary's error does not say where it looked: $message"
echo "check-install: copied binary: refused, naming $tmp/lone/share/jl2p"

# Packaged in the temporary folder: a copy of the share folder left in the build folder would be
# a second jl2p_sim.launch for roslaunch, which searches the source tree.
(cd "$build" && cpack -G DEB -B "$tmp/package" >/dev/null 2>&1) || fail "cpack -G DEB failed"
deb=$(ls -t "$tmp/package"/jl2p_*.deb | head -1)
dpkg-deb -x "$deb" "$tmp/deb"
run_installed "$tmp/deb/usr" "Debian package $(basename "$deb")"

# The package on other CPUs, emulated by qemu-user: Haswell (AVX2, no AVX-512) and Nehalem
# (x86-64-v2: SSE4.2, no AVX). The trajectory is the native one within 5e-4 x max(1, |value|)
# (each kernel set sums in its own order; docs/model.md, "Threads and determinism"; measured: positions
# within 6e-7 rad, the worst value 7.7e-5 relative, an acceleration).
same_trajectory() {  # a.csv b.csv: the same rows and columns, numbers within 5e-4 x max(1, |v|)
  awk -F, 'function differ(what) { print what; failed = 1; exit 1 }
    NR == FNR { row[FNR] = $0; rows = FNR; next }
    { if (!(FNR in row)) differ("more rows")
      n = split(row[FNR], a, ","); if (n != NF) differ("row " FNR ": other columns")
      for (i = 1; i <= NF; ++i) {
        if (a[i] == $i && a[i] !~ /^[-+]?(nan|NaN|NAN)$/) continue
        number = "^-?[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?$"
        if (a[i] !~ number || $i !~ number) differ("row " FNR ": " a[i] " vs " $i)
        d = a[i] - $i; if (d < 0) d = -d; m = a[i] < 0 ? -a[i] : a[i]; if (m < 1) m = 1
        if (!(d <= 5e-4 * m)) differ("row " FNR " column " i ": " a[i] " vs " $i)
      }
      last = FNR }
    END { if (failed) exit 1; if (last != rows) { print "fewer rows"; exit 1 } }' "$1" "$2"
}
if [[ $(uname -m) == x86_64 ]]; then
  command -v qemu-x86_64 >/dev/null ||
    fail "qemu-x86_64 not found (scripts/install-deps.sh installs qemu-user)"
  jl2p_deb=$tmp/deb/usr/bin/jl2p
  native=$work/out.csv  # the package's native run above
  for cpu in Haswell:avx2:avx512 Nehalem:generic:avx2; do
    IFS=: read -r model kernels lacking <<<"$cpu"
    qemu=(qemu-x86_64 -cpu "$model")
    work=$tmp/qemu-$model
    mkdir -p "$work"
    # qemu warns of CPUID bits it does not emulate: only jl2p's own lines are read.
    version=$("${qemu[@]}" "$jl2p_deb" version 2>/dev/null) ||
      fail "$model: the package does not start under qemu (SIGILL?)"
    [[ $version == *"kernels: $kernels ("*"chosen from the CPU"* ]] ||
      fail "$model: jl2p version does not name the $kernels kernels: $(grep kernels <<<"$version")"
    set +e
    refused=$(JL2P_KERNELS=$lacking "${qemu[@]}" "$jl2p_deb" version 2>&1)
    status=$?
    set -e
    ((status == 2)) && [[ $refused == *"this CPU cannot run the '$lacking' kernels"* ]] ||
      fail "$model: JL2P_KERNELS=$lacking was not refused (exit $status): $refused"
    (cd "$work" && "${qemu[@]}" "$jl2p_deb" run "$sentence" --robot upper_body_11dof --dry-run \
      --csv out.csv >run.log 2>&1) || fail "$model: jl2p run failed: $(tail -3 "$work/run.log")"
    difference=$(same_trajectory "$native" "$work/out.csv") ||
      fail "$model: the trajectory differs from the native one: $difference"
    echo "check-install: package under qemu -cpu $model: $kernels kernels, refuses $lacking," \
      "the main job's trajectory is the native one within rounding"
  done
fi
