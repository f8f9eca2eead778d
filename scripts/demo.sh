#!/usr/bin/env bash
# Installs what is missing, builds jl2p and runs the main job: a sentence to a simulated robot
# with the shipped model. The README's first command.
#   bash scripts/demo.sh ["a sentence"] [ROBOT]
# Installs only what the build needs (install-deps.sh --runtime). Writes
# build/demo/trajectory.csv (the joint trajectory a controller can run: positions, velocities
# and accelerations; rad) and
# build/demo/view.html (the generated human motion and the robot, animated; open it in a
# browser). These are the demo's own files: each run replaces them.
set -euo pipefail
cd "$(dirname "$0")/.."

sentence=${1:-"a person waves with the right hand"}
robot=${2:-upper_body_11dof}

bash scripts/install-deps.sh --runtime
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel "$(nproc)" --target jl2p
mkdir -p build/demo
./build/nodes/jl2p run "$sentence" --robot "$robot" \
  --csv build/demo/trajectory.csv --render build/demo/view.html --force
echo "open build/demo/view.html in a browser to watch it; build/demo/trajectory.csv is the trajectory"
