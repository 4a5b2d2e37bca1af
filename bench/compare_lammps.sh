#!/bin/bash
# Side-by-side throughput of the shear stage: yieldscale and LAMMPS (Debian package lammps, the
# inputs in bench/lammps: same law, plate, drag, dt = t_c/20 and skin) on the same MS packing,
# Sigma = 0.1, one core each, in one invocation. Prints grain-steps per second for both and the
# ratio.
#   bench/compare_lammps.sh [build_dir] [cases]     cases: "dim:L:steps ..." (default below)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
CASES=${2:-"2:20:200000 2:40:50000 3:10:50000 3:16:20000"}
peer=${PEER_DIR:-$here/lammps}
command -v lmp >/dev/null || { echo "lmp not found: apt-get install lammps"; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$peer"/in.shear "$peer"/*.inc "$peer"/gen_table.sh "$work"/
(cd "$work" && sh gen_table.sh spring.table >/dev/null)
echo "| d | L | N | steps | yieldscale grain-steps/s | LAMMPS grain-steps/s | ratio |"
echo "|---|---|---|---|---|---|---|"
for c in $CASES; do
  IFS=: read dim L steps <<< "$c"
  data=$work/data.${dim}d_L${L}_table
  ys_line=$(taskset -c 0 "$build"/bench/shear_throughput "$dim" "$L" "$steps" "$data" 0.1 0.1 1e-4 | grep YS_SHEAR)
  ys_rate=$(sed 's/.*grain_steps_per_s=\([^ ]*\).*/\1/' <<< "$ys_line")
  (cd "$work" && taskset -c 0 lmp -in in.shear -var dim "$dim" -var L "$L" -var model table \
      -var nsteps "$steps" -var skin 0.1 -log log.$dim.$L -screen none)
  lt=$(awk '/^Loop time of/{print $4}' "$work"/log.$dim.$L | tail -1)
  N=$(( L ** dim ))
  lmp_rate=$(awk -v n=$N -v s=$steps -v t=$lt 'BEGIN{printf "%.4g", n*s/t}')
  ratio=$(awk -v a=$ys_rate -v b=$lmp_rate 'BEGIN{printf "%.2f", a/b}')
  echo "| $dim | $L | $N | $steps | $ys_rate | $lmp_rate | $ratio |"
  echo "    ($ys_line)" >&2
done
