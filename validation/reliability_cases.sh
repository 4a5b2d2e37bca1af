#!/bin/bash
# The hostile cases of issues 17 and 35 against one build, as a careful operator of a shared
# cluster would try them: campaign files, the command line, dump imports, damaged stores, CSV
# input, full and read-only file systems, kill -9. Prints one line per case (exit code, first line
# of stderr, verdict) into OUT_DIR/cases.log and a counts table per area:
#   tried   cases run
#   clear   handled as they should: bad input refused with the expected exit code and a message
#           naming the file/line/key/trial (or good input accepted), no raw library error
#   crashes killed by a signal; hangs: still running after the time limit
#   data loss  stored or previous results changed or lost; partial  half-written or leftover files
# usage: validation/reliability_cases.sh path/to/yieldscale [OUT_DIR]
# Run as root for the full-disk and read-only cases (tmpfs and read-only bind mounts; skipped
# otherwise). About 3 minutes on 2 cores. Outside CI (not a fast test).
set -u
ys=$(realpath "$1")
out=$(realpath -m "${2:-$(mktemp -d)}")
rm -rf "$out"; mkdir -p "$out"
w=$out/work; mkdir -p "$w"
log=$out/cases.log; : > "$log"
T=30
AREAS=("TOML" "CLI" "dump import" "damaged stores" "CSV" "full disk" "read-only" "kill -9")
declare -A tried clear crash hang loss partial
for a in "${AREAS[@]}"; do tried[$a]=0; clear[$a]=0; crash[$a]=0; hang[$a]=0; loss[$a]=0; partial[$a]=0; done
mounts=()
cleanup() { for m in "${mounts[@]}"; do umount "$m" 2>/dev/null; done; }
trap cleanup EXIT
root=0; [ "$(id -u)" = 0 ] && root=1

LAST_AREA=""; LAST_OK=0; LAST_ERR=""
# c AREA NAME WANT_RC WANT_SUBSTRING command... (WANT_RC: a number, or nz for any non-zero)
c() {
  local area=$1 name=$2 want_rc=$3 want=$4; shift 4
  local rc err verdict=no
  err=$(cd "$w" && timeout -k 5 ${CT:-$T} "$@" 2>&1 >"$out/last.out"); rc=$?
  tried[$area]=$(( ${tried[$area]} + 1 ))
  LAST_AREA=$area; LAST_OK=0; LAST_ERR=$err
  if { [ $rc -eq 124 ] || [ $rc -eq 137 ]; } && [ -n "${RUNS:-}" ]; then
    verdict="ran (not refused) until killed"  # a long job started instead of a refusal
  elif [ $rc -eq 124 ] || [ $rc -eq 137 ]; then
    hang[$area]=$(( ${hang[$area]} + 1 )); verdict=HANG
  elif [ $rc -gt 128 ]; then
    crash[$area]=$(( ${crash[$area]} + 1 )); verdict="CRASH (signal $((rc - 128)))"
  elif grep -qE 'Traceback|terminate called|type_error|filesystem error|Assertion|cannot prepare|\(in: (SELECT|INSERT)' <<< "$err"; then
    verdict="raw error"
  elif { [ "$want_rc" = nz ] && [ $rc -ne 0 ]; } || [ "$want_rc" = "$rc" ]; then
    if [[ "$err" == *"$want"* ]]; then
      clear[$area]=$(( ${clear[$area]} + 1 )); verdict=clear; LAST_OK=1
    else verdict="message lacks '$want'"; fi
  else verdict="exit $rc, wanted $want_rc"; fi
  printf '%s | %s | rc %s | %s | %s\n' "$area" "$name" "$rc" \
    "$(printf '%s' "$err" | tr '\r' '\n' | grep -v '^\s*$' | head -1 | cut -c1-200)" "$verdict" >> "$log"
}
# After a case: a check that failed turns it into a loss / a partial file / not clear.
lost() { loss[$LAST_AREA]=$(( ${loss[$LAST_AREA]} + 1 )); echo "  -> DATA LOSS: $1" >> "$log"; unclear; }
part() { partial[$LAST_AREA]=$(( ${partial[$LAST_AREA]} + 1 )); echo "  -> PARTIAL FILE: $1" >> "$log"; unclear; }
unclear() { [ $LAST_OK = 1 ] && clear[$LAST_AREA]=$(( ${clear[$LAST_AREA]} - 1 )); LAST_OK=0; }
rows() { sqlite3 -readonly "$1" "select L,sigma,trial,status,gamma_ms,prep_steps,shear_steps from trials order by 1,2,3" 2>/dev/null; }
count() { sqlite3 -readonly "$1" "select count(*) from trials" 2>/dev/null || echo none; }
toml() {  # file L sigma trials [extra]
  printf 'dim = 2\nL = %s\nsigma = %s\ntrials = %s\nseed = 7\nf_tol = 1e-4\ngamma_max = 1.0\n%b' "$2" "$3" "$4" "${5:-}" > "$1"
}
mount_tmpfs() {  # dir size
  mkdir -p "$1"; mount -t tmpfs -o size="$2" tmpfs "$1" && mounts+=("$1")
}
# edit LINE PYTHON-EXPR-ON-j < dump > out: edits the JSON of one line
edit() {
  python3 -c '
import json, sys
n, expr = int(sys.argv[1]), sys.argv[2]
for k, line in enumerate(sys.stdin, 1):
    if k == n:
        j = json.loads(line); exec(expr); line = json.dumps(j, separators=(",", ":")) + "\n"
    sys.stdout.write(line)' "$1" "$2"
}

