#!/bin/bash
# The main job: set up, build, run the embedded default 2D campaign, analyse it and write the
# report (yieldscale-demo/report/index.html). Rerunning resumes the campaign where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/yieldscale demo -o "${1:-yieldscale-demo}"
