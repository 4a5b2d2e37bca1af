#!/bin/bash
# analyze and report read campaign dumps (.jsonl.gz, `campaign dump`) directly (issue 36): the
# analysis of a dump is the database's (only the source names differ), per-size dumps analyse
# together as their database; what cannot be read points to `campaign import`, exit 2, nothing
# written; no temporary database is left behind.
# With a committed dump (results/repro-2d/trials.jsonl.gz) also: its headline line counts the
# warnings listed above it as they are listed ("1 of the 3 warnings say ...", never
# "2 warning(s)" after 5 listed).
# usage: dump_input.sh path/to/yieldscale [path/to/a/real/dump.jsonl.gz]
set -u
ys=$(realpath "$1") real=${2:+$(realpath "$2")}
tmp=$(mktemp -d)
export TMPDIR=$tmp/t   # where the temporary databases go: checked empty at the end
mkdir -p "$TMPDIR"
trap 'rm -rf "$tmp"' EXIT
fails=0 n=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
ok() { echo "ok: $*"; }
cd "$tmp" || exit 1
cat > c.toml <<'TOML'
name = "dumps"
dim = 2
L = [4, 6]
sigma = [0.1, 0.2]
trials = 3
seed = 5
gamma_max = 2.0
TOML
"$ys" campaign run c.toml --jobs 2 --quiet 2>/dev/null || { echo "FAIL: campaign run"; exit 1; }
"$ys" campaign dump c.db -o c.jsonl.gz 2>/dev/null
"$ys" campaign dump c.db -o c_L4.jsonl.gz --size 4 2>/dev/null
"$ys" campaign dump c.db -o c_L6.jsonl.gz --size 6 2>/dev/null
"$ys" analyze c.db -o a_db 2>/dev/null || fail "analyze c.db"
same_as_db() {  # analysis dir: the analysis of c.db but for the names of the sources
  /usr/bin/python3 - a_db/analysis.json "$1/analysis.json" <<'PY'
import json, sys
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in ("source", "path")}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert strip(a) == strip(b), "the analyses differ"
assert "points" in b and len(b["points"]) == 4, len(b.get("points", []))
PY
}
n=$((n+1))
err=$("$ys" analyze c.jsonl.gz 2>&1); rc=$?
if [ $rc -eq 0 ] && [ -f c_analysis/analysis.json ] && same_as_db c_analysis &&
   grep -q '"source": "c.jsonl.gz"' c_analysis/analysis.json &&
   [[ "$err" == *"c.jsonl.gz: 12 trials read from the dump"* ]]; then
  ok "analyze c.jsonl.gz = analyze c.db (default output c_analysis)"
else fail "analyze c.jsonl.gz: rc=$rc $err"; fi
# Dumps of one campaign merge as `campaign import` merges them: per-size dumps, and overlapping
# ones with the same results.
n=$((n+1))
if "$ys" analyze c_L4.jsonl.gz c_L6.jsonl.gz -o a_sizes 2>/dev/null && same_as_db a_sizes &&
   grep -q '"source": "c_L4.jsonl.gz + c_L6.jsonl.gz"' a_sizes/analysis.json; then
  ok "per-size dumps analyse as their database"
else fail "analyze c_L4.jsonl.gz c_L6.jsonl.gz"; fi
n=$((n+1))
if "$ys" analyze c.jsonl.gz c_L4.jsonl.gz -o a_overlap 2>/dev/null && same_as_db a_overlap; then
  ok "a whole dump and a per-size one merge (same results)"
else fail "analyze c.jsonl.gz c_L4.jsonl.gz"; fi
# report: the same input path (the figures are plots/make_report.py's, replaced here by a stub
# that records its arguments).
mkdir stub && printf 'import sys\nopen(sys.argv[0] + ".args", "w").write(" ".join(sys.argv[1:]))\n' > stub/make_report.py
n=$((n+1))
YS_PLOTS_DIR=$tmp/stub "$ys" report c.jsonl.gz 2>/dev/null; rc=$?
if [ $rc -eq 0 ] && same_as_db c_report/analysis && grep -q 'c_report/analysis -o c_report' stub/make_report.py.args; then
  ok "report c.jsonl.gz analyses the dump into c_report/analysis"
