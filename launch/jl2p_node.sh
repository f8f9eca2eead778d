#!/bin/sh
# How roslaunch starts jl2p_node (launch/jl2p_sim.launch, type="jl2p_node.sh"): a name found
# once in the package, whatever build folders it holds. Runs $JL2P_NODE if set, else jl2p_node
# from PATH, else an installed one (PREFIX/lib/jl2p beside PREFIX/share/jl2p/launch), else the
# one in build/nodes/ros of this source tree.
here=$(dirname "$0")
if [ -n "$JL2P_NODE" ]; then exec "$JL2P_NODE" "$@"; fi
if command -v jl2p_node >/dev/null 2>&1; then exec jl2p_node "$@"; fi
case "$(cd "$here/.." && pwd)" in  # installed: PREFIX/share/jl2p/launch
  */share/jl2p) [ -x "$here/../../../lib/jl2p/jl2p_node" ] && exec "$here/../../../lib/jl2p/jl2p_node" "$@" ;;
esac
exec "$here/../build/nodes/ros/jl2p_node" "$@"