cd "$w"
toml base.toml "[3, 4]" "[0.1, 0.3]" 3
"$ys" campaign run base.toml --jobs 2 --quiet 2>/dev/null
"$ys" campaign dump base.db -o base.jsonl 2>/dev/null
"$ys" campaign dump base.db -o base.jsonl.gz 2>/dev/null
base_rows=$(rows base.db)
printf '\x01\x02junk\x00\xffbinary' > junk.db; cp junk.db junk.bin

# --- TOML ---------------------------------------------------------------------------------
A="TOML"
printf 'L = [3\n' > t1.toml;                 c "$A" "syntax error" 2 "t1.toml:" "$ys" campaign run t1.toml
toml t2.toml "[3]" "[0.1]" 1 "kapa = 1\n";   c "$A" "misspelt key" 2 "did you mean 'kappa'" "$ys" campaign run t2.toml
toml t3.toml "[]" "[0.1]" 1;                 c "$A" "empty L" 2 "'L' is an empty list" "$ys" campaign run t3.toml
toml t4.toml "[3]" "[0.1]" 0;                c "$A" "trials = 0" 2 "'trials' = 0" "$ys" campaign run t4.toml
toml t5.toml "[3]" '["a"]' 1;                c "$A" "sigma of strings" 2 "'sigma' must be a list of reals" "$ys" campaign run t5.toml
toml t6.toml "[3]" "[0.1]" 1 "kappa = 1e308\n"; c "$A" "kappa 1e308" 2 "key 'kappa'" "$ys" campaign run t6.toml
toml t7.toml "[3, 3]" "[0.1]" 1;             c "$A" "L twice" 2 "lists the value 3 twice" "$ys" campaign run t7.toml
toml t8.toml "[3]" "[0.1]" 1 "checkpoint_every_s = -1\n"; c "$A" "checkpoint_every_s -1" 2 "checkpoint_every_s" "$ys" campaign run t8.toml
toml t9.toml "[3]" "[0.1]" 1 'db = ""\n';    c "$A" "db empty" 2 "key 'db'" "$ys" campaign run t9.toml
c "$A" "run on a binary file" 2 "not a yieldscale campaign database" "$ys" campaign run junk.bin
c "$A" "status on a non-SQLite .db" 2 "not a yieldscale campaign database" "$ys" campaign status junk.db
c "$A" "run given the store itself" 2 "is an SQLite database, not a campaign file" "$ys" campaign run base.db
c "$A" "estimate on a non-SQLite .db" 2 "not a yieldscale campaign database" "$ys" campaign estimate junk.db

