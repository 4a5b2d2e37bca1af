#!/usr/bin/python3
"""Coverage of the headline estimate (issue #13): how often the reported 68 % and 95 % intervals
of `yieldscale analyze` hold the truth, on synthetic ensembles drawn from known scaling laws.

Generators (2D "shear", exponential arrest strains, censored at gamma_max):
  exact       <g>^-1 = L^(-beta/nu) G(x), log G = the paper's cubic (Eq. B1): the fitted model
  smooth      log G = a0 - c1 x/s - c2 tanh(2 x/s): smooth, not a polynomial
  correction  the exact model times (1 + c L^-omega), a correction to scaling (c = 2, omega = 1)
  correction_w05  the same with omega = 0.5 (c = 2): the headline's correction-to-scaling check
              assumes omega = 1, so it does not match this generator (an honesty check)
  exact_paired  the exact model with trial i of size L correlated across Sigma, as a campaign's
              trials are (packing (L, i) is sheared at every Sigma): a Gaussian copula with
              correlation RHO_PAIRED = 0.7 between any two Sigma of one trial (the stored
              reproductions' rank correlations between neighbouring Sigma are 0.15-0.99); the CSV
              carries the trial column, so the bootstrap can pair
with x = (Sigma - Sigma_c) L^(1/nu), Sigma_c = 0.12, nu = 1.6, beta/nu = 0.5 (not the paper's
values), L = 8, 12, 16, 24, 32, 48, ten Sigma values 0.09 .. 0.15, 150 trials per point,
gamma_max = 50. Every seed draws a fresh ensemble, writes it as CSV and runs
`yieldscale analyze data.csv` (default options: 200 bootstrap resamples of the whole procedure).

Per shape and critical value: 68 % / 95 % coverage (truth inside headline.*.interval_68 / _95),
median |error| / sigma (sigma = headline.*.err), how often any warning flagged that the model may
not describe the data ("model": true), how often the correction_to_scaling warning alone fired,
and how often there was no headline at all.

usage: coverage_study.py [--seeds 20] [--shapes exact,smooth,correction,correction_w05,exact_paired]
                         [--jobs 1] [--build build] [--out validation/results/coverage]
       coverage_study.py --from-runs A/runs.json,B/runs.json [--out OUT]
       (merge earlier runs, e.g. shapes run separately, into one OUT/runs.json and table)
       coverage_study.py --design A.db[,B.db] [--truth 0.097,1.3,0.45] [--label L] [--seeds 20]
                         [--shapes exact,smooth,correction] [--out OUT]
       (the campaign's own design: validation/design_copy.py, validation/design_coverage.py)
       coverage_study.py --write-csv data.csv [--shape exact] [--seed 1] [--trials 150]
       (one ensemble as CSV; --trials 200 gives the 12,000-trial timing input)
Writes OUT/runs.json (every run) and OUT/table.md (the table of docs/validation.md).
"""
import argparse
import concurrent.futures as cf
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

SIGMA_C, NU, BN = 0.12, 1.6, 0.5
SIZES = [8, 12, 16, 24, 32, 48]
SIGMAS = np.linspace(0.09, 0.15, 10)
TRIALS = 150
GAMMA_MAX = 50.0
TRUTH = {"sigma_c": SIGMA_C, "nu": NU, "beta_over_nu": BN}
ALL_SHAPES = ["exact", "smooth", "correction", "correction_w05",
              "exact_paired"]  # seeds 1000 s + seed, in order
RHO_PAIRED = 0.7
SPAN = max(abs(SIGMAS - SIGMA_C)) * max(SIZES) ** (1 / NU)  # largest |x| of the grid


def log_g(shape, x, L):
    u = x / SPAN
    if shape == "smooth":
        return 0.3 - 1.2 * u - 1.2 * np.tanh(2 * u)
    cubic = 0.3 - 3.0 * u + 0.5 * u ** 2 + 0.3 * u ** 3
    if shape == "correction":
        return cubic + np.log1p(2.0 / L)
    if shape == "correction_w05":
        return cubic + np.log1p(2.0 / np.sqrt(L))
    return cubic


def true_mean(shape, L, sigma):
    x = (sigma - SIGMA_C) * L ** (1 / NU)
    if shape == "exact_paired":
        shape = "exact"
    return np.exp(BN * np.log(L) - log_g(shape, x, L))


