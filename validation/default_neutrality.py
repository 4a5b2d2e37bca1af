#!/usr/bin/env python3
"""Default keys give bitwise the results of another build: trials (2D, 3D, riverbed, another
seed) and campaign rows, compared as parsed JSON without the wall-clock fields, the version and
keys the older build lacks (shortest-repr floats: equal parsed doubles are equal bits).
usage: validation/default_neutrality.py OLD_BINARY NEW_BINARY"""
import json, os, subprocess, sys, tempfile

SKIP = {"wall_s", "version", "max_steps", "max_wall_s"}


def strip(j):
    if isinstance(j, dict):
        return {k: strip(v) for k, v in j.items() if k not in SKIP}
    if isinstance(j, list):
        return [strip(v) for v in j]
    return j


def trial(b, args):
    out = subprocess.run([b, "trial", "--quiet"] + args, capture_output=True, text=True, check=True)
    return strip(json.loads(out.stdout))


def campaign_rows(b, d, name):
    toml = os.path.join(d, name + ".toml")
    with open(toml, "w") as f:
        f.write('dim = 2\nL = [3, 4]\nsigma = [0.1, 0.3, 0.5]\ntrials = 2\nseed = 7\nf_tol = 1e-4\n'
                'gamma_max = 1.0\n')
    subprocess.run([b, "campaign", "run", toml, "--jobs", "2", "--quiet"], check=True,
                   capture_output=True)
    # The stored results as the build's own `campaign dump` writes them (plain JSON lines, sorted
    # by L, Sigma, trial; line 1 the header), not read from the database's tables.
    dump = os.path.join(d, name + ".jsonl")
    subprocess.run([b, "campaign", "dump", os.path.join(d, name + ".db"), "-o", dump], check=True,
                   capture_output=True)
    with open(dump, encoding="utf-8") as f:
        lines = f.read().splitlines()[1:]
    return [json.dumps(strip(json.loads(r)), sort_keys=True) for r in lines if r]


def main():
    old, new = sys.argv[1], sys.argv[2]
    ok = True
    for args in (["--L", "10", "--sigma", "0.1"],
                 ["--dim", "3", "--L", "5", "--sigma", "0.2", "--f_tol", "1e-4"],
                 ["--geometry", "riverbed", "--L", "12", "--sigma", "0.5"],
                 ["--L", "8", "--sigma", "0.6", "--seed", "3", "--trial", "2"]):
        a, b = trial(old, args), trial(new, args)
        same = json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)
        ok &= same
        print(" ".join(args), "->", "bitwise equal" if same else "DIFFER", a["status"], a.get("gamma_ms", a.get("delta_ms")))
    with tempfile.TemporaryDirectory() as d:
        a, b = campaign_rows(old, d, "old"), campaign_rows(new, d, "new")
        ok &= a == b
        print(f"campaign rows ({len(a)}):", "bitwise equal" if a == b else "DIFFER")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
