# Sourced by bench/language.sh and bench/fit_modes.sh (after `cd` to the source tree): the build
# (made if missing) and the held-out corpora of seed 4, which no model was trained or tuned on.
#   source bench/held_out_corpora.sh [BUILD_DIR] [OUT_DIR]; corpus NAME SYNTH_OPTIONS...
# sets build (default build), out (default BUILD_DIR/language) and jl2p. A finished corpus
# (OUT_DIR/NAME/corpus.json) is not made again.
build=${1:-build}
out=${2:-$build/language}
jl2p=$build/nodes/jl2p
[[ -x $jl2p ]] || { cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C "$build" jl2p; }
mkdir -p "$out"
corpus() {  # NAME SYNTH_OPTIONS...
  local dir=$out/$1
  shift
  [[ -f $dir/corpus.json ]] || "$jl2p" -q data synth --count 5000 --seed 4 "$@" --out "$dir"
}
