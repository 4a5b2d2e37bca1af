"""coverage_study.py --design: the coverage of the headline intervals on synthetic ensembles with
a campaign's own design (design_copy.py), per shape and value: how often there is an interval,
and how often the 68 % and 95 % intervals (headline, profile likelihood, model-light Sigma_c)
hold the truth. Targets (issue #32): 95 % in >= 18 of 20, 68 % in 11-16 of 20."""
import json
import os
import subprocess
import sys
import tempfile
import time

import design_copy

KEYS = ("sigma_c", "nu", "beta_over_nu")


def run_one(yieldscale, design, shape, truth, seed):
    with tempfile.TemporaryDirectory(prefix="ys_dcov_") as tmp:
        csv = os.path.join(tmp, "data.csv")
        design.write_csv(csv, shape, truth, seed)
        out = os.path.join(tmp, "out")
        t0 = time.time()
        p = subprocess.run([yieldscale, "analyze", csv, "-o", out], capture_output=True, text=True)
        wall = time.time() - t0
        if p.returncode != 0:
            return {"shape": shape, "seed": seed, "error": p.stderr.strip(), "wall_s": wall}
        with open(os.path.join(out, "analysis.json")) as f:
            a = json.load(f)
    fss = a["fss"][0]
    h = fss.get("headline") or {}
    rec = {"shape": shape, "seed": seed, "wall_s": wall, "truth": truth,
           "plan": a.get("analysis_plan"),
           "warnings": [w["code"] for w in fss.get("warnings", [])],
           "bootstrap": h.get("bootstrap"), "window": None,
           "model_light": {k: (fss.get("model_light") or {}).get(k)
                           for k in ("sigma_c", "interval_68", "interval_95")}}
    if h.get("window"):
        rec["window"] = [h["window"]["x_max"], h["window"]["L_min"]]
    gp = fss.get("gp_scaling") or {}  # analysis plan v2's cross-check, on the headline window
    rec["gp"] = None if not gp.get("converged") else {
        k: {"value": gp.get(k), "interval_68": gp["profile"][k]["interval_68"],
            "interval_95": gp["profile"][k]["interval_95"]} for k in KEYS}
    for k in KEYS:
        u = h.get(k)
        rec[k] = None if not u else {key: u.get(key) for key in (
            "value", "status", "interval_68", "interval_95", "open_68", "open_95",
            "profile_interval_68", "profile_interval_95", "fit_err")}
    return rec


def inside(iv, t):
    return iv is not None and iv[0] is not None and iv[1] is not None and iv[0] <= t <= iv[1]


