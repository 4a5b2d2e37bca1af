#!/usr/bin/python3
"""What moves the riverbed's Sigma'_c? (issue #14; docs/validation.md "Riverbed: what moves
Sigma'_c"). Compares campaign dumps of the riverbed_causes campaigns against the first (the
reference, base.toml) at the same (L, Sigma') points.

    validation/riverbed_causes.py REF.jsonl.gz VARIANT.jsonl.gz [...] [--out PREFIX]

Per point and campaign: n, censored at the cap, the exponential MLE mean <delta_ms> (sum of the
displacements, censored ones at the cap, over the number of beds that stopped) and its standard
error (the analysis's robust error, validation/mle_errors.py; `sem_fisher` in the JSON is
MLE / sqrt(stopped)), and the ratio to the reference. Where two campaigns share their
packings (same trial, same sedimented bed), the paired column counts in how many trials the
variant's bed moved farther.

The shift factor s of a variant: the reference's log <delta_ms>(Sigma') interpolated linearly in
Sigma' between its grid values, s such that <delta>_variant(Sigma') = <delta>_ref(s Sigma'), found
per point (bisection) where the variant's mean lies inside the reference's range at that L. A
variant that only rescales the applied stress (s constant) moves the critical point to
Sigma'_c,ref / s. Writes PREFIX.md and PREFIX.json (default
validation/results/riverbed_causes/summary.{md,json}; the dumps beside it).
"""
import argparse
import gzip
import json
import math
import os

from mle_errors import sem_mle_fisher, sem_mle_robust


def load(path):
    with gzip.open(path, "rt") as f:
        header = json.loads(f.readline())
        rows = [json.loads(line) for line in f]
    pts = {}
    for r in rows:
        if r["status"] == "failed":
            continue
        p = r["params"]
        d = r.get("delta_ms", r.get("gamma_ms"))
        pts.setdefault((p["L"], round(p["sigma"], 6)), {})[p["trial"]] = (d, r["censored"])
    return header, pts


def mle(trials):
    vals = list(trials.values())
    stopped = sum(1 for _, c in vals if not c)
    total = sum(d for d, _ in vals)
    m = total / stopped if stopped else float("inf")
    g, cens = [d for d, _ in vals], [c for _, c in vals]
    return {"n": len(vals), "censored": len(vals) - stopped, "mean": m,
            "sem": sem_mle_robust(g, cens, m) if stopped else float("inf"),
            "sem_fisher": sem_mle_fisher(m, stopped) if stopped else float("inf")}


def shift(ref_curve, sigma, value):
    """s with log-interpolated ref(s sigma) = value, or None outside the reference's range."""
    xs = sorted(ref_curve)
    ys = [math.log(ref_curve[x]) for x in xs]
    v = math.log(value)
    for i in range(len(xs) - 1):
        lo, hi = sorted((ys[i], ys[i + 1]))
        if lo <= v <= hi and ys[i] != ys[i + 1]:
            x = xs[i] + (v - ys[i]) * (xs[i + 1] - xs[i]) / (ys[i + 1] - ys[i])
            return x / sigma
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("dumps", nargs="+")
    ap.add_argument("--out", default="validation/results/riverbed_causes/summary")
    ap.add_argument("--min-trials", type=int, default=10,
                    help="points with fewer beds are left out (default 10)")
    a = ap.parse_args()
    runs = []
    for path in a.dumps:
        h, pts = load(path)
        keys = {k: h["config"].get(k) for k in ("fluid_origin", "drag_scaling", "fluid_height",
                                                  "gamma_max", "bottom_wall")}
        runs.append({"name": h["name"], "path": path, "keys": keys, "pts": pts,
                     "packings": h["config"].get("drag_scaling")})
    ref = runs[0]
    # The reference's points with enough beds (a store can keep a few rows of an older grid).
    points = sorted(k for k, v in ref["pts"].items() if len(v) >= a.min_trials)
    out = {"reference": ref["name"], "runs": [], "points": []}
    lines = ["# The riverbed's Sigma'_c: what moves it (`validation/riverbed_causes.py`)", "",
             f"Reference: `{ref['name']}` ({ref['path']}). <delta_ms>: exponential MLE (units D), "
             f"censored beds at the cap {ref['keys']['gamma_max']:g} D; (c/n) censored of n. "
             "Ratio: variant / reference. Paired: beds (same trial and packing) that moved "
             "farther in the variant, where the packings are the same.", ""]
    hdr = "| L | Sigma' | " + " | ".join(r["name"] for r in runs) + " | " + \
        " | ".join(f"ratio, paired, s: {r['name']}" for r in runs[1:]) + " |"
    lines += [hdr, "|---|---|" + "---|" * (2 * len(runs) - 1)]
    shifts = {r["name"]: [] for r in runs[1:]}
    for L, s in points:
        row = {"L": L, "sigma": s}
        cells = []
        stats = [mle(r["pts"][(L, s)]) if len(r["pts"].get((L, s), {})) >= a.min_trials
                 else None for r in runs]
        for r, st in zip(runs, stats):
            row[r["name"]] = st
            cells.append("-" if st is None else
                         f"all {st['n']} at the cap" if not math.isfinite(st["mean"]) else
                         f"{st['mean']:.3g} +- {st['sem']:.2g} ({st['censored']}/{st['n']})")
        curve = {ss: mle(ref["pts"][(LL, ss)])["mean"] for LL, ss in points if LL == L}
        for r, st in zip(runs[1:], stats[1:]):
            if st is None:
                cells.append("-")
                continue
            ratio = st["mean"] / stats[0]["mean"] if math.isfinite(st["mean"]) else float("inf")
            same = r["packings"] == ref["packings"]
            paired = None
            if same:
                a_, b_ = ref["pts"][(L, s)], r["pts"][(L, s)]
                common = sorted(set(a_) & set(b_))
                paired = [sum(1 for t in common if b_[t][0] > a_[t][0]), len(common)]
            sh = shift(curve, s, st["mean"]) if math.isfinite(st["mean"]) else None
            if sh is not None:
                shifts[r["name"]].append(sh)
            row[r["name"] + "_vs_ref"] = {"ratio": ratio, "paired_farther": paired, "shift": sh}
            ratio_s = f"{ratio:.2f}" if math.isfinite(ratio) else "-"
            paired_s = "%d/%d" % tuple(paired) if paired else "-"
            cells.append(f"{ratio_s}, {paired_s}, {'%.3f' % sh if sh else '-'}")
        out["points"].append(row)
        lines.append(f"| {L} | {s:g} | " + " | ".join(cells) + " |")
    lines += ["", "Shift factor s per variant (the mean of the per-point values; "
              "Sigma'_c moves to Sigma'_c,ref / s if the variant only rescales the stress):", ""]
    for r in runs[1:]:
        v = shifts[r["name"]]
        if v:
            m = sum(v) / len(v)
            sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
            lines.append(f"- `{r['name']}` ({', '.join(f'{k} = {x}' for k, x in r['keys'].items() if x != ref['keys'].get(k))}):"
                         f" s = {m:.3f} (sd {sd:.3f} over {len(v)} points); 0.352 / s = {0.352 / m:.3f}")
            out["runs"].append({"name": r["name"], "keys": r["keys"], "shift_mean": m,
                                "shift_sd": sd, "n_points": len(v)})
        else:
            lines.append(f"- `{r['name']}`: no point inside the reference's range")
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(a.out + ".json", "w") as f:
        json.dump(out, f, indent=1, default=str)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
