#!/usr/bin/env bash
# jl2p_node's memory: resident set (VmRSS) after start-up and after executing one sentence on
# the sim, on a private roscore (127.0.0.1, a free port). The latency figure is
# bench/run_bench.cpp's (jl2p_bench_run); the node also reports it per command on `status`.
# Usage: bash bench/run_bench.sh [BUILD_DIR]   (default: build; needs ROS, see install-deps.sh)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
model=$src/models/jl2p_procedural.jl2pmodel
if [[ ! -f $model ]]; then  # the benchmark writes an untrained model of the same work
  "$build/bench/jl2p_bench_run" --benchmark_min_time=0.01 >/dev/null 2>&1
  model=/tmp/jl2p_bench_run_untrained.jl2pmodel
fi
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$(mktemp -d)
roscore -p "$port" >/dev/null 2>&1 &
core=$!
node=""
trap 'kill -INT $node $core 2>/dev/null || true; wait 2>/dev/null || true' EXIT
until rostopic list >/dev/null 2>&1; do :; done  # the master answers
"$build/nodes/ros/jl2p_node" _robot:=upper_body_11dof _hardware:="$src/config/hardware/sim.yaml" \
  _model:="$model" >/dev/null 2>&1 &
node=$!
rss() { awk '/VmRSS/ {printf "%.1f MB", $2 / 1024}' "/proc/$node/status"; }
rostopic echo -n 1 /status | grep -q ready
echo "jl2p_node RSS after start-up (model $(basename "$model") loaded): $(rss)"
rostopic pub -1 /command std_msgs/String "data: 'a person walks forward, then waves with the right hand'" >/dev/null
status=$(timeout 60 rostopic echo /status | grep -m1 -E 'completed|error' || true)
echo "after one command: $(rss)   ($status)"
