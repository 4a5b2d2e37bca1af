#!/usr/bin/python3
"""The tables of docs/reproduction.md, printed as Markdown from an analysis.json.

    /usr/bin/python3 results/tables.py results/repro-2d-L28/analysis.json [--sizes 20,28]

Prints, per FSS study (geometry and dimension) in the file:
  - the mean gamma_ms per (L, Sigma) with its robust error in brackets (the estimator's
    sem_mle: 0.0109(12) is 0.0109 +- 0.0012), trials per point and how many were censored;
  - the headline (Sigma_c, nu, beta/nu with stat and sys errors) beside the paper's values, or
    why there is none, the window counts, the bootstrap and the fit with the paper's values held
    fixed;
  - the nu profile on the paper's window (X = |Sigma - Sigma_c| L^(1/nu) <= 0.3).
Only the standard library: it runs on any Python 3 with an analysis.json (docs/analysis-json.md).
"""
import argparse
import json
import math
import sys


def bracket(value, err):
    """0.010912, 0.00118 -> '0.0109(12)': the error's two leading digits in the last places."""
    if value is None:
        return "-"
    if err is None or not math.isfinite(err) or err <= 0:
        return f"{value:.3g}"
    decimals = max(0, 1 - math.floor(math.log10(err)))
    digits = round(err * 10**decimals)
    if digits >= 100 and decimals > 0:  # 0.0999 rounds to 0.100: one decimal fewer
        decimals -= 1
        digits = round(err * 10**decimals)
    return f"{value:.{decimals}f}({digits})"


def means_table(points, key, sizes):
    rows = [p for p in points if f"{p['geometry']}{p['dim']}" == key and (not sizes or p["L"] in sizes)]
    sigmas = sorted({p["sigma"] for p in rows})
    Ls = sorted({p["L"] for p in rows})
    at = {(p["L"], p["sigma"]): p for p in rows}
    out = ["| L \\ Sigma | " + " | ".join(f"{s:g}" for s in sigmas) + " |",
           "|---|" + "---|" * len(sigmas)]
    for L in Ls:
        cells = []
        for s in sigmas:
            p = at.get((L, s))
            if p is None:
                cells.append("")
                continue
            c = bracket(p.get("mean_mle"), p.get("sem_mle"))
            c += f" [{p['n']}]"
            if p.get("n_censored"):
                c += f", {p['n_censored']} cens."
            cells.append(c)
        out.append(f"| {L} | " + " | ".join(cells) + " |")
    return out


def value_cell(q):
    if not isinstance(q, dict) or q.get("value") is None:
        return "not determined"
    status = q.get("status")
    if status == "not determined" or (status is None and q.get("err") is None):
        # no interval that holds its coverage (headline.reason says why); the profile beside it
        prof = q.get("profile_interval_68")
        opn = q.get("profile_open_68") or [False, False]
        if prof:
            lo = f"{prof[0]:.3g}" + (" (open)" if opn[0] else "")
            hi = f"{prof[1]:.3g}" + (" (open)" if opn[1] else "")
            return f"not determined (profile likelihood 68 % {lo}-{hi}; fit {q['value']:.3g})"
        return f"not determined (fit {q['value']:.3g}; too few bootstrap resamples gave a headline)"
    s = f"{q['value']:.3g} +- {q['err']:.2g}"
    if q.get("stat") is not None and q.get("sys") is not None:
        s += f" (stat {q['stat']:.2g}, sys {q['sys']:.2g})"
    if q.get("interval_95"):
        lo, hi = q["interval_95"]
        s += f"; 95 % [{lo:.3g}, {hi:.3g}]"
    return s


def headline_table(f, ref):
    h = f["headline"]
    out = ["| | paper | ours |", "|---|---|---|"]
    for k, label in (("sigma_c", "Sigma_c"), ("nu", "nu"), ("beta_over_nu", "beta/nu")):
        paper = ref.get(k)
        pc = f"{paper[0]:g} +- {paper[1]:g}" if paper else ""
        out.append(f"| {label} | {pc} | {value_cell(h.get(k))} |")
    rf = f.get("reference_fit") or {}
    if rf.get("chi2_per_n") is not None:
        out.append(f"| paper's values held fixed | | chi2/n = {rf['chi2_per_n']:.2f} "
                   f"({rf['n_points']} points, {rf['dof']} dof) |")
    lines = [*out, ""]
    lines.append(f"- windows: {h.get('n_acceptable_windows')} of {h.get('n_windows')} acceptable"
                 + ("" if h.get("consistent") in (None, True) or not h.get("n_acceptable_windows")
                    else "; the headline does not agree with every acceptable neighbour"))
    if h.get("reason"):
        lines.append(f"- {h['reason']}")
    bs = h.get("bootstrap")
    if isinstance(bs, dict) and bs.get("n_resamples"):
        lines.append(f"- bootstrap of the whole procedure: an acceptable window in {bs['n_ok']} of "
                     f"{bs['n_resamples']} resamples")
    codes = [w["code"] for w in f.get("warnings", [])]
    if codes:
        lines.append("- warnings: " + ", ".join(codes))
    return lines


def profile_lines(f):
    rw = (f.get("nu_profile") or {}).get("reference_window")
    if not rw or rw.get("nu_best") is None:
        return ["- nu profile on the paper's window: none"]
    lo, hi = rw["nu_interval"] if rw.get("nu_interval") else (None, None)
    s = (f"- nu profile on the paper's window (X <= {rw['x_max']:g}, {rw['n_points']} points): "
         f"minimum at nu = {rw['nu_best']:.3g}")
    if lo is not None:
        s += f", one standard deviation {lo:.3g}-{hi:.3g}"
    if rw.get("delta_at_reference_nu") is not None:
        s += f"; the paper's nu at Delta chi2 = {rw['delta_at_reference_nu']:.2f}"
    s += f"; Sigma_c at the minimum {rw['sigma_c_best']:g}"
    if rw.get("sigma_c_at_edge"):
        s += f" (the window's {rw['sigma_c_at_edge']} edge)"
    if rw.get("sigma_c_at_reference_nu") is not None:
        s += f", at the paper's nu {rw['sigma_c_at_reference_nu']:g}"
    return [s]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("analysis_json")
    ap.add_argument("--sizes", default="", help="comma-separated L values of the means table")
    a = ap.parse_args(argv)
    try:
        with open(a.analysis_json) as fh:
            d = json.load(fh)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"tables.py: {a.analysis_json}: cannot read an analysis.json: {e}")
    sizes = {int(x) for x in a.sizes.split(",") if x.strip()}
    print(f"source: {d.get('source')}")
    for f in d.get("fss", []):
        key = f"{f['geometry']}{f['dim']}"
        print(f"\n## {key}\n")
        print("\n".join(means_table(d["points"], key, sizes)))
        print()
        print("\n".join(headline_table(f, d.get("reference", {}).get(key, {}))))
        print("\n".join(profile_lines(f)))


if __name__ == "__main__":
    main(sys.argv[1:])
