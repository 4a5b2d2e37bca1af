#!/bin/bash
# The boundary study behind the default plate and wall spacings (docs/boundaries.md): velocity
# profiles by height and the wall's and plate's slip for several boundary designs, 2D and 3D,
# below and above Sigma_c. One JSON line per (design, Sigma) appended to OUT.
#   validation/boundary_study.sh [OUT] [TRIALS_2D] [TRIALS_3D]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-validation/results/boundary_study.jsonl}
n2=${2:-8}; n3=${3:-6}
prof=build/validation/shear_profile
[ -x $prof ] || { echo "build first: cmake --build --preset release" >&2; exit 2; }
designs2=("plate_spacing=1 wall_spacing=1" "plate_spacing=1.5 wall_spacing=1.5"
          "plate_spacing=1.8 wall_spacing=1.8" "plate_spacing=1.8 wall_spacing=1 bottom_wall=no_slip")
# 3D, L = 6: a square lattice allows spacings 6/n, n = 6 (1.0) or 5 (1.2); n = 4 (1.5) leaves
# holes a small grain passes through.
designs3=("plate_spacing=1 wall_spacing=1" "plate_spacing=1.2 wall_spacing=1.2"
          "plate_spacing=1.2 wall_spacing=1 bottom_wall=no_slip")
for s in ${SIGMAS:-0.1 0.2 0.3}; do
  for d in "${designs2[@]}"; do $prof 2 12 $s $n2 1 2 8 $d >> "$out"; done
  for d in "${designs3[@]}"; do $prof 3 6 $s $n3 1 2 6 $d >> "$out"; done
done
