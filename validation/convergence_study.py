#!/usr/bin/python3
"""Convergence study of docs/protocol.md: ensemble mean gamma_ms (with standard error) for one 2D
(Sigma, L) near Sigma_c at f_tol = 1e-5 .. 1e-8 and at dt and dt/2.

    validation/convergence_study.py [--ys build/yieldscale] [--trials 60] [--jobs 2]
    validation/convergence_study.py --rerender validation/results/convergence_2d_L10_S0.1.json

Prints a markdown table and writes it with the raw results to --out (default
validation/results/convergence_<dim>d_L<L>_S<sigma>.{md,json}). --rerender FILE.json recomputes
the table from the raw results stored there (nothing runs; the header line is kept from the .md
beside it), e.g. after a change of the error estimate. Trials are independent, so they
run in parallel with --jobs; each setting uses the same trial indices (packings differ between
settings because the preparation's MS tolerance and dt differ too: compare ensembles, not trials).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

from mle_errors import sem_mle_fisher, sem_mle_robust
from progress import Progress


def run_one(ys, dim, L, sigma, trial, f_tol, dt_frac, seed):
    cmd = [ys, "trial", "--quiet", "--dim", str(dim), "--L", str(L), "--sigma", str(sigma),
           "--trial", str(trial), "--f_tol", repr(f_tol), "--dt_frac", repr(dt_frac),
           "--seed", str(seed)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)} failed: {out.stderr.strip()}")
    return json.loads(out.stdout)


def summarize(results):
    ok = [r for r in results if r["status"] != "failed"]
    g = [r["gamma_ms"] for r in ok]
    cens = [r["status"] == "censored" for r in ok]
    n_ms = sum(r["status"] == "ms" for r in results)
    n_c = sum(r["status"] == "censored" for r in results)
    n_f = sum(r["status"] == "failed" for r in results)
    n = len(g)
    mean = sum(g) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in g) / (n - 1)) if n > 1 else float("nan")
    mle = sum(g) / n_ms if n_ms else float("nan")  # exponential ML mean with censoring
    return {"n": n, "n_ms": n_ms, "n_censored": n_c, "n_failed": n_f, "mean": mean,
            "sem": sd / math.sqrt(n), "mean_mle": mle, "sem_mle": sem_mle_robust(g, cens, mle),
            "sem_mle_fisher": sem_mle_fisher(mle, n_ms),
            "wall_s_per_trial": sum(r["wall_s"] for r in results) / len(results),
            "steps_per_trial": sum(r["prepare"]["steps"] + r["shear"]["steps"] for r in results)
            / len(results)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--ys", default="build/yieldscale")
    ap.add_argument("--dim", type=int, default=2)
    ap.add_argument("--L", type=int, default=10)
    ap.add_argument("--sigma", type=float, default=0.1)
    ap.add_argument("--trials", type=int, default=60)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=os.cpu_count())
    ap.add_argument("--ftols", default="1e-5,1e-6,1e-7,1e-8")
    ap.add_argument("--dt-frac", type=float, default=0.05)
    ap.add_argument("--half-dt-ftol", type=float, default=1e-6,
                    help="f_tol at which the dt/2 ensemble is run")
    ap.add_argument("--out", default=None)
    ap.add_argument("--rerender", default=None, metavar="FILE.json",
                    help="recompute the table of a stored study from its raw results")
    a = ap.parse_args()
    if a.rerender:
        rerender(a.rerender)
        return
    settings = [(float(f), a.dt_frac) for f in a.ftols.split(",")]
    settings.append((a.half_dt_ftol, a.dt_frac / 2))
    rows, raw = [], {}
    t0 = time.time()
    total = len(settings) * a.trials
    progress = Progress(total, "convergence")
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for f_tol, dt_frac in settings:
            futs = [pool.submit(run_one, a.ys, a.dim, a.L, a.sigma, t, f_tol, dt_frac, a.seed)
                    for t in range(a.trials)]
            res = []
            for fu in futs:
                res.append(fu.result())
                progress.tick()
            s = summarize(res)
            s.update({"f_tol": f_tol, "dt_frac": dt_frac})
            rows.append(s)
            raw[f"{f_tol:g}_{dt_frac:g}"] = res
    progress.finish()
    header = (f"Convergence study: dim {a.dim}, L {a.L}, Sigma {a.sigma}, {a.trials} trials per "
              f"setting, seed {a.seed} ({time.time() - t0:.0f} s wall, {a.jobs} jobs)")
    out = a.out or f"validation/results/convergence_{a.dim}d_L{a.L}_S{a.sigma:g}"
    write_table(out, header, rows, raw)


def write_table(out, header, rows, raw):
    lines = [header, "",
             "| f_tol | dt/t_c | n (MS, censored, failed) | mean gamma_ms +- se | MLE mean +- "
             "robust se (Fisher se) | steps/trial | wall s/trial |", "|---|---|---|---|---|---|---|"]
    for s in rows:
        lines.append(f"| {s['f_tol']:g} | {s['dt_frac']:g} | {s['n']} ({s['n_ms']}, "
                     f"{s['n_censored']}, {s['n_failed']}) | {s['mean']:.4f} +- {s['sem']:.4f} | "
                     f"{s['mean_mle']:.4f} +- {s['sem_mle']:.4f} ({s['sem_mle_fisher']:.4f}) | "
                     f"{s['steps_per_trial']:.3g} | {s['wall_s_per_trial']:.2f} |")
    text = "\n".join(lines)
    print(text)
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    with open(out + ".md", "w") as fh:
        fh.write(text + "\n")
    with open(out + ".json", "w") as fh:
        json.dump({"rows": rows, "raw": raw}, fh)


def rerender(path):
    """The table of a stored study recomputed from its raw trial results."""
    with open(path) as fh:
        stored = json.load(fh)
    out = path[:-len(".json")] if path.endswith(".json") else path
    header = "Convergence study (recomputed from the stored trials)"
    if os.path.exists(out + ".md"):
        with open(out + ".md") as fh:
            header = fh.readline().rstrip("\n")
    rows = []
    for old in stored["rows"]:
        s = summarize(stored["raw"][f"{old['f_tol']:g}_{old['dt_frac']:g}"])
        s.update({"f_tol": old["f_tol"], "dt_frac": old["dt_frac"]})
        rows.append(s)
    write_table(out, header, rows, stored["raw"])


if __name__ == "__main__":
    main()