else fail "report c.jsonl.gz: rc=$rc"; fi
refused() {  # expected-substring, args...
  local want=$1; shift
  n=$((n+1))
  local err rc
  err=$("$ys" "$@" 2>&1 >/dev/null); rc=$?
  if [ $rc -ne 2 ] || [[ "$err" != *"$want"* ]] || [[ "$err" == *"$TMPDIR"* ]] || [ -e out ]; then
    fail "yieldscale $* -> rc=$rc, stderr: $err (wanted rc=2, '$want', no temporary path, no out/)"
  else ok "$* -> $err"; fi
}
# A database and a dump are two stores: a point in both is refused, naming both.
refused "is in both c.db and c.jsonl.gz: each point's trials must come from one store" \
  analyze c.db c.jsonl.gz -o out
refused "campaign import" analyze c.db c.jsonl.gz -o out
# Dumps of two campaigns that differ in the seed are two stores: the same points refused, the
# error naming the dumps, not the temporary databases.
sed 's/seed = 5/seed = 6/; s/name = "dumps"/name = "dumps6"/' c.toml > c6.toml
"$ys" campaign run c6.toml --jobs 2 --quiet 2>/dev/null && "$ys" campaign dump c6.db -o c6.jsonl.gz 2>/dev/null
refused "is in both c.jsonl.gz and c6.jsonl.gz" analyze c.jsonl.gz c6.jsonl.gz -o out
# Same trials with other results cannot merge: import's error, pointing to campaign import.
/usr/bin/python3 - <<'PY'
import gzip, json
lines = gzip.open("c_L4.jsonl.gz", "rt").read().splitlines()
t = json.loads(lines[1]); t["gamma_ms"] = t["gamma_ms"] * 2 + 1
gzip.open("c_L4_other.jsonl.gz", "wt").write("\n".join([lines[0], json.dumps(t)] + lines[2:]) + "\n")
PY
refused "campaign import NEW.db c_L4.jsonl.gz c_L4_other.jsonl.gz" analyze c_L4.jsonl.gz c_L4_other.jsonl.gz -o out
# Neither a database nor a dump: the error names the inputs analyze reads.
printf 'not a database\n' > notes.txt
refused "notes.txt: not a yieldscale campaign database (analyze reads campaign databases, dumps (.jsonl.gz" analyze notes.txt -o out
refused "campaign import NEW.db DUMP" analyze notes.txt -o out
# A damaged dump: its own error, pointing to campaign import.
printf '{"format": "something else"}\n' | gzip > bad.jsonl.gz
refused "bad.jsonl.gz:1: not a yieldscale dump" analyze bad.jsonl.gz -o out
refused "yieldscale campaign import NEW.db bad.jsonl.gz" report bad.jsonl.gz -o out
if [ -n "$real" ]; then
  n=$((n+1))
  "$ys" analyze "$real" -o real_analysis 2> real.log; rc=$?
  # The headline's count of model warnings is over its group's (fss (shear, 2)) warnings.
  listed=$(grep -c '^warning: fss (shear, 2)' real.log)
  said=$(grep -o '[0-9]* of the [0-9]* warnings* says*' real.log | head -1)
  total=$(echo "$said" | sed -n 's/.* of the \([0-9]*\) warning.*/\1/p')
  if [ $rc -ne 0 ] || grep -q 'warning(s)' real.log || [ -z "$said" ] || [ "$total" != "$listed" ]; then
    fail "$real: rc=$rc, $listed warnings listed, headline says '$said'"; cat real.log
  else ok "$(basename "$real"): $listed warnings listed, the headline says '$said ...'"; fi
fi
n=$((n+1))
left=$(ls -A "$TMPDIR")
[ -z "$left" ] && ok "no temporary database left behind" || fail "left in TMPDIR: $left"
echo "$(( n - fails )) passed, $fails failed"
[ $fails -eq 0 ]
