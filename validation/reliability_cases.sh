#!/bin/bash
# The cases of issue 17, run against two builds: exit code, first line of stderr, and whether the
# data survived. usage: validation/reliability_cases.sh OLD_BINARY NEW_BINARY [OUT_DIR]
# (a few minutes: the hanging cases are cut by `timeout`).
set -u
old=$1; new=$2; out=${3:-$(mktemp -d)}
mkdir -p "$out"
T=10  # seconds before a case counts as a hang
row() { printf '| %s | %s | %s |\n' "$1" "$2" "$3"; }
run() {  # binary, args... -> "rc N: first stderr line"
  local b=$1; shift
  local err rc
  err=$(timeout $T "$b" "$@" 2>&1 >/dev/null); rc=$?
  [ $rc -eq 124 ] && err="(still running after ${T} s: killed)"
  printf 'rc %s: %s' "$rc" "$(printf '%s' "$err" | tr '\r' '\n' | grep -v '^\s*$' | head -1 | cut -c1-220)"
}
small_campaign() {  # dir name -> a finished small campaign dir/name.db
  printf 'dim = 2\nL = [3]\nsigma = [0.1, 0.3]\ntrials = 2\nseed = 7\nf_tol = 1e-4\ngamma_max = 1.0\n' > "$1/$2.toml"
  "$b" campaign run "$1/$2.toml" --jobs 1 --quiet 2>/dev/null
}
declare -A R
echo "| case | old | new |"
echo "|---|---|---|"
for v in old new; do
  b=${!v}; d=$out/$v; rm -rf "$d"; mkdir -p "$d"
  # 1. export onto its own database
  small_campaign "$d" x; before=$(sqlite3 "$d/x.db" "select count(*) from trials" 2>&1)
  r=$(run "$b" campaign export "$d/x.db" --format csv -o "$d/x.db")
  after=$(sqlite3 "$d/x.db" "select count(*) from trials" 2>&1 | head -1)
  R[c1_$v]="$r; rows $before -> $after, $(stat -c %s "$d/x.db") bytes"
  # 2. export of a missing database over an existing file
  echo precious > "$d/keep.txt"
  r=$(run "$b" campaign export "$d/missing.db" --format csv -o "$d/keep.txt")
  R[c2_$v]="$r; keep.txt: '$(cat "$d/keep.txt")'"
  # 3. a corrupted page, then campaign run extending the grid
  small_campaign "$d" c
  root=$(sqlite3 "$d/c.db" "select rootpage from sqlite_master where name='trials'")
  printf '\x7f%.0s' $(seq 64) | dd of="$d/c.db" bs=1 seek=$(( (root - 1) * 4096 )) conv=notrunc 2>/dev/null
  sum0=$(md5sum < "$d/c.db")
  printf 'dim = 2\nL = [3]\nsigma = [0.1, 0.3, 0.5]\ntrials = 3\nseed = 7\nf_tol = 1e-4\ngamma_max = 1.0\n' > "$d/c.toml"
  r=$(run "$b" campaign run "$d/c.toml" --jobs 1 --quiet)
  [ "$(md5sum < "$d/c.db")" = "$sum0" ] && same="file unchanged" || same="file modified"
  R[c3_$v]="$r; $same"
  # 4-5. hangs inside the old ranges
  R[c4_$v]="$(run "$b" trial --kappa 1e308 --quiet)"
  R[c5_$v]="$(run "$b" trial --dt_frac 1e-300 --quiet)"
  # 6. a 3D box of 8e6 grains
  R[c6_$v]="$(run "$b" trial --dim 3 --L 200 --quiet)"
  # 7. trials = 1e9: resident memory after 5 s
  printf 'dim = 2\nL = [3]\nsigma = [0.1]\ntrials = 1000000000\nseed = 7\n' > "$d/big.toml"
  /usr/bin/time -f '%M' -o "$d/rss" timeout 5 "$b" campaign run "$d/big.toml" --jobs 1 --quiet 2>/dev/null
  R[c7_$v]="max RSS after 5 s: $(( $(tail -1 "$d/rss") / 1024 )) MB"
  # 8. a 3D box beyond memory
  R[c8_$v]="$(run "$b" trial --dim 3 --L 4096 --quiet)"
  # 11. a directory as database
  mkdir -p "$d/dir.db"
  R[c11a_$v]="$(run "$b" campaign status "$d/dir.db")"
  R[c11b_$v]="$(run "$b" analyze "$d/dir.db")"
  printf 'dim = 2\nL = [3]\nsigma = [0.1]\ntrials = 1\ndb = "dir.db"\n' > "$d/dirdb.toml"
  R[c11c_$v]="$(run "$b" campaign run "$d/dirdb.toml")"
  # 12. a read-only store (as user nobody)
  small_campaign "$d" ro; chmod 755 "$d"; chmod 444 "$d/ro.db"; chmod 644 "$d/ro.toml"
  printf 'dim = 2\nL = [3]\nsigma = [0.1, 0.3, 0.5]\ntrials = 2\nseed = 7\nf_tol = 1e-4\ngamma_max = 1.0\n' > "$d/ro.toml"
  R[c12_$v]="$(run setpriv --reuid=65534 --regid=65534 --clear-groups "$b" campaign run "$d/ro.toml" --quiet)"
  # 12b. a read-only file in a writable directory (as user nobody)
  mkdir -p "$d/rw"; chmod 777 "$d/rw"; small_campaign "$d/rw" ro; chmod 444 "$d/rw/ro.db"; chmod 644 "$d/rw/ro.toml"
  printf 'dim = 2\nL = [3]\nsigma = [0.1, 0.3, 0.5]\ntrials = 2\nseed = 7\nf_tol = 1e-4\ngamma_max = 1.0\n' > "$d/rw/ro.toml"
  sum0=$(md5sum < "$d/rw/ro.db")
  r=$(run setpriv --reuid=65534 --regid=65534 --clear-groups "$b" campaign run "$d/rw/ro.toml" --quiet)
  [ "$(md5sum < "$d/rw/ro.db")" = "$sum0" ] && same="db unchanged" || same="db modified"
  R[c12b_$v]="$r; $same"
  # 13-14. numbers that do not fit
  R[c13_$v]="$(run "$b" campaign run "$d/big.toml" --jobs 99999999999)"
  R[c14_$v]="$(run "$b" trial --f_tol 1e-400)"
  # 15. --output into a missing directory (L 12: a trial of some seconds)
  s0=$(date +%s%N)
  r=$(T=60 run "$b" trial --L 12 --quiet --output "$d/nodir/r.json")
  R[c15_$v]="$r (after $(( ($(date +%s%N) - s0) / 1000000 )) ms)"
  # 16. analyze onto the database
  small_campaign "$d" a; sum0=$(md5sum < "$d/a.db")
  r=$(run "$b" analyze "$d/a.db" -o "$d/a.db")
  [ "$(md5sum < "$d/a.db")" = "$sum0" ] && same="db unchanged" || same="db modified"
  R[c16_$v]="$r; $same"
