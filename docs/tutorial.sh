#!/bin/bash
# Runs docs/tutorial.md end to end: every ```sh block with bash and every ```python block with
# /usr/bin/python3, in the order of the page, in a fresh folder that sees the build, plots/ and
# examples/ where the page expects them (./build, ./plots, ./examples); then checks what the
# commands made. Fails at the first command that fails. CTest: validation.tutorial (label
# validation: a few minutes, not in the fast suite).
#   docs/tutorial.sh [BUILD_DIR [WORK_DIR]]     (defaults: build, a temporary folder)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
work=${2:-}
if [ -z "$work" ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$work"
work=$(cd "$work" && pwd)
rm -rf "$work/tut"
ln -sfn "$build" "$work/build"
ln -sfn "$root/plots" "$work/plots"
ln -sfn "$root/examples" "$work/examples"
cd "$work"
t0=$(date +%s)

# The blocks of the page, in order: blocks/NNN.sh or blocks/NNN.py.
rm -rf blocks && mkdir blocks
/usr/bin/python3 - "$here/tutorial.md" blocks <<'PY'
import pathlib, re, sys
text = pathlib.Path(sys.argv[1]).read_text()
blocks = re.findall(r"^```(sh|python)\n(.*?)^```$", text, flags=re.S | re.M)
assert blocks, "no ```sh or ```python block in the tutorial"
for i, (lang, body) in enumerate(blocks):
    ext = "sh" if lang == "sh" else "py"
    pathlib.Path(sys.argv[2], f"{i:03d}.{ext}").write_text(body)
print(f"tutorial: {len(blocks)} blocks", file=sys.stderr)
PY
for b in blocks/*; do
  echo "--- tutorial block $(basename "$b"):" >&2
  sed 's/^/    /' "$b" >&2
  case $b in
    *.sh) bash -euo pipefail "$b" 2> >(tee -a tut_stderr.log >&2) ;;
    *.py) /usr/bin/python3 "$b" ;;
  esac
done

# What the commands made.
fail() { echo "tutorial: FAIL: $*" >&2; exit 1; }
/usr/bin/python3 - <<'PY' || fail "the outputs are not what the tutorial says"
import csv, glob, json
r = json.load(open("tut/trial.json"))
assert r["status"] == "ms" and r["gamma_ms"] > 0, r["status"]
rows = {x["step"]: x for x in csv.DictReader(open("tut/thermo.csv"))}
frames = open(glob.glob("tut/snaps/*_trajectory.extxyz")[0]).read().count("Properties=")
assert frames == r["shear"]["steps"] // 1000, (frames, r["shear"]["steps"])
assert json.load(open("tut/trial_from_snapshot.json"))["status"] in ("ms", "censored")
a = json.load(open("tut/analysis/analysis.json"))
assert len(a["points"]) == 52 and sum(p["n"] for p in a["points"]) == 832, len(a["points"])
h = a["fss"][0]["headline"]
sc = h.get("sigma_c")
assert isinstance(sc, dict), f"no headline: {h.get('reason')}"
# An interval of Sigma_c: the measured one if the procedure backs it, else the profile
# likelihood's on the headline window (docs/tutorial.md says which this campaign gives).
iv = sc.get("interval_68") or sc.get("profile_interval_68")
assert iv and sc.get("status") in ("measured", "interval", "bounded", "not determined"), sc
lo, hi = iv
assert lo < sc["value"] < hi and not any(sc.get("profile_open_68") or []), sc
assert h.get("hint") or sc["status"] == "measured", "no hint of what to add"
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k not in ("source", "path")}
    return [strip(v) for v in o] if isinstance(o, list) else o
d = json.load(open("tut/analysis_from_dump/analysis.json"))
assert strip(d) == strip(a), "the dump's analysis differs from the database's"
c = json.load(open("tut/analysis_csv/analysis.json"))
assert len(c["points"]) == 52, len(c["points"])
for f in ("tut/thermo.png", "tut/report/index.html", "tut/mean_vs_sigma.png"):
    assert open(f, "rb").read(4), f
print(f"tutorial: Sigma_c = {sc['value']:.4g} ({sc['status']}), 68 % [{lo:.4g}, {hi:.4g}]")
PY
grep -q 'headline: Sigma_c .*68 % \[' tut_stderr.log || fail "analyze printed no headline interval"
if grep -q $'\r' tut_stderr.log; then fail "a carriage return in the tutorial's stderr (a log)"; fi
echo "tutorial: every command ran, outputs checked, $(( $(date +%s) - t0 )) s" >&2
