#!/bin/bash
# The fast tests under AddressSanitizer + UndefinedBehaviorSanitizer: the `debug` preset of
# CMakePresets.json (build-debug/, -fsanitize=address,undefined) at -O1 (ASan's advice: at -O0 a
# trial runs ~50x slower than the release build, the engine tests alone take over an hour on
# 2 cores), run by scripts/test.sh when CI=true or YS_SANITIZE=1. Any report fails the test
# (halt_on_error; UBSan halts too). The whole run is capped at YS_SANITIZE_MAX_S (1500 s).
# Runs the labels engine, measure, analysis, cli and build. Left out, and why:
#   - the Python module and python.example (YS_BUILD_PYTHON=OFF): an ASan-instrumented extension
#     cannot load into the uninstrumented /usr/bin/python3 (the ASan runtime must come first);
#     report is Python only (nothing of ours runs under the sanitizers there);
#   - benchmarks and validation tools (YS_BUILD_BENCH=OFF) and labels slow|validation: not fast;
#   - label mpi: Open MPI's own allocations are reported as leaks, and mpirun's children do not
#     run under our ASAN_OPTIONS;
#   - labels campaign and perf: they run hundreds of trials (or large systems) and would take
#     most of CI's time under ASan; what they add over the engine tests is the store, the thread
#     runner and thread counts, not new engine code paths;
#   - label lammps: an external binary; the release run checks its numbers.
# YS_SANITIZE_TESTS=REGEX runs only the tests it matches.
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$(date +%s)
cmake --preset debug -G Ninja -DYS_BUILD_PYTHON=OFF -DYS_BUILD_BENCH=OFF \
  "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" > /dev/null
cmake --build --preset debug
t1=$(date +%s)
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
timeout "${YS_SANITIZE_MAX_S:-1500}" \
  ctest --test-dir build-debug --output-on-failure -j "${YS_JOBS:-2}" \
  -L 'engine|measure|analysis|cli|build' -LE 'slow|validation|mpi|lammps' \
  ${YS_SANITIZE_TESTS:+-R "$YS_SANITIZE_TESTS"}
t2=$(date +%s)
echo "test_sanitizers: build $((t1 - t0)) s, tests $((t2 - t1)) s"
