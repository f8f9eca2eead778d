#!/usr/bin/env bash
# Checks that jl2p works installed: `cmake --install` of a build into a temporary prefix, the
# installed jl2p run on the sim from an unrelated folder (it finds its shipped files in
# PREFIX/share/jl2p), the prefix moved elsewhere, a copied binary without its share folder
# (one error naming where it looked), and the Debian package from `cpack -G DEB` unpacked into a
# clean prefix. Part of the test command (scripts/test.sh).
#   bash scripts/check-install.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sentence="a person waves with the right hand"

fail() {
  echo "check-install: $*" >&2
  exit 1
}

# A dry run of the main job with the installed program in PREFIX, from an empty folder.
run_installed() {  # prefix, label
  local prefix=$1 work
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
[[ -f "$tmp/prefix/share/jl2p/models/sequence_procedural.jl2pmodel" ]] || fail "models not installed"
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
