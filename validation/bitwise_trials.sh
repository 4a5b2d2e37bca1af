#!/bin/bash
# Runs a fixed set of 24 short trials (2D and 3D simple shear, riverbed) with a given yieldscale
# binary and writes their JSON results, one per line, without the fields that name the build or
# time it (version, wall_s). Two builds that give identical files are bitwise the same on these
# trials: the check behind every "results unchanged" claim (docs/performance.md).
#   validation/bitwise_trials.sh BINARY OUT.jsonl [extra trial flags ...]
#   diff <(validation/bitwise_trials.sh old/yieldscale a.jsonl && cat a.jsonl) ...
set -euo pipefail
bin=$1; out=$2; shift 2
py=/usr/bin/python3
: > "$out"
run() {
  "$bin" trial "$@" 2>/dev/null | $py -c '
import json, sys
j = json.load(sys.stdin)
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in ("version", "wall_s")}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
print(json.dumps(strip(j), sort_keys=True))' >> "$out"
}
for s in 0.06 0.1 0.14 0.2; do for t in 0 1 2; do run --dim 2 --L 8 --sigma $s --trial $t --gamma_max 3 "$@"; done; done
for s in 0.08 0.14; do for t in 0 1 2; do run --dim 3 --L 4 --sigma $s --trial $t --gamma_max 3 "$@"; done; done
for s in 0.2 0.3; do for t in 0 1 2; do run --geometry riverbed --L 10 --sigma $s --trial $t --gamma_max 20 "$@"; done; done
echo "bitwise_trials: $(wc -l < "$out") trials written to $out" >&2
