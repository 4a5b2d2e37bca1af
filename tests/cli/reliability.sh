#!/bin/bash
# Reliability cases of issue 17 at the command line: inputs inside the old ranges that hung or
# crashed are refused (exit 2) with a message naming the real problem; outputs are checked before
# any work and never overwrite an input.
# usage: reliability.sh path/to/yieldscale
set -u
ys=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0; n=0
check() {  # expected-substring, args...
  local want=$1; shift
  local err rc
  n=$((n+1))
  err=$(timeout 20 "$ys" "$@" 2>&1 >/dev/null); rc=$?
  if [ $rc -ne 2 ] || [[ "$err" != *"$want"* ]]; then
    echo "FAIL: yieldscale $* -> rc=$rc, stderr: $err (wanted rc=2 and '$want')"; fails=$((fails+1))
  else
    echo "ok: $* -> $err"
  fi
}
# Hangs inside the old ranges: now outside the narrowed ones, the reason given.
check "key 'kappa' = 1e+308 is not allowed (allowed: real, 1 <= kappa <= 1e+08; below 1" trial --kappa 1e308
check "key 'dt_frac' = 1e-300 is not allowed (allowed: real, 0.0001 <= dt_frac <= 0.2; below" trial --dt_frac 1e-300
check "key 'Gamma' = 1e+06 is not allowed" trial --Gamma 1e6
check "dt B/2m" trial --Gamma 5000 --kappa 1
check "key 'f_tol' = 1e-12 is below the round-off" trial --kappa 1e8 --f_tol 1e-12
# Numbers that do not fit: named as such.
check "key 'f_tol' = '1e-400' is outside the range of a double" trial --f_tol 1e-400
check "key 'seed' = '99999999999999999999' is beyond the 64-bit integer range" trial --seed 99999999999999999999
check "--jobs 99999999999 is too many threads (allowed: integer, 1 <= jobs <= 4096" campaign run "$tmp/none.toml" --jobs 99999999999
check "--jobs '99999999999999999999999' is far too many threads" campaign run "$tmp/none.toml" --jobs 99999999999999999999999
check "--jobs 0 is not allowed" campaign run "$tmp/none.toml" --jobs 0
# demo --jobs (issue 35): the same range check, not std::stoi's.
check "--jobs 0 is not allowed (allowed: integer, 1 <= jobs <= 4096" demo -o "$tmp/demo" --jobs 0
check "--jobs -1 is not allowed (allowed: integer, 1 <= jobs <= 4096" demo -o "$tmp/demo" --jobs -1
check "--jobs '5abc' is not an integer (allowed: integer, 1 <= jobs <= 4096" demo -o "$tmp/demo" --jobs 5abc
[ ! -e "$tmp/demo/campaign.db" ] || { echo "FAIL: demo ran"; fails=$((fails+1)); }
# Systems that cannot fit: refused with the figure before allocating.
check "beyond the engine's 32-bit particle indices" trial --dim 3 --L 4096
check "needs about" trial --dim 3 --L 1500
# Outputs: checked before the trial runs (L 40 would take minutes), never onto an input.
check "--output: cannot write '$tmp/nodir/r.json': the directory '$tmp/nodir' does not exist" trial --L 40 --output "$tmp/nodir/r.json"
check "is a directory, not a file" trial --L 40 --output "$tmp"
printf 'sigma = 0.1\n' > "$tmp/t.toml"
check "refusing to overwrite an input" trial "$tmp/t.toml" --output "$tmp/t.toml"
[ "$(cat "$tmp/t.toml")" = "sigma = 0.1" ] || { echo "FAIL: t.toml changed"; fails=$((fails+1)); }
check "is a directory, not a campaign file" campaign status "$tmp"
# --allow-mixed names a physics key (issue #34); refused before any store is opened.
check "--allow-mixed 'kapa' is not allowed (allowed: physics keys" analyze none.db --allow-mixed kapa
check "--allow-mixed 'seed' is not allowed" analyze none.db --allow-mixed dt_frac,seed
# Stage limits: a step-limited trial is censored with its reason (exit 0, JSON on stdout).
out=$("$ys" trial --L 4 --max_steps 500 --quiet --output "$tmp/r.json" 2>&1); rc=$?
n=$((n+1))
if [ $rc -ne 0 ] || ! grep -q '"reason": "preparation: max_steps = 500 reached"' "$tmp/r.json" \
   || ! grep -q '"steps": 500' "$tmp/r.json" || ls "$tmp" | grep -q 'tmp-'; then
  echo "FAIL: trial --max_steps 500 -> rc=$rc $out"; fails=$((fails+1))
else
  echo "ok: trial --max_steps 500 -> censored, reason recorded"
fi
# A pipe or device as output (a FIFO here, like /dev/stdout) is written in place, never replaced
# by a renamed regular file.
n=$((n+1))
mkfifo "$tmp/fifo"
timeout 20 cat "$tmp/fifo" > "$tmp/got" & reader=$!
"$ys" trial --L 3 --max_steps 10 --quiet --output "$tmp/fifo" 2>/dev/null
wait $reader
if [ -p "$tmp/fifo" ] && grep -q '"status": "censored"' "$tmp/got"; then
  echo "ok: --output FIFO written in place"
else echo "FAIL: --output FIFO -> $(ls -la "$tmp/fifo") $(head -c 200 "$tmp/got")"; fails=$((fails+1)); fi
# keys shows why a range is narrow.
n=$((n+1))
if "$ys" keys | grep -q "range: below 1 the load p alone"; then echo "ok: keys shows the range reasons"
else echo "FAIL: keys lacks the range reasons"; fails=$((fails+1)); fi
echo "$(( n - fails )) passed, $fails failed"
[ $fails -eq 0 ]
