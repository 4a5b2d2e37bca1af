#!/bin/bash
# Are two builds bitwise the same on the 24 fixed trials of bitwise_trials.sh? Each argument is a
# yieldscale binary (its trials are run) or a .jsonl that bitwise_trials.sh wrote. Exit 0 when
# the files are byte-identical, or differ only by the riverbed strain's name (gamma_ms in builds
# before issue #16, delta_ms since) and by parameters one build lacks (contact_law, sigma_step,
# fluid_origin, grain_drag, added at their defaults): those are undone before comparing, and said. Exit 1
# (with the first differing trial) otherwise.
#   validation/bitwise_check.sh /work/bin/ys-before build/yieldscale
#   validation/bitwise_check.sh before.jsonl after.jsonl
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
files=()
for i in 1 2; do
  a=${!i}
  if [[ "$a" == *.jsonl ]]; then files+=("$a"); else
    "$here/bitwise_trials.sh" "$a" "$tmp/$i.jsonl"
    files+=("$tmp/$i.jsonl")
  fi
done
if cmp -s "${files[0]}" "${files[1]}"; then
  echo "bitwise_check: identical ($(wc -l < "${files[0]}") trials)"
  exit 0
fi
/usr/bin/python3 - "${files[0]}" "${files[1]}" <<'PY'
import json, sys
a, b = (open(f).read().splitlines() for f in sys.argv[1:3])
# Keys that one build has and the other lacks (a parameter added later, at its default: the
# trial JSON lists every key) are dropped from params, and named.
NEW_KEY_DEFAULTS = {"contact_law": "linear", "sigma_step": 0.0, "fluid_origin": 0.0,
                    "grain_drag": "lab"}
dropped = set()
def norm(line, other):
    j = json.loads(line)
    o = json.loads(other)
    if j.get("params", {}).get("geometry") == "riverbed" and "delta_ms" in j:
        j["gamma_ms"] = j.pop("delta_ms")
    for k in list(j.get("params", {})):
        if k not in o.get("params", {}) and k in NEW_KEY_DEFAULTS and j["params"][k] == NEW_KEY_DEFAULTS[k]:
            del j["params"][k]
            dropped.add(k)
    return json.dumps(j, sort_keys=True)
if len(a) != len(b):
    sys.exit(f"bitwise_check: {len(a)} trials against {len(b)}")
renamed = 0
for n, (x, y) in enumerate(zip(a, b), 1):
    if norm(x, y) != norm(y, x):
        sys.exit(f"bitwise_check: trial {n} differs:\n  {x[:300]}\n  {y[:300]}")
    renamed += ('"delta_ms"' in x) != ('"delta_ms"' in y)
print(f"bitwise_check: identical but for the riverbed's gamma_ms -> delta_ms rename ({renamed} of "
      f"{len(a)} trials renamed) and the parameters one build lacks, at their defaults "
      f"({', '.join(sorted(dropped)) or 'none'}); every number the same")
PY
