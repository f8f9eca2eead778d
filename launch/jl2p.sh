#!/bin/sh
# How a launch file runs the jl2p tool (launch/jl2p_sim.launch: robot_description from
# `jl2p robot urdf`): $JL2P_BIN if set, else jl2p from PATH, else an installed one
# (PREFIX/bin beside PREFIX/share/jl2p/launch), else build/nodes/jl2p of this source tree.
here=$(dirname "$0")
if [ -n "$JL2P_BIN" ]; then exec "$JL2P_BIN" "$@"; fi
if command -v jl2p >/dev/null 2>&1; then exec jl2p "$@"; fi
case "$(cd "$here/.." && pwd)" in  # installed: PREFIX/share/jl2p/launch
  */share/jl2p) [ -x "$here/../../../bin/jl2p" ] && exec "$here/../../../bin/jl2p" "$@" ;;
esac
exec "$here/../build/nodes/jl2p" "$@"
