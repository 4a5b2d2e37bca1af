#!/bin/bash
# The test command: set up, build, run every test except the long validations and benchmarks
# (CTest label validation; run those with `ctest --preset all` or `ctest -L validation`).
# In CI (CI=true) or with YS_SANITIZE=1 also the fast tests under ASan + UBSan
# (scripts/test_sanitizers.sh) and the clang-format check (scripts/check_format.sh; also run by
# YS_CHECK_FORMAT=1).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --preset release
bash scripts/check_format.sh
if [ "${CI:-}" = true ] || [ "${YS_SANITIZE:-0}" = 1 ]; then
  bash scripts/test_sanitizers.sh
fi
