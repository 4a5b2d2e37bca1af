#!/usr/bin/python3
"""The spread of a size's mean curve between two independent packing sets (issue #34 item 2).

Two studies of the same grid with different seeds (every packing independent): per (L, Sigma),
<gamma_ms> +- sem in each and the z of their difference; per L the mean over Sigma of that z and
the chi2 of the z's (one dof a point if the sets agree within their standard errors; a size's
curve moving as one shows as z's of one sign); and per seed the ratio <g>(L2)/<g>(L1) of
consecutive sizes at each Sigma, the quantity the 2D L = 14 anomaly was seen in. MS trials only
(the 2D window points have no censored trial).

  results/seed_spread.py FOLDER_A[,FOLDER...] FOLDER_B[,FOLDER...] [--out FILE.md]
"""
import argparse
import glob
import gzip
import json
import math
import os
from collections import defaultdict

import numpy as np

from mdout import emit


def read(folders):
    g = defaultdict(list)
    seed = None
    paths = [p for folder in folders.split(",") for p in glob.glob(os.path.join(folder, "*.jsonl.gz"))]
    for path in sorted(paths):
        with gzip.open(path, "rt") as f:
            head = json.loads(f.readline())
            seed = head.get("config", {}).get("seed", seed)
            for line in f:
                r = json.loads(line)
                if r.get("status") == "ms":
                    g[(r["params"]["L"], r["params"]["sigma"])].append(r["gamma_ms"])
    return seed, {k: np.array(v) for k, v in g.items()}


def ms(x):
    return x.mean(), x.std(ddof=1) / math.sqrt(len(x))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--out")
    a = ap.parse_args()
    (sa, A), (sb, B) = read(a.a), read(a.b)
    keys = sorted(set(A) & set(B))
    lines = [f"# `{a.b}` (B, seed {sb}) against `{a.a}` (A, seed {sa}), independent packings", "",
             "| point | n | <g> seed A | <g> seed B | B/A | z |", "|---|---|---|---|---|---|"]
    zs = defaultdict(list)
    for k in keys:
        (ma, ea), (mb, eb) = ms(A[k]), ms(B[k])
        z = (mb - ma) / math.hypot(ea, eb)
        zs[k[0]].append(z)
        lines.append(f"| L = {k[0]}, Sigma = {k[1]:g} | {len(A[k])} / {len(B[k])} | {ma:.4g} +- {ea:.2g} "
                     f"| {mb:.4g} +- {eb:.2g} | {mb / ma:.3f} | {z:+.2f} |")
    lines += ["", "| L | points | mean z | chi2 of the z's (dof = points) |", "|---|---|---|---|"]
    for L in sorted(zs):
        z = np.array(zs[L])
        lines.append(f"| {L} | {len(z)} | {z.mean():+.2f} | {np.sum(z * z):.1f} |")
    Ls = sorted({k[0] for k in keys})
    lines += ["", "Ratio of consecutive sizes, <g>(L2)/<g>(L1), per seed:", "",
              "| Sigma | " + " | ".join(f"{x}->{y} seed A | {x}->{y} seed B" for x, y in zip(Ls, Ls[1:])) + " |",
              "|---|" + "---|---|" * (len(Ls) - 1)]
    for s in sorted({k[1] for k in keys}):
        cells = []
        for x, y in zip(Ls, Ls[1:]):
            for D in (A, B):
                cells.append(f"{D[(y, s)].mean() / D[(x, s)].mean():.3f}" if (x, s) in D and (y, s) in D else "-")
        lines.append(f"| {s:g} | " + " | ".join(cells) + " |")
    emit("\n".join(lines) + "\n", a.out)


if __name__ == "__main__":
    main()
