#!/bin/bash
# Snapshots and trajectories of real trials (2D and 3D) read by the real readers: check_extxyz.py
# ovito|ase. Also checks that --snapshot-every writes one multi-frame file with its frames in step
# order. usage: extxyz_readers.sh path/to/yieldscale ovito|ase   (exit 77: skipped)
set -euo pipefail
ys=$1 mode=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$ys" trial --dim 2 --L 6 --sigma 0.3 --gamma_max 0.05 --quiet --snapshot-dir "$tmp/2d" \
  --snapshot-every 200 --output "$tmp/2d.json" --thermo "$tmp/2d_thermo.csv" --thermo-every 150
"$ys" trial --dim 3 --L 4 --sigma 0.3 --gamma_max 0.02 --quiet --snapshot-dir "$tmp/3d" \
  --snapshot-every 200 --output "$tmp/3d.json"
for d in 2d 3d; do
  traj=$(ls "$tmp/$d"/*_trajectory.extxyz)
  [ "$(ls "$tmp/$d" | grep -c step || true)" -eq 0 ] || { echo "FAIL: per-step files in $d"; exit 1; }
  # Frames in step order (their step= is 200, 400, ...; the plate only moves forward under
  # Sigma = 0.3), one every 200 of the shear stage's steps.
  steps=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['shear']['steps'])" "$tmp/$d.json")
  n=$(grep -c 'Properties=' "$traj")
  [ "$n" -eq $(( steps / 200 )) ] || { echo "FAIL: $d: $n frames for $steps steps"; exit 1; }
  /usr/bin/python3 - "$traj" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
xs = [float(m) for m in re.findall(r' plate_x=(\S+)', text)]
assert xs == sorted(xs) and xs[0] < xs[-1], xs
steps = [int(m) for m in re.findall(r' step=(\S+)', text)]
assert steps == list(range(200, 200 * len(steps) + 1, 200)), steps
PY
done
# The thermo time series: its columns, a row at step 0, every 150 steps and at the last step,
# numbers in shortest round-trip form; fig_thermo.py draws it.
/usr/bin/python3 - "$tmp/2d_thermo.csv" "$tmp/2d.json" <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
steps = json.load(open(sys.argv[2]))["shear"]["steps"]
assert list(rows[0]) == ["step", "time", "strain", "plate_x", "plate_y", "plate_vx", "plate_vy",
                         "grain_fmax", "kinetic_energy", "contacts"], list(rows[0])
want = list(range(0, steps + 1, 150)) + ([steps] if steps % 150 else [])
assert [int(r["step"]) for r in rows] == want, ([r["step"] for r in rows], steps)
assert float(rows[-1]["strain"]) >= 0.05 and int(rows[-1]["contacts"]) > 0
for r in rows:
    for k, v in r.items():
        assert v == repr(float(v)) or v.lstrip("-").isdigit(), (k, v)  # shortest round trip
PY
/usr/bin/python3 "$here/../../plots/fig_thermo.py" "$tmp/2d_thermo.csv" -o "$tmp/thermo.png" >/dev/null
[ -s "$tmp/thermo.png" ] || { echo "FAIL: fig_thermo.py drew nothing"; exit 1; }
set +e
/usr/bin/python3 "$here/check_extxyz.py" "$mode" "$tmp"/2d/*.extxyz "$tmp"/3d/*.extxyz
