#!/bin/bash
# The fast tests under AddressSanitizer + UndefinedBehaviorSanitizer: the `debug` preset of
# CMakePresets.json (build-debug/, -fsanitize=address,undefined) at -O1 (ASan's advice: at -O0 a
# trial runs ~50x slower than the release build), run by scripts/test.sh when CI=true or
# YS_SANITIZE=1. Any report fails the test (halt_on_error; UBSan halts too). The whole run is
# capped at YS_SANITIZE_MAX_S (1500 s).
# What runs: the engine, measure and analysis tests (test_engine, test_measure, test_analysis:
# every room from core to analysis), less the few that take over a minute under ASan (label
# slow, given where the tests are registered: cmake/ys_discover_tests.cmake; measured 2026-12-16:
# 60-350 s each, 1040 of the 1800 test-seconds); each has a 2D or shorter sibling here that goes
# through the same code, and the release run keeps them all. Only those three
# executables are built (the campaign room and the command line are not: their tests drive the
# yieldscale program, which adds a third of the build); -g1 gives the line tables the reports
# need. Left out, and why:
#   - the command line, campaign and io round-trip tests (labels cli, campaign, program):
#     they run the yieldscale program, the store and the thread runner, i.e. our code above the
#     engine that the release run tests; under ASan they would double the build;
#   - the Python module and python.example: an ASan-instrumented extension cannot load into the
#     uninstrumented /usr/bin/python3 (the ASan runtime must come first); report is Python only;
#   - benchmarks and validation tools (label validation) and label slow: not fast;
#   - label mpi: Open MPI's own allocations are reported as leaks;
#   - label lammps: an external binary; the release run checks its numbers.
# Tests of executables not built are registered as *_NOT_BUILT without labels, so the label
# filter leaves them out. YS_SANITIZE_TESTS=REGEX runs only the tests it matches.
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$(date +%s)
cmake --preset debug -G Ninja -DYS_BUILD_PYTHON=OFF -DYS_BUILD_BENCH=OFF -DYS_WITH_MPI=OFF \
  "-DCMAKE_CXX_FLAGS_DEBUG=-g1 -O1" > /dev/null
cmake --build --preset debug --target test_engine test_measure test_analysis
t1=$(date +%s)
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
timeout "${YS_SANITIZE_MAX_S:-1500}" \
  ctest --test-dir build-debug --output-on-failure -j "${YS_JOBS:-2}" \
  -L 'engine|measure|analysis' -LE 'slow|validation|mpi|lammps|program' \
  ${YS_SANITIZE_TESTS:+-R "$YS_SANITIZE_TESTS"}
t2=$(date +%s)
echo "test_sanitizers: build $((t1 - t0)) s, tests $((t2 - t1)) s"