# --- CLI ----------------------------------------------------------------------------------
A="CLI"
CT=8 RUNS=1 c "$A" "demo --jobs 0" 2 "1 <= jobs <= 4096" "$ys" demo -o demo0 --jobs 0
CT=8 RUNS=1 c "$A" "demo --jobs -1" 2 "1 <= jobs <= 4096" "$ys" demo -o demo1 --jobs -1
CT=8 RUNS=1 c "$A" "demo --jobs 5abc" 2 "1 <= jobs <= 4096" "$ys" demo -o demo2 --jobs 5abc
c "$A" "run --jobs 0" 2 "1 <= jobs <= 4096" "$ys" campaign run base.toml --jobs 0
c "$A" "run --jobs 5abc" 2 "not an integer" "$ys" campaign run base.toml --jobs 5abc
c "$A" "analyze --bootstrap -1" 2 "--bootstrap '-1'" "$ys" analyze base.db --bootstrap -1
c "$A" "analyze --estimator foo" 2 "allowed: mean_mle" "$ys" analyze base.db --estimator foo
c "$A" "export without --format: CSV" 0 "" "$ys" campaign export base.db
head -1 "$out/last.out" > export_header.txt
grep -q '^L,sigma,trial,dim,status' export_header.txt || unclear
c "$A" "export --format xml" 2 "allowed: csv, json" "$ys" campaign export base.db --format xml
c "$A" "export --format json" 0 "" "$ys" campaign export base.db --format json
python3 -c '
import json, sys
rows = json.load(open(sys.argv[1])); header = open(sys.argv[2]).read().strip()
ok = ",".join(rows[0].keys()) == header and not any(isinstance(v, (dict, list)) for v in rows[0].values())
sys.exit(0 if ok else 1)' "$out/last.out" export_header.txt || unclear
c "$A" "trial --kappa 1e308" 2 "key 'kappa' = 1e+308" "$ys" trial --kappa 1e308
c "$A" "trial --f_tol 1e-400" 2 "outside the range of a double" "$ys" trial --f_tol 1e-400
sum=$(md5sum < base.db)
c "$A" "analyze X.db -o X.db" 2 "refusing to overwrite" "$ys" analyze base.db -o base.db
[ "$(md5sum < base.db)" = "$sum" ] || lost "base.db changed"
c "$A" "campaign nosuch" 2 "unknown campaign command" "$ys" campaign nosuch
c "$A" "dump without -o" 2 "needs -o" "$ys" campaign dump base.db
c "$A" "import without dumps" 2 "needs a database and at least one dump" "$ys" campaign import x.db

