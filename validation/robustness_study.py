#!/usr/bin/python3
"""Robustness of the gamma_ms ensemble at one near-critical point (issue #14, docs/validation.md
"Robustness"): the same trial indices run with one key changed at a time against the defaults.

    validation/robustness_study.py [--ys build/yieldscale] [--dim 2] [--L 10] [--sigma 0.11]
        [--trials 100] [--jobs 2] [--tables dt,damping,stiffness,drag,cap,protocol]
        [--dt-frac 0.05]   (the time step of every row but the dt table's; 0.1: the campaigns')
    validation/robustness_study.py --pool A.json B.json ...   (rows of several seeds together)

Tables (each row one setting; the default setting is the reference row of every table):
  dt         dt_frac 0.025 / 0.05 / 0.1 (a larger step with the same ensemble halves the cost)
  damping    Gamma 3 / 5 / 8
  stiffness  kappa 200 / 1000 / 5000
  drag       drag_scaling uniform / mass
  cap        gamma_max 1 / 3 / 10: the censoring-aware estimates (exponential MLE, Kaplan-Meier
             restricted mean and median) and the cost; same packings as the default
  protocol   Sigma applied at once / raised in steps of 0.01 (sigma_step, the paper's
             incremental protocol); same packings
Every row gives n, MS / censored / failed counts, the exponential MLE mean with its robust
standard error (the analysis's, validation/mle_errors.py; the JSON keeps the exponential Fisher
error too), the Kaplan-Meier median, z of the MLE mean against the default row, the two-sample
Kolmogorov-Smirnov p against the default row (on gamma_ms, censored values as stored, so only
where neither row is censored it is exact), how many trials give the default's gamma_ms for the
same trial index (within 1e-6 relative), the shear stage's inertial number (mean over trials of
the time-averaged I, and the largest I seen), the steps per trial (preparation plus shear: the
cost, independent of the machine's load) and the CPU seconds per trial (load-dependent).
Writes validation/results/robustness_<dim>d_L<L>_S<sigma>.{md,json} (--out to change). Settings
that change the preparation (dt_frac, Gamma, kappa, drag_scaling) give other packings: those rows
compare ensembles, not trials. Results of a run are cached in the JSON: a rerun only runs rows
that are missing (--fresh to rerun all).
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

TABLES = {
    "dt": ("dt_frac", [0.025, 0.05, 0.1], 0.05),
    "damping": ("Gamma", [3, 5, 8], 5),
    "stiffness": ("kappa", [200, 1000, 5000], 1000),
    "drag": ("drag_scaling", ["uniform", "mass"], "uniform"),
    "cap": ("gamma_max", [1, 3, 10], 10),
    "protocol": ("sigma_step", [0, 0.01], 0),
}


# Settings that leave the preparation as it is: their trials start from the default row's
# packings, so they are compared pair by pair too (pooled table).
PAIRED_KEYS = {"gamma_max", "sigma_step"}


def run_one(ys, base, key, value, trial):
    cmd = [ys, "trial", "--quiet"] + base + ["--trial", str(trial)]
    if f"--{key}" not in base:  # the default row's dt_frac may already be in base
        cmd += [f"--{key}", str(value)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)} failed: {out.stderr.strip()}")
    j = json.loads(out.stdout)
    return {"trial": trial, "status": j["status"], "gamma_ms": j["gamma_ms"],
            "wall_s": j["wall_s"], "steps": j["prepare"]["steps"] + j["shear"]["steps"],
            "shear_steps": j["shear"]["steps"], "mean_inertial": j["shear"]["mean_inertial"],
            "max_inertial": j["shear"]["max_inertial"]}


def km(values, censored):
    """Kaplan-Meier: median and the restricted mean (area under S up to the largest value)."""
    pts = sorted(zip(values, censored))
    n = len(pts)
    s, t_prev, area, median = 1.0, 0.0, 0.0, float("nan")
    at_risk = n
    i = 0
    while i < n:
        t = pts[i][0]
        d = c = 0
        while i < n and pts[i][0] == t:
            d += not pts[i][1]
            c += pts[i][1]
            i += 1
        area += s * (t - t_prev)
        t_prev = t
        if d:
            s *= 1.0 - d / at_risk
            if math.isnan(median) and s <= 0.5:
                median = t
        at_risk -= d + c
    return median, area


def ks_p(a, b):
    """Two-sample Kolmogorov-Smirnov: asymptotic p-value (Kolmogorov distribution)."""
    a, b = sorted(a), sorted(b)
    na, nb = len(a), len(b)
    if na == 0 or nb == 0:
        return float("nan")
    i = j = 0
    d = 0.0
    while i < na and j < nb:
        x = min(a[i], b[j])
        while i < na and a[i] == x:
            i += 1
        while j < nb and b[j] == x:
            j += 1
        d = max(d, abs(i / na - j / nb))
    ne = na * nb / (na + nb)
    lam = (math.sqrt(ne) + 0.12 + 0.11 / math.sqrt(ne)) * d
    if lam < 0.3:  # Q(0.3) = 0.99999; the alternating series does not converge at 0
        return 1.0
    p = 2.0 * sum((-1) ** (k - 1) * math.exp(-2.0 * k * k * lam * lam) for k in range(1, 101))
    return min(1.0, max(0.0, p))


def summarize(rows):
    ok = [r for r in rows if r["status"] != "failed"]
    g = [r["gamma_ms"] for r in ok]
    cens = [r["status"] == "censored" for r in ok]
    n_ms = sum(r["status"] == "ms" for r in rows)
    mle = sum(g) / n_ms if n_ms else float("nan")
    med, rmean = km(g, cens) if g else (float("nan"), float("nan"))
    return {"n": len(rows), "n_ms": n_ms, "n_censored": sum(cens),
            "n_failed": len(rows) - len(ok), "mean_mle": mle,
            "sem_mle": sem_mle_robust(g, cens, mle),
            "sem_mle_fisher": sem_mle_fisher(mle, n_ms),
            "km_median": med, "km_rmean": rmean,
            "mean_inertial": sum(r["mean_inertial"] for r in ok) / max(len(ok), 1),
            "max_inertial": max((r["max_inertial"] for r in ok), default=float("nan")),
            "cpu_s_per_trial": sum(r["wall_s"] for r in rows) / max(len(rows), 1),
            "steps_per_trial": sum(r["steps"] for r in rows) / max(len(rows), 1)}


def fmt(x, spec=".4g"):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def paired_ratio(pairs, resamples=4000, seed=1):
    """Trials run from the same packings (the same seed and trial index: rows whose setting does
    not change the preparation) compared pair by pair: the ratio of means with its 95 % bootstrap
    interval (pairs resampled, a fixed seed) and z of the mean paired difference. Only pairs where
    both trials reached MS."""
    import random
    pairs = [(a, b) for a, b in pairs if a is not None and b is not None]
    n = len(pairs)
    if n < 3:
        return float("nan"), (float("nan"), float("nan")), float("nan"), n
    ref = sum(a for a, _ in pairs) / n
    ratio = sum(b for _, b in pairs) / n / ref
    d = [b - a for a, b in pairs]
    dm = sum(d) / n
    sd = math.sqrt(sum((x - dm) ** 2 for x in d) / (n - 1))
    rng = random.Random(seed)
    rs = []
    for _ in range(resamples):
        idx = [rng.randrange(n) for _ in range(n)]
        rs.append(sum(pairs[i][1] for i in idx) / max(sum(pairs[i][0] for i in idx), 1e-300))
    rs.sort()
    lo, hi = rs[int(0.025 * resamples)], rs[int(0.975 * resamples) - 1]
    return ratio, (lo, hi), dm / (sd / math.sqrt(n)) if sd > 0 else float("nan"), n


def ms_by_trial(rows):
    return {r["trial"]: (r["gamma_ms"] if r["status"] == "ms" else None) for r in rows}


def pool_rows(paths):
    """One table of the rows of several result files together (other seeds of the same point)."""
    rows, point = {}, None
    pairs = {}  # setting -> [(default gamma, setting gamma)] over (file, trial)
    for path in paths:
        j = json.load(open(path))
        # The same point (dim, L, Sigma) in every file; only the seed may differ.
        b = j.get("base", [])
        this = [v for k, v in zip(b[::2], b[1::2]) if k != "--seed"]
        if point is not None and this != point:
            sys.exit(f"robustness_study: --pool: {path} is another point ({' '.join(b)})")
        point = this
        for sid, res in j["raw"].items():
            rows.setdefault(sid, []).extend(res)
        ref_t = ms_by_trial(j["raw"].get("default", []))
        for sid, res in j["raw"].items():
            if sid == "default" or sid.split("=", 1)[0] not in PAIRED_KEYS:
                continue
            mine = ms_by_trial(res)
            pairs.setdefault(sid, []).extend((ref_t[t], mine[t]) for t in mine if t in ref_t)
    if "default" not in rows:
        sys.exit("robustness_study: --pool: no default row in " + ", ".join(paths))
    ref = summarize(rows["default"])
    ref_g = [r["gamma_ms"] for r in rows["default"] if r["status"] != "failed"]
    print(f"# Pooled: {', '.join(paths)}\n")
    print("| setting | n | <gamma_ms> (MLE) | ratio to default | z vs default | KS p | "
          "paired ratio (95 %) | paired z | pairs | steps/trial |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for sid in sorted(rows, key=lambda k: k != "default"):
        s = summarize(rows[sid])
        g = [r["gamma_ms"] for r in rows[sid] if r["status"] != "failed"]
        z = p = float("nan")
        if sid != "default":
            z = (s["mean_mle"] - ref["mean_mle"]) / math.hypot(s["sem_mle"], ref["sem_mle"])
            p = ks_p(g, ref_g)
        pr, (plo, phi), pz, npairs = (paired_ratio(pairs[sid]) if sid in pairs
                                      else (float("nan"), (float("nan"),) * 2, float("nan"), 0))
        paired = (f"{fmt(pr, '.3f')} ({fmt(plo, '.3f')}-{fmt(phi, '.3f')})" if npairs else "–")
        print(f"| {sid} | {s['n']} | {fmt(s['mean_mle'])} ± {fmt(s['sem_mle'], '.2g')} | "
              f"{fmt(s['mean_mle'] / ref['mean_mle'], '.3f')} | {fmt(z, '+.2f')} | {fmt(p, '.3f')} | "
              f"{paired} | {fmt(pz, '+.2f')} | {npairs or '–'} | {s['steps_per_trial']:.3g} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--ys", default="build/yieldscale")
    ap.add_argument("--dim", type=int, default=2)
    ap.add_argument("--L", type=int, default=10)
    ap.add_argument("--sigma", type=float, default=0.11)
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=os.cpu_count())
    ap.add_argument("--tables", default=",".join(TABLES))
    ap.add_argument("--out", default=None)
    ap.add_argument("--fresh", action="store_true")
    ap.add_argument("--dt-frac", type=float, default=0.05,
                    help="dt_frac of the default row and of every other table's rows (the dt "
                         "table needs the default 0.05)")
    ap.add_argument("--cached-only", action="store_true",
                    help="run nothing: print the table of the stored rows, missing rows marked")
    ap.add_argument("--pool", nargs="+", metavar="JSON",
                    help="run nothing: pool the rows of these result files (e.g. the same point "
                         "with other seeds) and print each setting against the pooled default "
                         "(and, for gamma_max and sigma_step, pair by pair on the same packings)")
    a = ap.parse_args()
    if a.pool:
        pool_rows(a.pool)
        return
    tables = [t.strip() for t in a.tables.split(",") if t.strip()]
    for t in tables:
        if t not in TABLES:
            sys.exit(f"robustness_study: unknown table '{t}' (allowed: {', '.join(TABLES)})")
    dt_ref = a.dt_frac
    if dt_ref != 0.05 and "dt" in tables:
        sys.exit("robustness_study: --dt-frac other than 0.05 leaves the dt table out "
                 "(its rows are the time steps)")
    suffix = "" if dt_ref == 0.05 else f"_dt{dt_ref:g}"
    stem = a.out or f"validation/results/robustness_{a.dim}d_L{a.L}_S{a.sigma:g}{suffix}"
    base = ["--dim", str(a.dim), "--L", str(a.L), "--sigma", repr(a.sigma), "--seed", str(a.seed)]
    if dt_ref != 0.05:
        base += ["--dt_frac", repr(dt_ref)]
    cache = {}
    if os.path.exists(stem + ".json") and not a.fresh:
        old = json.load(open(stem + ".json"))
        if old.get("base") == base and old.get("trials") == a.trials:
            cache = old.get("raw", {})
    # Every distinct setting once: the default row is shared by all tables.
    settings = []
    for t in tables:
        key, values, _ = TABLES[t]
        for v in values:
            settings.append((key, v))
    default_id = "default"
    ids = {}
    for t in TABLES:
        key, values, _ = TABLES[t]
        for v in values:
            is_default = any(TABLES[u][0] == key and TABLES[u][2] == v for u in TABLES)
            ids[(key, v)] = default_id if is_default else f"{key}={v}"
    todo = sorted({ids[s] for s in settings} - set(cache), key=lambda s: s != default_id)
    if a.cached_only:
        todo = []
    t0 = time.time()
    total = len(todo) * a.trials
    progress = Progress(total, "robustness")
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for sid in todo:
            key, v = ("dt_frac", dt_ref) if sid == default_id else sid.split("=", 1)
            futs = [pool.submit(run_one, a.ys, base, key, v, t) for t in range(a.trials)]
            rows = []
            for fu in futs:
                rows.append(fu.result())
                progress.tick(f"({sid})")
            cache[sid] = rows
            json.dump({"base": base, "trials": a.trials, "raw": cache}, open(stem + ".json", "w"))
    progress.finish()

    ref = summarize(cache[default_id])
    ref_g = [r["gamma_ms"] for r in cache[default_id] if r["status"] != "failed"]
    lines = [f"# Robustness at {a.dim}D, L = {a.L}, Sigma = {a.sigma:g} ({a.trials} trials per row, "
             f"seed {a.seed}; `{' '.join(['validation/robustness_study.py'] + sys.argv[1:])}`)", ""]
    summary = {}
    # The tables asked for, and every other table with a stored row (from earlier runs), so the
    # written table always holds everything the JSON holds.
    shown = [t for t in TABLES if t in tables or any(
        ids[(TABLES[t][0], v)] != default_id and ids[(TABLES[t][0], v)] in cache
        for v in TABLES[t][1])]
    for t in shown:
        key, values, dflt = TABLES[t]
        lines += [f"## {t}: {key}", "",
                  f"| {key} | MS / cens / failed | <gamma_ms> (MLE) | KM median | z vs default | "
                  "KS p | same trial | mean I | max I | steps/trial | CPU s/trial |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for v in values:
            sid = ids[(key, v)]
            if sid not in cache:
                lines.append(f"| {v} | not run | | | | | | | | | |")
                continue
            s = summarize(cache[sid])
            g = [r["gamma_ms"] for r in cache[sid] if r["status"] != "failed"]
            if sid == default_id:
                z, p = float("nan"), float("nan")
            else:
                z = (s["mean_mle"] - ref["mean_mle"]) / math.hypot(s["sem_mle"], ref["sem_mle"])
                p = ks_p(g, ref_g)
            # Trials whose gamma_ms equals the default's same trial index within 1e-6 relative.
            dflt = {r["trial"]: r["gamma_ms"] for r in cache[default_id]}
            same = sum(1 for r in cache[sid] if r["trial"] in dflt
                       and abs(r["gamma_ms"] - dflt[r["trial"]]) <= 1e-6 * max(abs(dflt[r["trial"]]), 1e-12))
            s["z"], s["ks_p"], s["same_trial"] = z, p, same
            summary[sid] = s
            mark = " (default)" if sid == default_id else ""
            lines.append(f"| {v}{mark} | {s['n_ms']} / {s['n_censored']} / {s['n_failed']} | "
                         f"{fmt(s['mean_mle'])} ± {fmt(s['sem_mle'], '.2g')} | {fmt(s['km_median'])} | "
                         f"{fmt(z, '+.2f')} | {fmt(p, '.3f')} | {same}/{s['n']} | "
                         f"{fmt(s['mean_inertial'], '.2e')} | {fmt(s['max_inertial'], '.2e')} | "
                         f"{s['steps_per_trial']:.3g} | {fmt(s['cpu_s_per_trial'], '.3g')} |")
        lines.append("")
    md = "\n".join(lines)
    print(md)
    open(stem + ".md", "w").write(md + "\n")
    json.dump({"base": base, "trials": a.trials, "summary": summary, "raw": cache},
              open(stem + ".json", "w"))
    print(f"robustness: written {stem}.md and {stem}.json ({time.time() - t0:.0f} s)", file=sys.stderr)


if __name__ == "__main__":
    main()
