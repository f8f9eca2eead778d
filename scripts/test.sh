#!/usr/bin/env bash
# Installs what is missing, checks the formatting of the C++ tree (scripts/check-format.sh),
# builds jl2p twice (release, and with AddressSanitizer + UndefinedBehaviorSanitizer), runs
# every test in both builds, and checks the release build: its instruction sets
# (scripts/check-isa.sh), installed and packaged, also on older CPUs under qemu
# (scripts/check-install.sh), and its main commands under valgrind (scripts/check-valgrind.sh).
# The README's test command; CI runs exactly this.
#   scripts/test.sh            both builds
#   scripts/test.sh --quick    the release build only
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
[[ "${1:-}" == "--quick" ]] && quick=1

bash scripts/install-deps.sh
jobs=$(nproc)

echo "== formatting (.clang-format) =="
bash scripts/check-format.sh

run_suite() {  # build_dir, extra cmake args...
  local dir=$1
  shift
  cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" --parallel "$jobs"
  (cd "$dir" && ctest --output-on-failure --timeout 600 --parallel "$jobs")
}

echo "== release build and tests =="
run_suite build -DCMAKE_BUILD_TYPE=Release

echo "== one binary for every x86-64 CPU: x86-64-v2 outside the kernels (scripts/check-isa.sh) =="
if [[ $(uname -m) == x86_64 ]]; then
  programs=(build/nodes/jl2p)
  [[ -x build/nodes/ros/jl2p_node ]] && programs+=(build/nodes/ros/jl2p_node)
  bash scripts/check-isa.sh "${programs[@]}"
fi

echo "== installed and packaged (cmake --install, cpack -G DEB; qemu on older CPUs) =="
bash scripts/check-install.sh build

echo "== memory checks of the main commands (valgrind) =="
bash scripts/check-valgrind.sh build

if ((quick == 0)); then
  echo "== sanitizer build (address + undefined) and tests =="
  # -O1 with line tables only: the usual sanitizer setting, quicker to compile than -O2 -g.
  # Assertions stay on. Benchmarks are not run by the tests, so this build skips them.
  # It is built without MPI (OpenMPI's own allocations would fail the leak check at exit), so it
  # tests that such a build refuses a job of several ranks; the release build tests MPI itself.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
    run_suite build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DJL2P_SANITIZE=ON -DJL2P_BUILD_BENCHMARKS=OFF -DJL2P_WITH_MPI=OFF
  # A debug build inlines less: no AVX code may leak out of the kernel sets there either.
  [[ $(uname -m) != x86_64 ]] || bash scripts/check-isa.sh build-sanitize/nodes/jl2p
fi
