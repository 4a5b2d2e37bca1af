#!/usr/bin/python3
"""The per-size systematics table of a study (issue #34 item 2; issue #37 for the wall-free cell).

Reads a study's committed dumps (gzip JSONL, `campaign dump`) and writes, per size L:
  - trials (MS / all) and packings;
  - the inertial number of the shear stage: the mean over trials of its time average, the median
    of its peak (the start, when tau is switched on), and the fraction of trials whose time
    average (and whose peak) exceeds the paper's 1e-4;
  - the geometry: the wall and plate spacing used (L / lattice count; none in the wall-free
    cell) and the mean height of the MS packings (plate height, or the cell's height);
  - phi_ms of the preparation's MS packings (mean +- sem) and the volume it is measured over.

  results/systematics.py FOLDER [FOLDER ...] [--out FILE.md]
"""
import argparse
import glob
import gzip
import json
import math
import os
import sys
from collections import defaultdict

import numpy as np

from mdout import emit


def dumps(folder):
    files = sorted(glob.glob(os.path.join(folder, "*.jsonl.gz")))
    if not files:
        sys.exit(f"systematics: no dump (*.jsonl.gz) in {folder}")
    return files


def lattice_spacing(L, s):
    n = max(1, math.ceil(L / s - 1e-9))
    return L / n


def read(folders):
    by_L = defaultdict(list)
    geometry = None
    for folder in folders:
        for path in dumps(folder):
            with gzip.open(path, "rt") as f:
                head = json.loads(f.readline())
                cfg = head.get("config", {})
                geometry = geometry or cfg.get("geometry", "shear")
                for line in f:
                    r = json.loads(line)
                    p = r["params"]
                    by_L[p["L"]].append((r, cfg))
    return geometry, by_L


def row(L, rows, geometry):
    res = [r for r, _ in rows]
    cfg = rows[0][1]
    ms = [r for r in res if r.get("status") == "ms"]
    sh = [r.get("shear", {}) for r in res if r.get("shear", {}).get("steps", 0) > 0]
    mean_I = np.array([s.get("mean_inertial", np.nan) for s in sh])
    max_I = np.array([s.get("max_inertial", np.nan) for s in sh])
    packings = {}
    for r in res:
        mi = r.get("micro_initial")
        if mi:
            packings[r["params"]["trial"]] = (mi.get("phi_ms"), mi.get("H"))
    phi = np.array([v[0] for v in packings.values() if v[0] is not None])
    H = np.array([v[1] for v in packings.values() if v[1] is not None])
    if geometry == "periodic_shear":
        spacing = "none (no wall, no plate)"
        volume = "the whole cell, L^(d-1) H"
    else:
        ws = cfg.get("wall_spacing", 1.0) or 1.0
        ps = cfg.get("plate_spacing", 1.0) or 1.0
        spacing = f"{lattice_spacing(L, ws):.3f} / {lattice_spacing(L, ps):.3f}"
        volume = "L^(d-1) H between wall and plate centres"
    sem = phi.std(ddof=1) / math.sqrt(len(phi)) if len(phi) > 1 else float("nan")
    return (f"| {L} | {len(ms)} / {len(res)} | {len(packings)} | {np.nanmean(mean_I):.2e} | "
            f"{np.nanmedian(max_I):.2e} | {np.mean(mean_I > 1e-4):.0%} / {np.mean(max_I > 1e-4):.0%} | "
            f"{spacing} | {H.mean():.3f} | {phi.mean():.4f} +- {sem:.4f} | {volume} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folders", nargs="+")
    ap.add_argument("--out")
    a = ap.parse_args()
    geometry, by_L = read(a.folders)
    lines = [f"Systematics per size: {', '.join(a.folders)} (geometry {geometry}; "
             "results/systematics.py)", "",
             "| L | MS / trials | packings | <I> (time average, mean) | I peak (median) | "
             "trials with <I> / peak > 1e-4 | wall / plate spacing | height | phi_ms | over |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    lines += [row(L, by_L[L], geometry) for L in sorted(by_L)]
    emit("\n".join(lines) + "\n", a.out)


if __name__ == "__main__":
    main()
