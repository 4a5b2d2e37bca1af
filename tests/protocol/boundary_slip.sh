#!/bin/bash
# Validation (label validation, about 2 min): the default boundaries do not slip, the touching
# lattices of the protocol's first version do (docs/boundaries.md). 2D L = 12, Sigma = 0.2 (in
# flow, I about 2e-4), 6 trials, gamma_max 2: the plate slip, from the two top bands'
# extrapolation, is below 0.05 with the default and above 0.10 with spacing 1; the wall slip is
# below 0.05; the default profile lies within 0.15 of the straight no-slip line (measured 0.12:
# the curvature of flow with drag on absolute velocities, which vanishes as I -> 0; the touching
# plate's profile is 0.59 off).
set -euo pipefail
prof=$1
py=/usr/bin/python3
new=$($prof 2 12 0.2 6 1 2 8)
old=$($prof 2 12 0.2 6 1 2 8 plate_spacing=1 wall_spacing=1)
echo "default: $new"
echo "touching: $old"
$py - "$new" "$old" <<'PY'
import json, sys
new, old = (json.loads(a) for a in sys.argv[1:3])
bad = []
if not new["plate_slip"] < 0.05: bad.append(f"default plate slip {new['plate_slip']:.3f} >= 0.05")
if not abs(new["wall_slip"]) < 0.05: bad.append(f"default wall slip {new['wall_slip']:.3f}")
if not new["deviation"] < 0.15: bad.append(f"default profile deviation {new['deviation']:.3f} >= 0.15")
if not old["plate_slip"] > 0.10: bad.append(f"touching plate slip {old['plate_slip']:.3f} <= 0.10: the check does not discriminate")
if bad:
    print("FAIL: " + "; ".join(bad)); sys.exit(1)
print(f"ok: plate slip {new['plate_slip']:+.3f} (touching {old['plate_slip']:+.3f}), wall slip {new['wall_slip']:+.3f}, deviation {new['deviation']:.3f}")
PY
