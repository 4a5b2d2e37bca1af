#!/bin/bash
# examples/lammps/in.continue against the engine (label lammps; exit 77 without lmp): the MS
# packing a trial writes (<stem>_initial.data) continued in LAMMPS under the trial's Sigma follows
# the engine's shear stage: the strain and plate height of LAMMPS's thermo rows against the
# trial's --thermo rows of the same steps (only the drag's integration differs: explicit in
# LAMMPS, implicit in the engine's second half kick), 2D and 3D; its MS test stops at once at
# Sigma = 0 on that packing, and does not stop under a load above yield.
# usage: lammps_continue.sh path/to/yieldscale path/to/examples/lammps/in.continue
set -u
ys=$(realpath "$1") input=$(realpath "$2")
command -v lmp >/dev/null 2>&1 || { echo "lmp (LAMMPS) is not on PATH: skipped"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0 n=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
ok() { echo "ok: $*"; }
cd "$tmp" || exit 1
for d in 2 3; do
  L=$([ $d = 2 ] && echo 8 || echo 4)
  "$ys" trial --dim $d --L $L --sigma 0.3 --gamma_max 0.05 --quiet --snapshot-dir s$d \
    --thermo th$d.csv --thermo-every 100 --output r$d.json || { fail "trial dim $d"; continue; }
  data=$(ls s$d/*_initial.data)
  n=$((n+1))
  lmp -echo none -screen none -log shear$d.log -in "$input" -var data "$data" -var dim $d \
    -var L $L -var Sigma 0.3 -var nsteps 2000 >/dev/null 2>&1 || { fail "lmp dim $d: $(tail -3 shear$d.log)"; continue; }
  if /usr/bin/python3 - shear$d.log th$d.csv <<'PY'
import csv, sys
log, thermo = sys.argv[1:3]
lines = open(log).read().splitlines()
i = next(k for k, l in enumerate(lines) if l.split()[:3] == ["Step", "Time", "v_gam"])
lmp = {}
for l in lines[i + 1:]:
    t = l.split()
    if not t or not t[0].isdigit():
        break
    lmp[int(t[0])] = [float(v) for v in t]
ours = {int(r["step"]): r for r in csv.DictReader(open(thermo))}
assert max(lmp) == 2000 and "CONTINUE_DONE not MS after 2000 steps" in "".join(lines), "stopped early"
g_end = float(ours[2000]["strain"])
assert g_end > 1e-3, g_end  # the plate moved: the comparison means something
worst_g = worst_h = 0.0
for step in range(100, 2001, 100):
    row, r = lmp[step], ours[step]
    assert abs(row[1] - float(r["time"])) < 1e-9 * max(1.0, row[1]), (step, row[1], r["time"])
    worst_g = max(worst_g, abs(row[2] - float(r["strain"])))
    worst_h = max(worst_h, abs(row[4] - float(r["plate_y"])))
print(f"largest |strain_lammps - strain_ours| {worst_g:.2e} ({worst_g / g_end:.1e} of the strain "
      f"reached), plate height {worst_h:.2e}")
assert worst_g < 1e-2 * g_end and worst_h < 1e-3, (worst_g, worst_h)
PY
  then ok "dim $d: LAMMPS follows the engine's shear stage"; else fail "dim $d: trajectories disagree"; fi
  n=$((n+1))
  lmp -echo none -screen none -log ms$d.log -in "$input" -var data "$data" -var dim $d -var L $L \
    >/dev/null 2>&1
  if grep -q "CONTINUE_DONE MS at step 1 " ms$d.log; then ok "dim $d: Sigma = 0 on the MS packing: MS at step 1"
  else fail "dim $d: the MS test at Sigma = 0: $(grep CONTINUE_DONE ms$d.log; tail -2 ms$d.log)"; fi
done
echo "$(( n - fails )) passed, $fails failed"
[ $fails -eq 0 ]
