#!/usr/bin/env bash
# Installs what is missing, builds jl2p and runs the main job. The README's first command.
# Until the shipped model lands this shows what the `jl2p` program offers.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel "$(nproc)" --target jl2p
./build/nodes/jl2p --help