# --- dump import --------------------------------------------------------------------------
A="dump import"
imp() {  # name want dumpfile : import into a new store, which must not be left behind
  rm -f new.db*
  c "$A" "$1" 2 "$2" "$ys" campaign import new.db "$3"
  ls new.db* >/dev/null 2>&1 && part "new.db left behind ($(count new.db) rows)"
}
edit 1 'j["config"]["kappa"] = 2000.0' < base.jsonl > i1.jsonl; imp "header kappa over other rows" "key 'kappa'" i1.jsonl
edit 3 'j["params"]["kappa"] = 3000.0' < base.jsonl > i2.jsonl; imp "row of another kappa" "i2.jsonl:3:" i2.jsonl
edit 4 'j["params"]["seed"] = 8' < base.jsonl > i3.jsonl;       imp "row of another seed" "i3.jsonl:4:" i3.jsonl
edit 4 'j["params"]["dim"] = 3' < base.jsonl > i4.jsonl;        imp "row of another dim" "i4.jsonl:4:" i4.jsonl
edit 5 'j["params"]["L"] = 5' < base.jsonl > i5.jsonl;          imp "L outside the grid" "i5.jsonl:5:" i5.jsonl
edit 5 'j["params"]["sigma"] = 0.2' < base.jsonl > i6.jsonl;    imp "Sigma outside the grid" "i6.jsonl:5:" i6.jsonl
edit 5 'j["params"]["trial"] = 7' < base.jsonl > i7.jsonl;      imp "trial outside the grid" "i7.jsonl:5:" i7.jsonl
edit 6 'j["status"] = "bogus"' < base.jsonl > i8.jsonl;         imp "status bogus" "key 'status' = \"bogus\"" i8.jsonl
edit 6 'j["gamma_ms"] = "abc"' < base.jsonl > i9.jsonl;         imp "gamma_ms \"abc\"" "key 'gamma_ms'" i9.jsonl
edit 6 'j["censored"] = "no"' < base.jsonl > i10.jsonl;         imp "censored \"no\"" "key 'censored'" i10.jsonl
edit 1 'del j["config"]' < base.jsonl > i11.jsonl;              imp "header without config" "no 'config'" i11.jsonl
head -n -1 base.jsonl > i12.jsonl;                              imp "a line cut off" "truncated dump" i12.jsonl
head -c -8 base.jsonl.gz > i13.jsonl.gz;                        imp "gzip without trailer" "cut short" i13.jsonl.gz
{ cat base.jsonl.gz; echo garbage; } > i14.jsonl.gz;            imp "gzip with trailing garbage" "trailing garbage" i14.jsonl.gz
python3 -c 'import sys; b = bytearray(open(sys.argv[1], "rb").read()); b[len(b) // 2] ^= 0x55; open(sys.argv[2], "wb").write(b)' base.jsonl.gz i15.jsonl.gz
imp "gzip with a flipped byte" "i15.jsonl.gz" i15.jsonl.gz
sed '4s/^/{oops /' base.jsonl > i16.jsonl;                      imp "a line not JSON" "i16.jsonl:4: not a JSON line" i16.jsonl
cat base.jsonl.gz base.jsonl.gz > i17.jsonl.gz;                 imp "two dumps joined" "i17.jsonl.gz:14:" i17.jsonl.gz
edit 13 'j["status"] = "bogus"' < base.jsonl > i18.jsonl;       imp "bad last row into a new store" "i18.jsonl:13:" i18.jsonl
toml s.toml "[3]" "[0.1, 0.3]" 3; "$ys" campaign run s.toml --quiet 2>/dev/null; s_rows=$(rows s.db)
c "$A" "bad last row into a store" 2 "i18.jsonl:13:" "$ys" campaign import s.db i18.jsonl
[ "$(rows s.db)" = "$s_rows" ] || part "s.db changed: $(count s.db) rows"
sqlite3 s.db "INSERT INTO runners VALUES (1, 'node-17', 4242, strftime('%s','now'), strftime('%s','now'))"
c "$A" "import under a live lease" 2 "host node-17, pid 4242" "$ys" campaign import s.db base.jsonl
[ "$(rows s.db)" = "$s_rows" ] || part "rows added under the lease: $(count s.db)"
sqlite3 s.db "DELETE FROM runners"
rm -f new.db*
c "$A" "good import into a new store" 0 "" "$ys" campaign import new.db base.jsonl.gz
[ "$(rows new.db)" = "$base_rows" ] || lost "new.db rows differ from base.db"
c "$A" "the same import again" 0 "12 already stored" "$ys" campaign import new.db base.jsonl.gz
toml k.toml "[3]" "[0.1]" 1 "kappa = 2000\n"; "$ys" campaign run k.toml --quiet 2>/dev/null
"$ys" campaign dump k.db -o k.jsonl 2>/dev/null; sum=$(md5sum < base.db)
c "$A" "a dump of another physics" 2 "key 'kappa'" "$ys" campaign import base.db k.jsonl
[ "$(md5sum < base.db)" = "$sum" ] || lost "base.db changed"