done
row "export X.db --format csv -o X.db" "${R[c1_old]}" "${R[c1_new]}"
row "export missing.db -o keep.txt" "${R[c2_old]}" "${R[c2_new]}"
row "campaign run on a db with a corrupted page (grid extended)" "${R[c3_old]}" "${R[c3_new]}"
row "trial --kappa 1e308" "${R[c4_old]}" "${R[c4_new]}"
row "trial --dt_frac 1e-300" "${R[c5_old]}" "${R[c5_new]}"
row "trial --dim 3 --L 200" "${R[c6_old]}" "${R[c6_new]}"
row "campaign trials = 1e9" "${R[c7_old]}" "${R[c7_new]}"
row "trial --dim 3 --L 4096" "${R[c8_old]}" "${R[c8_new]}"
row "campaign status DIR" "${R[c11a_old]}" "${R[c11a_new]}"
row "analyze DIR" "${R[c11b_old]}" "${R[c11b_new]}"
row "campaign run with db = DIR" "${R[c11c_old]}" "${R[c11c_new]}"
row "campaign run on a read-only store (as nobody)" "${R[c12_old]}" "${R[c12_new]}"
row "campaign run on a read-only file in a writable directory (as nobody)" "${R[c12b_old]}" "${R[c12b_new]}"
row "campaign run --jobs 99999999999" "${R[c13_old]}" "${R[c13_new]}"
row "trial --f_tol 1e-400" "${R[c14_old]}" "${R[c14_new]}"
row "trial --L 12 --output nodir/r.json" "${R[c15_old]}" "${R[c15_new]}"
row "analyze X.db -o X.db" "${R[c16_old]}" "${R[c16_new]}"
# Kill -9 in the middle of a one-trial campaign (L 24, ~15 s), then rerun (old: no checkpoints;
# new: checkpoint_every_s = 1), and two runners on one database.
kill_case() {  # binary, extra campaign key, dir
  local b=$1 extra=$2 d=$3 base s full pid rows rerun q eq
  mkdir -p "$d"; rm -f "$d"/*
  base='dim = 2\nL = [24]\nsigma = [0.3]\ntrials = 1\nseed = 7\nf_tol = 1e-4\ngamma_max = 1.0\n'
  printf "$base$extra" > "$d/ref.toml"; printf "$base$extra" > "$d/k.toml"
  s=$(date +%s%N); "$b" campaign run "$d/ref.toml" --jobs 1 --quiet 2>/dev/null; full=$(( ($(date +%s%N) - s) / 1000000 ))
  "$b" campaign run "$d/k.toml" --jobs 1 --quiet 2>/dev/null & pid=$!
  sleep 6; kill -9 $pid; wait $pid 2>/dev/null
  rows=$(sqlite3 "$d/k.db" "select count(*) from trials")
  ck="$(sqlite3 "$d/k.db" "select count(*) from packings") packing(s) stored, checkpoint $(sqlite3 "$d/k.db" "select stage || ' at step ' || steps from checkpoints" 2>/dev/null | tr '\n' ' ')"
  s=$(date +%s%N); "$b" campaign run "$d/k.toml" --jobs 1 --quiet 2>/dev/null; rerun=$(( ($(date +%s%N) - s) / 1000000 ))
  ck="$ck; the trial: prep $(sqlite3 "$d/k.db" "select prep_steps || ' + shear ' || shear_steps || ' steps' from trials")"
  q="select L,sigma,trial,status,gamma_ms,y_final,prep_steps,shear_steps,grain_residual,plate_residual from trials"
  [ "$(sqlite3 "$d/k.db" "$q")" = "$(sqlite3 "$d/ref.db" "$q")" ] && eq="rows = unkilled run's" || eq="ROWS DIFFER"
  echo "unkilled ${full} ms; killed at 6 s ($rows rows; checkpoint: $ck); rerun ${rerun} ms; $eq"
}
two_case() {  # binary, dir
  local b=$1 d=$2 pa ra rb
  mkdir -p "$d"; rm -f "$d"/*
  printf 'dim = 2\nL = [8]\nsigma = [0.1, 0.3]\ntrials = 2\nseed = 7\nf_tol = 1e-4\ngamma_max = 1.0\n' > "$d/c.toml"
  "$b" campaign run "$d/c.toml" --jobs 1 --quiet 2> "$d/a.err" & pa=$!
  sleep 1
  "$b" campaign run "$d/c.toml" --jobs 1 --quiet 2> "$d/b.err"; rb=$?
  wait $pa; ra=$?
  echo "first rc $ra, $(grep -o 'ran [0-9]* trials' "$d/a.err"); second rc $rb, $(grep -o 'ran [0-9]* trials' "$d/b.err")$(grep -o 'error:.*' "$d/b.err" | cut -c1-120); $(sqlite3 "$d/c.db" 'select count(*) from trials') rows"
}
row "kill -9 mid-trial, rerun" "$(kill_case "$old" "" "$out/kill_old")" "$(kill_case "$new" 'checkpoint_every_s = 1\n' "$out/kill_new")"
row "two campaign run on one db" "$(two_case "$old" "$out/two_old")" "$(two_case "$new" "$out/two_new")"
