#!/bin/bash
# For censored riverbed trials: final-state x velocity of the bottom layer vs the whole bed.
# Reruns the censored trials of validation/campaigns/riverbed_checks/low.toml (seed 7) with
# snapshots and prints, at censoring, the mean x velocity of the bottom layer (y < 1.35) against
# the whole bed and its top: about equal means the bed slides as a block over the wall.
#   bash validation/riverbed_slip.sh        (from the repository root, after the build)
for spec in "20 0.15 10" "20 0.15 13" "20 0.2 6" "20 0.2 14" "40 0.2 7" "40 0.2 13" "40 0.2 28" "10 0.2 27"; do
  set -- $spec
  d=${OUT:-/tmp/riverbed_slip}/snap_$1_$2_$3; rm -rf $d; mkdir -p $d
  "${YS:-build/yieldscale}" trial --geometry riverbed --bottom_wall rough --L $1 --sigma $2 --trial $3 --seed 7 --gamma_max 100 --snapshot-dir $d --quiet --output /dev/null
  f=$(ls $d/*_final.extxyz)
  /usr/bin/python3 - "$f" "$spec" <<'PY'
import sys
lines=open(sys.argv[1]).read().split("\n")
n=int(lines[0]); rows=[l.split() for l in lines[2:2+n]]
g=[r for r in rows if r[-1]=="0"]  # kind 0 = grain
ys_=[float(r[3]) for r in g]; vx=[float(r[5]) for r in g]
bot=[v for y,v in zip(ys_,vx) if y<1.35]; top=[v for y,v in zip(ys_,vx) if y>max(ys_)-1.5]
print(sys.argv[2], "grains",len(g),"bottom layer",len(bot),"mean vx bottom %.4f  all %.4f  top %.4f"%(sum(bot)/len(bot), sum(vx)/len(vx), sum(top)/len(top)))
PY
done
