#!/bin/bash
# The test command: set up, build, run every test except the long validations and benchmarks
# (CTest labels slow|validation; run those with `ctest --preset all` or `ctest -L validation`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --preset release