def table(runs, label):
    lines = [f"### {label}", "",
             "| shape | value | runs | with 68 % interval | 68 % holds truth | with 95 % | 95 % holds truth "
             "| status measured / interval / bounded / not determined | profile 68 % / 95 % hold truth "
             "| headline, else profile: 68 % / 95 % hold truth | Gaussian process 68 % / 95 % hold truth |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for shape in sorted({r["shape"] for r in runs}):
        rs = [r for r in runs if r["shape"] == shape and "error" not in r]
        for k in KEYS:
            t = rs[0]["truth"][k] if rs else None
            us = [r[k] or {} for r in rs]
            w68 = [u for u in us if u.get("interval_68")]
            w95 = [u for u in us if u.get("interval_95")]
            st = [sum(u.get("status") == s for u in us)
                  for s in ("measured", "interval", "bounded", "not determined")]
            st[3] += sum(1 for u in us if not u)
            p68 = sum(inside(u.get("profile_interval_68"), t) for u in us)
            p95 = sum(inside(u.get("profile_interval_95"), t) for u in us)
            # the headline's interval where it has one, else the profile's (a candidate rule)
            e68 = sum(inside(u.get("interval_68") or u.get("profile_interval_68"), t) for u in us)
            e95 = sum(inside(u.get("interval_95") or u.get("profile_interval_95"), t) for u in us)
            gps = [(r.get("gp") or {}).get(k) or {} for r in rs]
            g68 = sum(inside(g.get("interval_68"), t) for g in gps)
            g95 = sum(inside(g.get("interval_95"), t) for g in gps)
            gcol = (f"{g68}/{len(rs)} / {g95}/{len(rs)}" if any("gp" in r for r in rs) else "-")
            lines.append(f"| {shape} | {k} | {len(rs)} | {len(w68)} | "
                         f"{sum(inside(u['interval_68'], t) for u in w68)}/{len(w68)} | {len(w95)} | "
                         f"{sum(inside(u['interval_95'], t) for u in w95)}/{len(w95)} | "
                         f"{' / '.join(map(str, st))} | {p68}/{len(rs)} / {p95}/{len(rs)} | "
                         f"{e68}/{len(rs)} / {e95}/{len(rs)} | {gcol} |")
        ml = [r["model_light"] for r in rs]
        t = rs[0]["truth"]["sigma_c"] if rs else None
        lines.append(f"| {shape} | sigma_c (model-light) | {len(rs)} | "
                     f"{sum(bool(m['interval_68']) for m in ml)} | "
                     f"{sum(inside(m['interval_68'], t) for m in ml)}/{sum(bool(m['interval_68']) for m in ml)} | "
                     f"{sum(bool(m['interval_95']) for m in ml)} | "
                     f"{sum(inside(m['interval_95'], t) for m in ml)}/{sum(bool(m['interval_95']) for m in ml)} | | | | |")
    ok = [r for r in runs if "error" not in r and r.get("bootstrap")]
    if ok:
        n_ok = sorted(r["bootstrap"]["n_ok"] for r in ok)
        lines.append("")
        lines.append(f"Resamples with a headline (of {ok[0]['bootstrap']['n_resamples']}): median "
                     f"{n_ok[len(n_ok) // 2]}, range {n_ok[0]}-{n_ok[-1]}.")
    return "\n".join(lines)


def retable(out):
    """Rewrite OUT/table.md from OUT/runs.json (no new runs)."""
    with open(os.path.join(out, "runs.json")) as f:
        r = json.load(f)
    t = table(r["runs"], r.get("label") or r["design"]) + "\n\nDesign:\n\n" + \
        "\n".join("- " + x for x in r["summary"].splitlines())
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(t + "\n")
    print(t)
    return 0


def main(args):
    if args.retable:
        return retable(args.out)
    yieldscale = os.path.join(args.build, "yieldscale")
    design = design_copy.Design(yieldscale, args.design.split(","))
    truth = dict(zip(KEYS, map(float, args.truth.split(","))))
    label = args.label or args.design
    print(design.summary(), file=sys.stderr)
    jobs = [(s, 5000 * (i + 1) + seed) for i, s in enumerate(args.shapes.split(","))
            for seed in range(args.first_seed, args.first_seed + args.seeds)]
    os.makedirs(args.out, exist_ok=True)
    runs, t0 = [], time.time()
    for n, (shape, seed) in enumerate(jobs):
        r = run_one(yieldscale, design, shape, truth, seed)
        runs.append(r)
        sc = (r.get("sigma_c") or {})
        print(f"[{n + 1}/{len(jobs)}] {shape} seed {seed}: Sigma_c {sc.get('value')} {sc.get('status')} "
              f"{sc.get('interval_68')} ({r['wall_s']:.1f} s; {time.time() - t0:.0f} s so far)",
              file=sys.stderr, flush=True)
        with open(os.path.join(args.out, "runs.json"), "w") as f:  # after every run: resumable view
            json.dump({"design": args.design, "label": label, "truth": truth,
                       "summary": design.summary(), "runs": runs},
                      f, indent=1)
    t = table(runs, label) + "\n\nDesign:\n\n" + "\n".join("- " + x for x in design.summary().splitlines())
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(t + "\n")
    print(t)
    return 1 if any("error" in r for r in runs) else 0
