#!/bin/bash
# Rebuilds the committed analyses and reports of results/ from the committed dumps with the
# current build (issue #32: after a change of the analysis procedure, docs/analysis-plan.md).
#   results/regenerate.sh [NAME ...]     (default: every study below)
# A study is its folder and the stores analysed together; each store is imported from its dumps
# when its database is missing. Writes NAME/analysis.json, NAME/report/index.html (self-contained)
# and the report's PNG figures that the folder already commits, plus the Sigma_c profile.
set -euo pipefail
cd "$(dirname "$0")/.."
ys=${YS:-build/yieldscale}
declare -A STUDY=(
  [repro-2d]="repro-2d"
  [repro-2d-L28]="repro-2d repro-2d-L28"
  [repro-3d]="repro-3d"
  [repro-3d-L10]="repro-3d repro-3d-L10"
  [repro-3d-L12]="repro-3d repro-3d-L10 repro-3d-L12"
  [repro-2d-dt01]="repro-2d-dt01"
  [repro-2d-dt01-L28]="repro-2d-dt01 repro-2d-L28"
  [repro-3d-dt01]="repro-3d-dt01"
  [repro-3d-dt01-L12]="repro-3d-dt01 repro-3d-L10 repro-3d-L12"
  [periodic-2d]="periodic-2d"
  [periodic-3d]="periodic-3d periodic-3d-L8"
  [repro-3d-dt01-hi]="repro-3d-dt01 repro-3d-dt01-hi"
  [periodic-3d-hi]="periodic-3d periodic-3d-L8 periodic-3d-hi"
)
# The studies whose stores mix dt_frac 0.05 and 0.1 (the first reproduction; issue #34 reran
# their small sizes at 0.1 in the *-dt01 studies, which are one protocol each).
declare -A MIXED=([repro-2d-L28]=1 [repro-3d-L10]=1 [repro-3d-L12]=1)
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(repro-2d repro-2d-L28 repro-3d repro-3d-L10 repro-3d-L12 repro-2d-dt01
  repro-2d-dt01-L28 repro-3d-dt01 repro-3d-dt01-L12 periodic-2d periodic-3d)
for name in "${names[@]}"; do
  dbs=()
  for s in ${STUDY[$name]}; do
    db=results/$s/$s.db
    [ -f "$db" ] || $ys campaign import "$db" results/$s/*.jsonl.gz
    dbs+=("$db")
  done
  tmp=$(mktemp -d)
  # Stores that differ in dt_frac are analysed as one study only when asked, and recorded
  # (mixed_keys).
  mixed=(); [ -n "${MIXED[$name]:-}" ] && mixed=(--allow-mixed dt_frac)
  $ys report "${dbs[@]}" -o "$tmp/report" "${mixed[@]}" 2>"$tmp/stderr" || { cat "$tmp/stderr"; exit 1; }
  grep "headline" "$tmp/stderr" | sed "s|^|$name: |"
  cp "$tmp/report/analysis/analysis.json" "results/$name/analysis.json"
  mkdir -p "results/$name/report"
  cp "$tmp/report/index.html" "results/$name/report/index.html"
  for png in results/$name/report/*.png; do
    [ -f "$png" ] && cp "$tmp/report/figures/$(basename "$png")" "$png"
  done
  for png in "$tmp"/report/figures/sigma_c_profile_*.png; do
    [ -f "$png" ] && cp "$png" "results/$name/report/"
  done
  rm -rf "$tmp"
done
