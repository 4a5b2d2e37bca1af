#!/bin/bash
# Trajectories that line up (issue 36): every frame of a trial's extxyz trajectory carries the
# step, time, strain and plate state of the --thermo row of the same step, as the same text;
# --from-snapshot refuses a file that is not an MS packing (a trajectory frame, the final state of
# a censored trial) with exit 2 unless --allow-non-ms, and starts from an _initial.extxyz.
# usage: trajectory_fields.sh path/to/yieldscale
set -u
ys=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0 n=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
ok() { echo "ok: $*"; }
for d in 2 3; do
  L=$([ $d = 2 ] && echo 6 || echo 4)
  "$ys" trial --dim $d --L $L --sigma 0.3 --gamma_max 0.05 --quiet --snapshot-dir "$tmp/$d" \
    --snapshot-every 200 --thermo "$tmp/$d.csv" --thermo-every 100 --output "$tmp/$d.json" \
    || fail "trial dim $d"
  n=$((n+1))
  if /usr/bin/python3 - "$tmp/$d"/*_trajectory.extxyz "$tmp/$d.csv" "$tmp/$d"/*_final.extxyz "$tmp/$d.json" <<'PY'
import csv, json, shlex, sys
traj, thermo, final, result = sys.argv[1:5]
rows = {r["step"]: r for r in csv.DictReader(open(thermo))}
def comments(path):
    lines = open(path).read().splitlines()
    i = 0
    while i < len(lines):
        n = int(lines[i])
        yield dict(t.split("=", 1) for t in shlex.split(lines[i + 1]))
        i += n + 2
frames = list(comments(traj))
assert len(frames) >= 3, len(frames)
for kv in frames:
    r = rows[kv["step"]]  # every frame's step has a thermo row (200 is a multiple of 100)
    for key in ("time", "strain", "plate_x", "plate_y", "plate_vx", "plate_vy"):
        assert kv[key] == r[key], (kv["step"], key, kv[key], r[key])
    assert kv["outcome"] == "running"
# The final state: the stage's last step, its strain the result's.
kv = next(comments(final))
res = json.load(open(result))
assert int(kv["step"]) == res["shear"]["steps"], (kv["step"], res["shear"]["steps"])
assert float(kv["strain"]) == res["gamma_ms"] and kv["outcome"] == res["status"], kv
print(f"{len(frames)} frames match their thermo rows; final step {kv['step']}")
PY
  then ok "dim $d: frames and thermo agree"; else fail "dim $d: frames and thermo disagree"; fi
done
# --from-snapshot of a trajectory (outcome=running) and of a censored final state: refused.
for f in "$tmp"/2/*_trajectory.extxyz "$tmp"/2/*_final.extxyz; do
  n=$((n+1))
  err=$("$ys" trial --from-snapshot "$f" --sigma 0.1 --quiet 2>&1 >"$tmp/out.json"); rc=$?
  if [ $rc -eq 2 ] && [[ "$err" == *"not a mechanically stable packing (outcome="* ]] &&
     [[ "$err" == *"--allow-non-ms"* ]] && [ ! -s "$tmp/out.json" ]; then
    ok "refused $(basename "$f"): $err"
  else
    fail "--from-snapshot $(basename "$f"): rc=$rc, $err"
  fi
done
# ... and sheared when asked: the trial runs from that state (steps > 0), its preparation says so.
n=$((n+1))
"$ys" trial --from-snapshot "$tmp"/2/*_trajectory.extxyz --allow-non-ms --sigma 0.1 --quiet \
  --output "$tmp/allow.json"; rc=$?
if [ $rc -eq 0 ] && /usr/bin/python3 -c '
import json, sys
j = json.load(open(sys.argv[1]))
assert j["shear"]["steps"] > 0, j["shear"]
assert "--allow-non-ms" in j["prepare"]["reason"], j["prepare"]
' "$tmp/allow.json"; then ok "--allow-non-ms shears a trajectory frame"
else fail "--allow-non-ms: rc=$rc"; fi
# The initial packing (MS) is taken as before.
n=$((n+1))
"$ys" trial --from-snapshot "$tmp"/2/*_initial.extxyz --sigma 0.1 --quiet --output "$tmp/init.json"
rc=$?
if [ $rc -eq 0 ] && grep -q '"status": "ms"' "$tmp/init.json"; then ok "an _initial.extxyz starts a trial"
else fail "--from-snapshot _initial: rc=$rc"; fi
n=$((n+1))
err=$("$ys" trial --allow-non-ms --quiet 2>&1 >/dev/null); rc=$?
[ $rc -eq 2 ] && [[ "$err" == *"'--allow-non-ms' needs '--from-snapshot FILE'"* ]] &&
  ok "--allow-non-ms alone: $err" || fail "--allow-non-ms alone: rc=$rc $err"
# A wall-free packing's snapshot (a tilted periodic cell) starts a trial of its own geometry,
# bitwise the trial that wrote it; another geometry is refused.
n=$((n+1))
mkdir -p "$tmp/p"
"$ys" trial --geometry periodic_shear --dim 2 --L 8 --sigma 0.1 --snapshot-dir "$tmp/p" --quiet \
  --output "$tmp/p1.json" &&
  "$ys" trial --from-snapshot "$tmp"/p/*_initial.extxyz --sigma 0.1 --quiet --output "$tmp/p2.json"
rc=$?
if [ $rc -eq 0 ] && /usr/bin/python3 -c '
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert b["params"]["geometry"] == "periodic_shear", b["params"]["geometry"]
assert a["gamma_ms"] == b["gamma_ms"], (a["gamma_ms"], b["gamma_ms"])
' "$tmp/p1.json" "$tmp/p2.json"; then ok "a periodic_shear snapshot restarts its trial bitwise"
else fail "periodic_shear --from-snapshot: rc=$rc"; fi
n=$((n+1))
err=$("$ys" trial --from-snapshot "$tmp"/p/*_initial.extxyz --geometry shear --quiet 2>&1 >/dev/null)
rc=$?
[ $rc -eq 2 ] && [[ "$err" == *"cannot be sheared as geometry 'shear'"* ]] &&
  ok "another geometry refused: $err" || fail "geometry mismatch: rc=$rc $err"
echo "$(( n - fails )) passed, $fails failed"
[ $fails -eq 0 ]