def normal_cdf(z):
    return 0.5 * (1.0 + np.vectorize(math.erf)(z / math.sqrt(2.0)))


def write_csv(path, shape, seed, trials=TRIALS):
    rng = np.random.default_rng(seed)
    paired = shape == "exact_paired"
    with open(path, "w") as f:
        f.write(f"# coverage_study.py shape={shape} seed={seed}\n")
        f.write("dim,L,sigma,gamma_ms,censored" + (",trial\n" if paired else "\n"))
        for L in SIZES:
            shared = rng.standard_normal(trials) if paired else None  # one per trial (packing)
            for s in SIGMAS:
                if paired:
                    z = math.sqrt(RHO_PAIRED) * shared + \
                        math.sqrt(1.0 - RHO_PAIRED) * rng.standard_normal(trials)
                    g = -true_mean(shape, L, s) * np.log1p(-normal_cdf(z))  # exponential marginal
                else:
                    g = rng.exponential(true_mean(shape, L, s), trials)
                for i, v in enumerate(g):
                    cens = v > GAMMA_MAX
                    f.write(f"2,{L},{s:.6f},{min(v, GAMMA_MAX):.6g},{int(cens)}"
                            + (f",{i}\n" if paired else "\n"))


def run_one(args, shape, seed):
    with tempfile.TemporaryDirectory(prefix="ys_cov_") as tmp:
        csv = os.path.join(tmp, "data.csv")
        write_csv(csv, shape, seed)
        out = os.path.join(tmp, "out")
        t0 = time.time()
        p = subprocess.run([os.path.join(args.build, "yieldscale"), "analyze", csv, "-o", out],
                           capture_output=True, text=True)
        wall = time.time() - t0
        if p.returncode != 0:
            return {"shape": shape, "seed": seed, "error": p.stderr.strip(), "wall_s": wall}
        with open(os.path.join(out, "analysis.json")) as f:
            a = json.load(f)
    fss = a["fss"][0]
    h = fss.get("headline") or {}
    rec = {"shape": shape, "seed": seed, "wall_s": wall,
           "warnings": [w["code"] for w in fss.get("warnings", [])],
           "model_warning": any(w.get("model") for w in fss.get("warnings", [])),
           "correction_warning": any(w["code"] == "correction_to_scaling"
                                     for w in fss.get("warnings", [])),
           "correction_to_scaling": h.get("correction_to_scaling"),
           "reason": h.get("reason"), "window": None}
    if h.get("window"):
        rec["window"] = [h["window"]["x_max"], h["window"]["L_min"]]
    for k in TRUTH:
        u = h.get(k)
        rec[k] = None if not u else {key: u.get(key) for key in
                                     ("value", "stat", "sys", "err", "interval_68", "interval_95")}
    return rec


def inside(iv, t):
    return iv is not None and iv[0] <= t <= iv[1]


