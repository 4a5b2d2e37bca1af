#!/bin/bash
# Logs and signals (issue 36): progress written to a file (a batch log) is whole lines, never a
# '\r'; SIGINT / SIGTERM during `campaign run` say how many trials are stored and how to resume,
# exit 130 / 143, and lose nothing stored: the count said is what `campaign status` finds, and
# the same command then completes the grid; a trial interrupted says that nothing was written.
# With the source folder, also the validation scripts' progress (validation/progress.py).
# usage: interrupt.sh path/to/yieldscale [path/to/source]
set -u
ys=$1 src=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0 n=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
ok() { echo "ok: $*"; }
has_cr() { grep -q $'\r' "$1"; }

# A grid whose trials take a few tenths of a second each: long enough to be interrupted midway.
cat > "$tmp/c.toml" <<'TOML'
name = "interrupt"
dim = 2
L = [8, 10]
sigma = [0.1, 0.2]
trials = 8
seed = 3
gamma_max = 2.0
TOML

stored_in_status() {  # the sum of the done column of `campaign status`
  "$ys" campaign status "$tmp/c.toml" | awk '$3 ~ /^[0-9]+\/[0-9]+$/ {split($3, a, "/"); s += a[1]} END {print s + 0}'
}

# Interrupt a run once some trials are stored: by polling its log (whole lines: no '\r').
interrupt_run() {  # signal expected_rc log
  local sig=$1 want=$2 log=$3
  YS_PROGRESS_EVERY_S=0 "$ys" campaign run "$tmp/c.toml" --jobs 2 2> "$log" &
  local pid=$!
  for _ in $(seq 1 300); do
    grep -q '^campaign: [1-9][0-9]*/32 trials' "$log" && break
    sleep 0.05
  done
  kill -s "$sig" $pid
  wait $pid
  local rc=$?
  n=$((n+1))
  local msg stored said
  msg=$(grep "interrupted by SIG$sig" "$log")
  said=$(sed -n 's/.*interrupted by SIG[A-Z]*: \([0-9]*\) of 32 trials stored in .*; rerun the same command to resume$/\1/p' "$log")
  stored=$(stored_in_status)
  if [ $rc -ne "$want" ] || [ -z "$said" ] || [ "$said" != "$stored" ]; then
    fail "SIG$sig: rc=$rc (wanted $want), message '$msg', status counts $stored"; cat "$log"
  elif has_cr "$log"; then
    fail "SIG$sig: the log holds a carriage return"
  else
    ok "SIG$sig -> rc=$rc, '$msg' (campaign status: $stored stored)"
  fi
}
interrupt_run INT 130 "$tmp/int.log"
first=$(stored_in_status)
interrupt_run TERM 143 "$tmp/term.log"
n=$((n+1))
[ "$(stored_in_status)" -ge "$first" ] && ok "nothing stored was lost ($first, then $(stored_in_status))" \
  || fail "stored trials went from $first to $(stored_in_status)"

# Resume: the same command completes the grid; its log (stderr to a file) has no '\r' and at
# least one progress line.
n=$((n+1))
"$ys" campaign run "$tmp/c.toml" --jobs 2 2> "$tmp/resume.log"; rc=$?
if [ $rc -ne 0 ] || [ "$(stored_in_status)" -ne 32 ] || has_cr "$tmp/resume.log" ||
   ! grep -q '^campaign: 32/32 trials' "$tmp/resume.log" ||
   ! grep -q 'ran [1-9][0-9]* trials' "$tmp/resume.log"; then
  fail "resume: rc=$rc, $(stored_in_status)/32 stored"; cat "$tmp/resume.log"
else
  ok "resume completed 32/32, log without '\\r': $(tail -1 "$tmp/resume.log")"
fi
# A non-terminal log repeats no line (the final line is not printed twice).
n=$((n+1))
dups=$(grep '^campaign: ' "$tmp/resume.log" | grep -v ' ran ' | sort | uniq -d | wc -l)
[ "$dups" -eq 0 ] && ok "no repeated progress line" || fail "$dups progress lines repeated"

# trial: the progress line in a file is whole lines (YS_PROGRESS_EVERY_S=0: every report, one
# about every 2 s), then Ctrl-C: exit 130, nothing written.
n=$((n+1))
YS_PROGRESS_EVERY_S=0 "$ys" trial --L 24 --sigma 0.3 --output "$tmp/r.json" 2> "$tmp/trial.log" &
pid=$!
for _ in $(seq 1 200); do grep -q '^\[' "$tmp/trial.log" && break; sleep 0.05; done
kill -INT $pid
wait $pid; rc=$?
if [ $rc -ne 130 ] || has_cr "$tmp/trial.log" || [ -e "$tmp/r.json" ] ||
   ! grep -q '^\[prepare\] t = ' "$tmp/trial.log" ||
   ! grep -q '^trial: interrupted by SIGINT: no result written' "$tmp/trial.log"; then
  fail "trial SIGINT: rc=$rc"; cat -A "$tmp/trial.log" | head
else
  ok "trial SIGINT -> rc=130, $(tail -1 "$tmp/trial.log")"
fi
# A trial that ends normally leaves no '\r' in a log either (the line used to be cleared with one).
n=$((n+1))
"$ys" trial --L 6 --sigma 0.1 --output "$tmp/r6.json" 2> "$tmp/trial6.log"; rc=$?
if [ $rc -ne 0 ] || has_cr "$tmp/trial6.log"; then fail "trial L 6: rc=$rc or a '\\r' in its log"
else ok "trial to a log: no '\\r'"; fi
# The validation scripts' progress line in a log: whole lines, the first, one per 5 %, the last.
if [ -n "$src" ]; then
  n=$((n+1))
  if /usr/bin/python3 - "$src/validation" "$tmp/py.log" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from progress import Progress
with open(sys.argv[2], "w") as log:
    p = Progress(200, "study", stream=log)
    for _ in range(200):
        p.tick("(x)")
    p.finish()
text = open(sys.argv[2]).read()
lines = text.splitlines()
assert "\r" not in text, "a carriage return in the log"
assert text.endswith("\n") and len(lines) == 21, lines  # 1/200, then 5 %, 10 %, ... 100 %
assert lines[0].startswith("study: 1/200 trials (x), ") and lines[-1].startswith("study: 200/200"), lines
PY
  then ok "validation/progress.py: whole lines in a log"; else fail "validation/progress.py in a log"; fi
fi
echo "$(( n - fails )) passed, $fails failed"
[ $fails -eq 0 ]
