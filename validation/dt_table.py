#!/usr/bin/python3
"""The dt table of issue #34: two stores of one campaign grid run at two time steps (the same seed,
so each (L, trial) packing is prepared from the same start), compared trial by trial.

Per (L, Sigma) point present in both: the trials in both stores, how many end at the same
gamma_ms (relative difference below 1e-6), the mean ratio <g>_B / <g>_A, and the paired z of the
difference (mean of g_B - g_A over its standard error); per L the same pooled over Sigma.

usage: dt_table.py A.db B.db [--build build] [--out table.md]
       (A, B: `campaign export --format csv` is run on each; e.g. results/repro-2d/repro-2d.db at
       dt_frac 0.05 and results/repro-2d-dt01/repro-2d-dt01.db at 0.1)
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np
import pandas as pd


def export(ys, db):
    with tempfile.TemporaryDirectory(prefix="ys_dt_") as tmp:
        out = os.path.join(tmp, "t.csv")
        p = subprocess.run([ys, "campaign", "export", db, "--format", "csv", "-o", out],
                           capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"dt_table: campaign export {db} failed: {p.stderr.strip()}")
        df = pd.read_csv(out)
    return df[df["status"].isin(["ms", "censored"])]


def row(label, m):
    d = m["g_b"] - m["g_a"]
    same = int((np.abs(d) <= 1e-6 * np.maximum(m["g_a"].abs(), 1e-300)).sum())
    se = d.std(ddof=1) / np.sqrt(len(d)) if len(d) > 1 else float("nan")
    z = d.mean() / se if se > 0 else float("nan")
    ratio = m["g_b"].mean() / m["g_a"].mean()
    return (f"| {label} | {len(m)} | {same} ({100 * same / len(m):.0f} %) | {m['g_a'].mean():.4g} | "
            f"{m['g_b'].mean():.4g} | {ratio:.3f} | {z:+.2f} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--build", default="build")
    ap.add_argument("--out")
    args = ap.parse_args()
    ys = os.path.join(args.build, "yieldscale")
    a, b = export(ys, args.a), export(ys, args.b)
    dta, dtb = a["dt_frac"].iloc[0], b["dt_frac"].iloc[0]
    key = ["L", "sigma", "trial"]
    m = a[key + ["gamma_ms"]].merge(b[key + ["gamma_ms"]], on=key, suffixes=("_a", "_b"))
    m = m.rename(columns={"gamma_ms_a": "g_a", "gamma_ms_b": "g_b"})
    lines = [f"dt table: A = {args.a} (dt_frac {dta}), B = {args.b} (dt_frac {dtb}); trials paired "
             "by (L, Sigma, trial)", "",
             "| point | paired trials | same gamma_ms | <g> A | <g> B | ratio B/A | paired z |",
             "|---|---|---|---|---|---|---|"]
    for (L, s), g in m.groupby(["L", "sigma"]):
        lines.append(row(f"L = {L}, Sigma = {s:g}", g))
    for L, g in m.groupby("L"):
        lines.append(row(f"**L = {L}, all Sigma**", g))
    text = "\n".join(lines)
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
