#!/usr/bin/python3
"""How the headline depends on the correlation the fits assume: `yieldscale analyze` with
`--covariance paired:SCALE` for SCALE = 0 (independent points) .. 1 (the estimated correlation,
the default), printed as the Markdown table of docs/reproduction.md.

usage: covariance_scale.py DB [DB ...] [--build build] [--scales 0,0.5,0.8,0.95,1]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def fmt(q):
    if not q or q.get("value") is None:
        return "-"
    v, e = q["value"], q.get("err")
    return f"{v:.3g} +- {e:.2g}" if e is not None else f"{v:.3g} (no error)"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dbs", nargs="+")
    ap.add_argument("--build", default="build")
    ap.add_argument("--scales", default="0,0.5,0.8,0.95,1")
    a = ap.parse_args()
    ys = os.path.join(a.build, "yieldscale")
    print("| correlation scale | window (X_max, L_min, points, chi2/n) | Sigma_c | nu | beta/nu "
          "| bootstrap headlines |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for s in a.scales.split(","):
            out = os.path.join(tmp, s)
            p = subprocess.run([ys, "analyze", *a.dbs, "-o", out, "--covariance", f"paired:{s}"],
                               capture_output=True, text=True)
            if p.returncode != 0:
                sys.exit(p.stderr)
            f = json.load(open(os.path.join(out, "analysis.json")))["fss"][0]
            h = f["headline"]
            w = h.get("window") or {}
            win = (f"{w['x_max']}, {w['L_min']}, {w['n_points']}, {w['chi2_per_n']:.2f}"
                   if w else "none")
            print(f"| {s} | {win} | {fmt(h.get('sigma_c'))} | {fmt(h.get('nu'))} | "
                  f"{fmt(h.get('beta_over_nu'))} | {f['bootstrap']['n_ok']}/"
                  f"{f['bootstrap']['n_resamples']} |")


if __name__ == "__main__":
    main()