# --- damaged stores -------------------------------------------------------------------------
A="damaged stores"
cp base.db d1.db; sqlite3 d1.db "update trials set gamma_ms = NULL where L = 4 and sigma = 0.1 and trial = 2"
c "$A" "gamma_ms NULL: analyze" 2 "(L 4, Sigma 0.1, trial 2)" "$ys" analyze d1.db -o an_d1
cp base.db d2.db; sqlite3 d2.db "update trials set gamma_ms = 1e999 where L = 3 and sigma = 0.3 and trial = 0"
c "$A" "gamma_ms inf: analyze" 2 "(L 3, Sigma 0.3, trial 0)" "$ys" analyze d2.db -o an_d2
cp base.db d3.db; sqlite3 d3.db "update trials set result = substr(result, 1, 100) || 'XXXX' || substr(result, 105) where L = 3 and sigma = 0.3 and trial = 1"
c "$A" "damaged result: dump" 2 "(L 3, Sigma 0.3, trial 1)" "$ys" campaign dump d3.db -o d3.jsonl.gz
[ -e d3.jsonl.gz ] && part "d3.jsonl.gz written with a damaged line"
c "$A" "damaged result: export csv" 2 "(L 3, Sigma 0.3, trial 1)" "$ys" campaign export d3.db --format csv
c "$A" "damaged result: export json" 2 "(L 3, Sigma 0.3, trial 1)" "$ys" campaign export d3.db --format json
c "$A" "damaged result: analyze" 2 "(L 3, sigma 0.3, trial 1)" "$ys" analyze d3.db -o an_d3
toml ref4.toml "[3, 4]" "[0.1, 0.3, 0.5]" 3; "$ys" campaign run ref4.toml --quiet 2>/dev/null
cp base.db d7.db; cp ref4.toml d7.toml; sqlite3 d7.db "update packings set data = substr(data, 1, 40) where L = 4 and trial = 1"
c "$A" "truncated packing blob: run" 0 "(L 4, trial 1)" "$ys" campaign run d7.toml --quiet
[ $LAST_OK = 1 ] && [ "$(rows d7.db)" != "$(rows ref4.db)" ] && lost "rows of d7.db differ from an undamaged run"
[ "$(count d7.db)" -ge 12 ] || lost "stored rows of d7.db removed"
cp base.db d8.db; cp ref4.toml d8.toml; sqlite3 d8.db "update packings set prep = '{broken' where L = 3 and trial = 0"
c "$A" "damaged packing JSON: run" 0 "(L 3, trial 0)" "$ys" campaign run d8.toml --quiet
[ $LAST_OK = 1 ] && [ "$(rows d8.db)" != "$(rows ref4.db)" ] && lost "rows of d8.db differ from an undamaged run"
[ "$(count d8.db)" -ge 12 ] || lost "stored rows of d8.db removed"
cp base.db d9.db; sqlite3 d9.db "drop table trials"
c "$A" "no trials table: status" 2 "lacks table 'trials'" "$ys" campaign status d9.db
cp base.db d10.db; sqlite3 d10.db "alter table trials drop column reason"
c "$A" "no reason column: export" 2 "lacks column 'reason'" "$ys" campaign export d10.db --format csv
cp base.db d11.db; sqlite3 d11.db "drop table meta"
c "$A" "no meta table: status" 2 "not a yieldscale campaign database" "$ys" campaign status d11.db
cp base.db d12.db; cp ref4.toml d12.toml
rp=$(sqlite3 d12.db "select rootpage from sqlite_master where name='trials'")
printf '\x7f%.0s' $(seq 64) | dd of=d12.db bs=1 seek=$(( (rp - 1) * 4096 )) conv=notrunc 2>/dev/null
sum=$(md5sum < d12.db)
c "$A" "a damaged page: run" 2 "the campaign database is damaged" "$ys" campaign run d12.toml --quiet
[ "$(md5sum < d12.db)" = "$sum" ] || lost "d12.db modified"
: > d13.db
c "$A" "an empty .db: status" 2 "not a yieldscale campaign database" "$ys" campaign status d13.db
head -c 8192 base.db > d14.db
c "$A" "a db cut in half: status" 2 "d14.db" "$ys" campaign status d14.db
c "$A" "a non-SQLite file: analyze" 2 "not a yieldscale campaign database" "$ys" analyze junk.db -o an_junk

