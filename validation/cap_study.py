#!/usr/bin/python3
"""What the censoring cap gamma_max does to the estimates (issue #14, docs/validation.md
"Robustness: the cap"), computed exactly from a campaign dump run at a larger cap.

A trial is deterministic and censoring only stops it: a trial that reached MS at gamma_ms < c
is the same at any cap c' > gamma_ms, and one with gamma_ms >= c would have been stopped at c,
censored. So a dump at gamma_max = 10 gives every smaller cap's ensemble exactly (up to the
last step's strain increment). Per (L, Sigma) and cap: the censored fraction, the exponential
MLE mean (sum of strains over the number of MS trials), the Kaplan-Meier median and restricted
mean, and the fraction of the shear stage's steps the cap would have saved (estimated: a
censored trial's steps scaled by c/gamma_ms, uniform strain rate). Then every cap's ensemble is
analysed by `yieldscale analyze data.csv` and its headline (or the reason there is none) shown.

    validation/cap_study.py results/repro-2d/trials.jsonl.gz [--caps 0.1,0.3,1,3,10]
        [--ys build/yieldscale] [--out validation/results/cap_study_repro-2d]
"""
import argparse
import gzip
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from robustness_study import km  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("dump")
    ap.add_argument("--caps", default="0.1,0.3,1,3,10")
    ap.add_argument("--ys", default="build/yieldscale")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    caps = [float(c) for c in a.caps.split(",")]
    name = os.path.basename(os.path.dirname(os.path.abspath(a.dump)))
    out = a.out or f"validation/results/cap_study_{name}"
    os.makedirs(out, exist_ok=True)
    with gzip.open(a.dump, "rt") as f:
        header = json.loads(f.readline())
        rows = [json.loads(line) for line in f]
    run_cap = header["config"]["gamma_max"]
    if max(caps) > run_cap:
        sys.exit(f"cap_study: caps above the run's gamma_max = {run_cap} cannot be computed from it")
    trials = []
    for r in rows:
        p = r["params"]
        if r["status"] == "failed":
            continue
        trials.append((p["dim"], p["L"], p["sigma"], r["gamma_ms"], r["censored"], r["shear"]["steps"]))
    points = sorted({(t[1], t[2]) for t in trials})
    dim = trials[0][0]
    lines = [f"# The cap at {name} ({len(trials)} trials run at gamma_max = {run_cap:g}; "
             f"`validation/cap_study.py {a.dump}`)", "",
             "Per point: censored fraction / MLE mean / KM median at each cap; steps saved: the "
             "fraction of all shear steps a cap would have saved.", ""]
    lines.append("| L | Sigma | " + " | ".join(f"cap {c:g}: cens / MLE / KM med" for c in caps) + " |")
    lines.append("|---|---|" + "---|" * len(caps))
    saved = {c: [0.0, 0.0] for c in caps}
    csv_rows = {c: [] for c in caps}
    for L, s in points:
        tt = [t for t in trials if t[1] == L and t[2] == s]
        cells = []
        for c in caps:
            g = [min(t[3], c) for t in tt]
            cens = [t[4] or t[3] >= c for t in tt]
            n_ms = sum(not x for x in cens)
            mle = sum(g) / n_ms if n_ms else float("inf")
            med, _ = km(g, cens)
            cells.append(f"{sum(cens) / len(tt):.2f} / {mle:.4g} / {med:.4g}")
            for t, gi, ci in zip(tt, g, cens):
                steps_c = t[5] * (c / t[3]) if (ci and t[3] > 0) else t[5]
                saved[c][0] += t[5] - min(steps_c, t[5])
                saved[c][1] += t[5]
                csv_rows[c].append(f"{dim},{L},{s!r},{gi!r},{int(ci)}")
        lines.append(f"| {L} | {s:g} | " + " | ".join(cells) + " |")
    lines += ["", "| cap | shear steps saved | headline Sigma_c | nu | beta/nu | or why none |",
              "|---|---|---|---|---|---|"]
    summary = {}
    for c in caps:
        csv = os.path.join(out, f"cap_{c:g}.csv")
        with open(csv, "w") as f:
            f.write("dim,L,sigma,gamma_ms,censored\n" + "\n".join(csv_rows[c]) + "\n")
        adir = os.path.join(out, f"analysis_cap_{c:g}")
        p = subprocess.run([a.ys, "analyze", csv, "-o", adir], capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"cap_study: analyze {csv} failed: {p.stderr.strip()}")
        an = json.load(open(os.path.join(adir, "analysis.json")))
        h = an["fss"][0]["headline"]

        def q(k):
            v = h.get(k)
            if not v or v.get("value") is None:
                return "–"
            return f"{v['value']:.4g} ± {v['err']:.2g}" if v.get("err") is not None else f"{v['value']:.4g}"
        frac = saved[c][0] / saved[c][1] if saved[c][1] else 0.0
        lines.append(f"| {c:g} | {100 * frac:.0f} % | {q('sigma_c')} | {q('nu')} | {q('beta_over_nu')} | "
                     f"{h.get('reason') or ''} |")
        summary[f"{c:g}"] = {"steps_saved": frac, "headline": h}
        os.remove(csv)
        shutil.rmtree(adir)
    md = "\n".join(lines)
    print(md)
    open(os.path.join(out, "table.md"), "w").write(md + "\n")
    json.dump(summary, open(os.path.join(out, "summary.json"), "w"), indent=1)


if __name__ == "__main__":
    main()
