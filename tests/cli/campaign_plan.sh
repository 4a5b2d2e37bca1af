#!/bin/bash
# campaign plan (issue #34): on the committed 2D dt_frac 0.1 study (its dump imported into a
# store beside a copy of its campaign file) the plan stays within its budget, writes campaign
# files that `campaign estimate` reads, raises a stored campaign's trials to now + what it adds
# and puts a new size at the window's stresses; bad input exits 2 naming the problem.
# usage: campaign_plan.sh path/to/yieldscale path/to/results/repro-2d-dt01
set -u
ys=$(realpath "$1") study=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
ok() { echo "ok: $*"; }
cd "$tmp" || exit 1
grep -v '^db' "$study/campaign.toml" > s.toml
"$ys" campaign import s.db "$study"/trials*.jsonl.gz 2>/dev/null || { echo "FAIL: import"; exit 1; }
"$ys" campaign plan s.toml --budget 2 --add-size 28 --write plan > out.txt 2> err.txt
rc=$?
[ $rc -eq 0 ] || { cat err.txt; fail "plan exit $rc"; }
cat out.txt
if /usr/bin/python3 - out.txt <<'PY'; then
import re, sys
t = open(sys.argv[1]).read()
cost = [float(x) for x in re.findall(r"plan \(([0-9.]+) CPU-h\)|uniform \(([0-9.]+) CPU-h\)", t)[0] if x]
assert all(c <= 2.0 + 1e-9 for c in cost), cost
rows = re.findall(r"^(\S+(?: \(new\))?)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s", t, re.M)
assert len(rows) == 2, rows
assert rows[1][0].endswith("(new)") and rows[1][1] == "28", rows
sd = re.findall(r"^  Sigma_c\s+(\S+)\s+(\S+)\s+(\S+)", t, re.M)[0]
assert float(sd[1]) < float(sd[0]) and float(sd[2]) < float(sd[0]), sd
PY
  ok "budget kept, the new size listed, both designs predict a smaller sd"
else
  fail "plan table"
fi
for f in plan/*.toml; do
  "$ys" campaign estimate "$f" --from s.db > /dev/null 2>&1 || fail "estimate $f"
done
ls plan/*.toml > /dev/null 2>&1 || fail "no campaign file written"
if [ -f plan/repro-2d-dt01.toml ]; then
  add=$(awk '$1 == "repro-2d-dt01" {print $4}' out.txt)
  grep -q "^trials = $((100 + add))$" plan/repro-2d-dt01.toml && ok "stored campaign raised to 100 + $add" \
    || fail "trials line of plan/repro-2d-dt01.toml"
  grep -q "^db = \"$tmp/s.db\"$" plan/repro-2d-dt01.toml || fail "db of plan/repro-2d-dt01.toml"
fi
if [ -f plan/repro-2d-dt01-L28.toml ]; then
  grep -q '^L = \[28\]$' plan/repro-2d-dt01-L28.toml && ok "new size file" || fail "L of the new size"
fi
expect2() {  # description, then the command; exit 2 and a message containing $want
  local what=$1; shift
  "$@" > /dev/null 2> e.txt
  local r=$?
  if [ $r -eq 2 ] && grep -q -- "$want" e.txt; then ok "$what"; else fail "$what (exit $r: $(cat e.txt))"; fi
}
want="needs --budget" expect2 "no budget" "$ys" campaign plan s.toml
want="--budget '-1'" expect2 "negative budget" "$ys" campaign plan s.toml --budget -1
want="already has it" expect2 "a stored size added" "$ys" campaign plan s.toml --budget 1 --add-size 14
printf 'name = "none"\ndim = 2\nL = [6]\nsigma = [0.1]\ntrials = 3\n' > none.toml
want="does not exist" expect2 "no database" "$ys" campaign plan none.toml --budget 1
want="no option '--bogus'" expect2 "unknown option" "$ys" campaign plan s.toml --budget 1 --bogus
[ $fails -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