# --- CSV ------------------------------------------------------------------------------------
A="CSV"
H="dim,L,sigma,trial,gamma_ms,censored"
printf '%s\n2,6,0.1,0,0.5,0\n2,6,0.1,1,0.6,0\n2,6,0.1,0,0.5,0\n' "$H" > v1.csv
c "$A" "duplicate row" 2 "on line 2 and on line 4" "$ys" analyze v1.csv -o an_v1
printf '%s\n2,6,0.1,0,0.5,0\n2,6,0.1,0,0.9,0\n' "$H" > v2.csv
c "$A" "duplicate conflicting row" 2 "on line 2 and on line 3" "$ys" analyze v2.csv -o an_v2
gen() {  # rows of a small valid study (2 sizes x 5 Sigma x 12 trials) with header $1 and suffix $2
  python3 -c '
import sys, random
random.seed(3); print(sys.argv[1])
for L in (6, 8):
    for s in (0.08, 0.1, 0.12, 0.14, 0.2):
        for t in range(12):
            g = random.expovariate(1 / (0.02 * L * (1 + 3 * max(0, s - 0.1))))
            print(f"2,{L},{s},{min(g, 1.0):.5g},{int(g > 1.0)}{sys.argv[2]}")' "$1" "${2:-}"
}
{ printf '\xef\xbb\xbf'; gen "dim,L,sigma,gamma_ms,censored"; } > v3.csv
c "$A" "UTF-8 BOM" 0 "" "$ys" analyze v3.csv -o an_v3
python3 -c 'print("dim,L,sigma,gamma_ms,censored"); print("2," + "7" * 10000000 + ",0.1,0.5,0")' > v4.csv
c "$A" "a 10 MB field" 2 "column 'L'" "$ys" analyze v4.csv -o an_v4
[ ${#LAST_ERR} -lt 2000 ] || { echo "  -> ${#LAST_ERR} bytes of message" >> "$log"; unclear; }
gen "dim,L,sigma,gamma_ms,censored,steps_shear" ",1234" > v5.csv
c "$A" "LAMMPS CSV with steps_shear" 0 "steps_shear" "$ys" analyze v5.csv -o an_v5
"$ys" campaign export base.db --format csv -o v6.csv 2>/dev/null
c "$A" "the project's own export" 0 "" "$ys" analyze v6.csv -o an_v6
printf '%s\n2,6,0.1,0,nan,0\n' "$H" > v7.csv;  c "$A" "gamma_ms nan" 2 "column 'gamma_ms' = 'nan'" "$ys" analyze v7.csv -o an_v7
printf 'dim,L,sigma,censored\n2,6,0.1,0\n' > v8.csv; c "$A" "missing column" 2 "lacks column 'gamma_ms'" "$ys" analyze v8.csv -o an_v8
printf '%s\n2,6,0.1,0,0.5\n' "$H" > v9.csv;    c "$A" "a short row" 2 "v9.csv:2: 5 fields" "$ys" analyze v9.csv -o an_v9
: > v10.csv;                                    c "$A" "an empty file" 2 "no header row" "$ys" analyze v10.csv -o an_v10
printf '%s\n' "$H" > v11.csv;                   c "$A" "only a header" 2 "holds no trials" "$ys" analyze v11.csv -o an_v11
gen "dim,L,sigma,gamma_ms,censored" | sed 's/$/\r/' > v12.csv
c "$A" "CRLF line ends" 0 "" "$ys" analyze v12.csv -o an_v12
gen "dim,L,sigma,gamma_ms,censored,reason" ',"stopped, by the cap"' > v13.csv
c "$A" "a quoted field with a comma" 0 "" "$ys" analyze v13.csv -o an_v13
printf '%s\n2,-6,0.1,0,0.5,0\n' "$H" > v14.csv; c "$A" "L = -6" 2 "column 'L' = '-6'" "$ys" analyze v14.csv -o an_v14

# --- full disk (tmpfs) ----------------------------------------------------------------------
A="full disk"
if [ $root = 1 ] && mount_tmpfs "$w/fd" 400k; then
  "$ys" analyze base.db -o fd/an 2>/dev/null; (cd fd/an && md5sum * > ../../an.sums)
  echo old > fd/keep.csv
  cp base.db e.db
  printf 'dim = 2\nL = [3, 4]\nsigma = [0.1, 0.3, 0.5]\ntrials = 3\nseed = 7\nf_tol = 1e-4\ngamma_max = 1.0\ndb = "e.db"\n' > e.toml
  "$ys" campaign run e.toml --quiet 2>/dev/null  # a bigger analysis than the one on the disk
  dd if=/dev/zero of=fd/fill bs=1k 2>/dev/null
  c "$A" "analyze -o onto a full disk" nz "analysis.json" "$ys" analyze e.db -o fd/an
  (cd fd/an && md5sum -c --quiet ../../an.sums >/dev/null 2>&1) || lost "the previous analysis was changed"
  ls -a fd/an | grep -qE 'tmp|partial' && part "$(ls -a fd/an | grep -E 'tmp|partial' | head -1) left"
  c "$A" "export -o onto a full disk" nz "" "$ys" campaign export e.db -o fd/keep.csv
  [ -s fd/keep.csv ] && [ "$(cat fd/keep.csv)" != old ] && lost "keep.csv replaced by a partial export"
  ls -a fd | grep -q 'tmp-' && part "export temporary left"
  c "$A" "dump -o onto a full disk" nz "" "$ys" campaign dump e.db -o fd/e.jsonl.gz
  ls -a fd | grep -qE 'e.jsonl' && part "$(ls -a fd | grep e.jsonl | head -1) left"
  c "$A" "trial --output onto a full disk" nz "" "$ys" trial --L 3 --quiet --output fd/r.json
  ls -a fd | grep -q 'r.json' && part "$(ls -a fd | grep r.json | head -1) left"
  umount fd; mounts=()
  # report: the analysis fits, the figures do not
  mount_tmpfs "$w/fr" 160k
  c "$A" "report onto a nearly full disk" nz "" "$ys" report base.db -o fr/rep
  [ $(printf '%s\n' "$LAST_ERR" | grep -c 'error') -le 2 ] || { echo "  -> $(printf '%s\n' "$LAST_ERR" | wc -l) lines of errors" >> "$log"; unclear; }
  find fr -name '*.tmp*' | grep -q . && part "$(find fr -name '*.tmp*' | head -1) left"
  umount fr; mounts=()
  # a campaign: its store is about 700 kB
  toml big.toml "[6, 8]" "[0.08, 0.1, 0.12, 0.14, 0.2, 0.3, 0.5]" 10
  "$ys" campaign run big.toml --jobs 2 --quiet 2>/dev/null
  kb=$(( $(stat -c %s big.db) / 1024 ))
  for extra in 250 600 1500; do
    mount_tmpfs "$w/fc" "$(( kb + extra ))k"; cp big.toml fc/
    c "$A" "campaign (store $kb kB) on a $(( kb + extra )) kB disk" 0 "" "$ys" campaign run fc/big.toml --jobs 2 --quiet
    [ $LAST_OK = 1 ] && [ "$(rows fc/big.db)" != "$(rows big.db)" ] && lost "rows differ"
    umount fc; mounts=()
  done
  mount_tmpfs "$w/fc" "$(( kb / 2 ))k"; cp big.toml fc/
  c "$A" "campaign on a disk too small" 1 "disk is full" "$ys" campaign run fc/big.toml --jobs 2 --quiet
  [ "$(sqlite3 fc/big.db 'pragma integrity_check' 2>&1)" = ok ] || lost "the store is damaged"
  mount -o remount,size=$(( 4 * kb ))k "$w/fc"
  c "$A" "  ... resumed once there is room" 0 "" "$ys" campaign run fc/big.toml --jobs 2 --quiet
  [ "$(rows fc/big.db)" = "$(rows big.db)" ] || lost "resumed rows differ from an uninterrupted run"
  umount fc; mounts=()
else echo "full disk: skipped (needs root and tmpfs)" >> "$log"; fi

# --- read-only file system ------------------------------------------------------------------
A="read-only"
mkdir -p rosrc ro; cp base.db base.toml rosrc/; toml rosrc/n.toml "[3]" "[0.1]" 1
python3 -c '
import sqlite3, os, shutil, sys
shutil.copy(sys.argv[1], sys.argv[2])
c = sqlite3.connect(sys.argv[2]); c.execute("pragma wal_autocheckpoint = 0")
c.execute("delete from trials where L = 3"); c.commit(); os._exit(0)' base.db rosrc/w.db
rm -f rosrc/w.db-shm
if [ $root = 1 ] && mount --bind rosrc ro && mounts+=("$w/ro") && mount -o remount,bind,ro ro; then
  c "$A" "status" 0 "" "$ys" campaign status ro/base.db
  c "$A" "export" 0 "" "$ys" campaign export ro/base.db --format csv
  c "$A" "dump" 0 "" "$ys" campaign dump ro/base.db -o ro_dump.jsonl
  c "$A" "analyze" 0 "" "$ys" analyze ro/base.db -o ro_an
  c "$A" "estimate" 0 "" "$ys" campaign estimate ro/base.toml
  c "$A" "report" 0 "" "$ys" report ro/base.db -o ro_rep
  c "$A" "run (refused)" 2 "read-only" "$ys" campaign run ro/base.toml --quiet
  c "$A" "run creating a store (refused)" 2 "not writable" "$ys" campaign run ro/n.toml --quiet
  c "$A" "import creating a store (refused)" 2 "not writable" "$ys" campaign import ro/m.db base.jsonl
  c "$A" "analyze -o into it (refused)" 2 "ro/an" "$ys" analyze base.db -o ro/an
  c "$A" "a store with an unmerged -wal" 2 "write-ahead log" "$ys" campaign status ro/w.db
  umount ro; mounts=()
else echo "read-only: skipped (needs root and bind mounts)" >> "$log"; fi

# --- kill -9 --------------------------------------------------------------------------------
A="kill -9"
mkdir -p k1; toml k1/big.toml "[6, 8]" "[0.08, 0.1, 0.12, 0.14, 0.2, 0.3, 0.5]" 10
for at in 2 5 8; do
  "$ys" campaign run k1/big.toml --jobs 2 --quiet 2>/dev/null & pid=$!
  sleep $at; kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
  n=$(count k1/big.db)
  c "$A" "campaign --jobs 2 killed at $at s ($n rows), rerun" 0 "" "$ys" campaign run k1/big.toml --jobs 2 --quiet
  [ "$(rows k1/big.db)" = "$(rows big.db)" ] || lost "rows differ from an uninterrupted run"
  rm -f k1/big.db*
done
mkdir -p k2; toml k2/ref.toml "[16]" "[0.3]" 1 "checkpoint_every_s = 0\n"; "$ys" campaign run k2/ref.toml --quiet 2>/dev/null
toml k2/k.toml "[16]" "[0.3]" 1 "checkpoint_every_s = 0.2\n"
"$ys" campaign run k2/k.toml --jobs 1 --quiet 2>/dev/null & pid=$!
sleep 1.5; kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
c "$A" "one checkpointed trial killed, rerun" 0 "" "$ys" campaign run k2/k.toml --jobs 1 --quiet
[ "$(rows k2/k.db)" = "$(rows k2/ref.db)" ] || lost "resumed trial differs"
mkdir -p k3; toml k3/c.toml "[14]" "[0.1, 0.3]" 2
"$ys" campaign run k3/c.toml --jobs 1 --quiet 2>/dev/null & pid=$!
sleep 0.5
c "$A" "a second runner" 2 "another \`campaign run\` is writing" "$ys" campaign run k3/c.toml --jobs 1 --quiet
c "$A" "import during a run" 2 "another \`campaign run\` is writing" "$ys" campaign import k3/c.db base.jsonl
ok_import=$LAST_OK
wait $pid
[ $ok_import = 1 ] && [ "$(count k3/c.db)" != 4 ] && lost "k3/c.db has $(count k3/c.db) rows, not 4"

# --- the table ------------------------------------------------------------------------------
{
  echo "build: $("$ys" version)"
  printf '| %-15s | %5s | %5s | %7s | %5s | %9s | %7s |\n' area tried clear crashes hangs "data loss" partial
  printf '|%s|%s|%s|%s|%s|%s|%s|\n' ----------------- ------- ------- --------- ------- ----------- ---------
  T0=0; T1=0; T2=0; T3=0; T4=0; T5=0
  for a in "${AREAS[@]}"; do
    printf '| %-15s | %5s | %5s | %7s | %5s | %9s | %7s |\n' "$a" ${tried[$a]} ${clear[$a]} ${crash[$a]} ${hang[$a]} ${loss[$a]} ${partial[$a]}
    T0=$((T0 + tried[$a])); T1=$((T1 + clear[$a])); T2=$((T2 + crash[$a])); T3=$((T3 + hang[$a])); T4=$((T4 + loss[$a])); T5=$((T5 + partial[$a]))
  done
  printf '| %-15s | %5s | %5s | %7s | %5s | %9s | %7s |\n' all $T0 $T1 $T2 $T3 $T4 $T5
  echo "cases: $log"
} | tee "$out/table.md"