def table(runs, shapes):
    lines = ["| shape | quantity | runs | headline | 68 % coverage | 95 % coverage | "
             "median abs(error)/sigma | model warning | model warning when 95 % misses | "
             "correction warning | correction warning when 95 % misses |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for shape in shapes:
        rs = [r for r in runs if r["shape"] == shape and "error" not in r]
        n = len(rs)
        for k in TRUTH:
            with_iv = [r for r in rs if r[k] and r[k]["interval_68"]]
            c68 = sum(inside(r[k]["interval_68"], TRUTH[k]) for r in with_iv)
            c95 = sum(inside(r[k]["interval_95"], TRUTH[k]) for r in with_iv)
            z = [abs(r[k]["value"] - TRUTH[k]) / r[k]["err"] for r in with_iv if r[k]["err"]]
            warn = sum(r["model_warning"] for r in rs)
            miss = [r for r in with_iv if not inside(r[k]["interval_95"], TRUTH[k])]
            miss_w = sum(r["model_warning"] for r in miss)
            cw = sum(bool(r.get("correction_warning")) for r in rs)
            miss_cw = sum(bool(r.get("correction_warning")) for r in miss)
            med = f"{np.median(z):.2f}" if z else "-"
            lines.append(f"| {shape} | {k} | {n} | {len(with_iv)} | {c68}/{len(with_iv)} | "
                         f"{c95}/{len(with_iv)} | {med} | {warn}/{n} | {miss_w}/{len(miss)} | "
                         f"{cw}/{n} | {miss_cw}/{len(miss)} |")
    return "\n".join(lines)


def correction_table(runs, shapes):
    """The headline window's correction-to-scaling fit (headline.correction_to_scaling) per shape:
    how often it converged (no runaway), was significant or moved a value, median c and c_err,
    and how often the corrected value +- its fit error holds the truth."""
    lines = ["| shape | runs | corrected fit converged | significant | moves | median c | "
             "median c_err | corrected value +- err holds the truth (Sigma_c, nu, beta/nu) |",
             "|---|---|---|---|---|---|---|---|"]
    for shape in shapes:
        rs = [r for r in runs if r["shape"] == shape and "error" not in r]
        ok = [r["correction_to_scaling"] for r in rs
              if r.get("correction_to_scaling") and r["correction_to_scaling"].get("converged")]
        sig = sum(bool(c.get("significant")) for c in ok)
        mov = sum(bool(c.get("moves")) for c in ok)
        med_c = f"{np.median([c['c'] for c in ok]):.2f}" if ok else "-"
        med_e = f"{np.median([c['c_err'] for c in ok]):.2f}" if ok else "-"
        held = [sum(abs(c[k]["value"] - TRUTH[k]) <= c[k]["err"] for c in ok) for k in TRUTH]
        lines.append(f"| {shape} | {len(rs)} | {len(ok)}/{len(rs)} | {sig} | {mov} | {med_c} | "
                     f"{med_e} | " + ", ".join(f"{h}/{len(ok)}" for h in held) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--shapes", default="exact,smooth,correction")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="validation/results/coverage")
    ap.add_argument("--write-csv", metavar="PATH",
                    help="only write one ensemble as CSV (--shape, --seed, --trials) and stop")
    ap.add_argument("--shape", default="exact")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--trials", type=int, default=TRIALS)
    ap.add_argument("--design", metavar="DB[,DB...]",
                    help="copy these stores' design (sizes, stresses, trials, cap, each size's spread "
                         "and correlation; design_copy.py) and measure the coverage there")
    ap.add_argument("--truth", default="0.097,1.3,0.45",
                    help="with --design: Sigma_c,nu,beta/nu of the synthetic law (not the paper's)")
    ap.add_argument("--label", default="", help="with --design: the table's heading")
    ap.add_argument("--from-runs", metavar="A,B",
                    help="merge these runs.json files into OUT (no new runs) and write the table")
    args = ap.parse_args()
    if args.design:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import design_coverage
        if args.out == "validation/results/coverage":
            args.out = "validation/results/design_coverage"
        return design_coverage.main(args)
    if args.write_csv:
        write_csv(args.write_csv, args.shape, args.seed, args.trials)
        return 0
    os.makedirs(args.out, exist_ok=True)
    if args.from_runs:
        runs = []
        for path in args.from_runs.split(","):
            with open(path) as f:
                runs += json.load(f)
        shapes = [s for s in ALL_SHAPES if any(r["shape"] == s for r in runs)]
        runs.sort(key=lambda r: (ALL_SHAPES.index(r["shape"]), r["seed"]))
        with open(os.path.join(args.out, "runs.json"), "w") as f:
            json.dump(runs, f, indent=1)
        t = table(runs, shapes) + "\n\n" + correction_table(runs, shapes)
        with open(os.path.join(args.out, "table.md"), "w") as f:
            f.write(t + "\n")
        print(t)
        return 0
    shapes = args.shapes.split(",")
    jobs = [(s, 1000 * (i + 1) + seed) for i, s in enumerate(ALL_SHAPES)
            if s in shapes for seed in range(args.first_seed, args.first_seed + args.seeds)]
    runs = []
    t0 = time.time()
    with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
        for r in ex.map(lambda j: run_one(args, *j), jobs):
            runs.append(r)
            print(f"{r['shape']} seed {r['seed']}: {r.get('sigma_c')} warnings {r.get('warnings')} "
                  f"({r['wall_s']:.1f} s)", file=sys.stderr, flush=True)
    with open(os.path.join(args.out, "runs.json"), "w") as f:
        json.dump(runs, f, indent=1)
    t = table(runs, shapes) + "\n\n" + correction_table(runs, shapes)
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(t + "\n")
    print(t)
    print(f"{len(runs)} runs in {time.time() - t0:.0f} s", file=sys.stderr)
    return 1 if any("error" in r for r in runs) else 0


if __name__ == "__main__":
    sys.exit(main())
