#!/usr/bin/python3
"""Walled against wall-free: the comparison of docs/analysis-plan.md Addendum A (issue #37).

Reads two analysis.json files of one dimension (the walled study and the wall-free one, both
analysed with plan v1) and writes, as Markdown:
  - Sigma_c, nu, beta/nu: the headline status and value, the profile-likelihood 68 % and 95 %
    intervals, and the model-light Sigma_c, side by side;
  - the verdict on the paper's boundary claim by the Addendum's rule: "consistent" when both
    Sigma_c profile 68 % intervals are closed and overlap, "inconsistent" when both 95 %
    intervals are closed and disjoint, "not determined" otherwise (the same for nu and beta/nu
    where both studies determine them; otherwise their overlap is shown, without a verdict);
  - phi_ms per size (the analysis's: MS packings pooled over every Sigma) and the nu_J fit of each;
  - the local slopes d ln<gamma_ms>/d ln L between consecutive sizes at Sigma <= 0.10.

  results/boundary_comparison.py WALLED.json WALLFREE.json [--out FILE.md]
"""
import argparse
import json
import math

from mdout import emit


def fss(j):
    if not j.get("fss"):
        raise SystemExit("boundary_comparison: no fss block (too few sizes?)")
    return j["fss"][0]


def iv(x, digits=4):
    if not x:
        return "none"
    return f"[{x[0]:.{digits}g}, {x[1]:.{digits}g}]"


def closed(entry, level):
    key = f"profile_interval_{level}"
    op = entry.get(f"profile_open_{level}") or [True, True]
    return entry.get(key) is not None and not any(op)


def verdict(a, b):
    if closed(a, 68) and closed(b, 68):
        x, y = a["profile_interval_68"], b["profile_interval_68"]
        if x[0] <= y[1] and y[0] <= x[1]:
            return "consistent (68 % profile intervals overlap)"
    if closed(a, 95) and closed(b, 95):
        x, y = a["profile_interval_95"], b["profile_interval_95"]
        if x[1] < y[0] or y[1] < x[0]:
            return "inconsistent (95 % profile intervals disjoint)"
    if closed(a, 68) and closed(b, 68):
        return "not determined (68 % intervals disjoint, 95 % intervals overlap)"
    return "not determined (a profile interval is open or missing)"


def overlap68(a, b):
    if not (closed(a, 68) and closed(b, 68)):
        return "a 68 % profile interval is open or missing"
    x, y = a["profile_interval_68"], b["profile_interval_68"]
    return "68 % profile intervals overlap" if x[0] <= y[1] and y[0] <= x[1] else "68 % profile intervals disjoint"


def value_line(name, a, b, rule_always):
    def one(e):
        v = e.get("value")
        vs = f"{v:.4g}" if isinstance(v, (int, float)) else "-"
        return (f"{e.get('status', '?')}, fit {vs}; profile 68 % {iv(e.get('profile_interval_68'))}"
                f"{' (open)' if any(e.get('profile_open_68') or []) else ''}, 95 % "
                f"{iv(e.get('profile_interval_95'))}")
    determined = all(e.get("status") not in (None, "not determined") for e in (a, b))
    v = verdict(a, b) if rule_always or determined else \
        f"no verdict: not determined in both ({overlap68(a, b)}, shown only)"
    return f"| {name} | {one(a)} | {one(b)} | {v} |"


def means(j):
    return {(p["L"], p["sigma"]): p.get("mean_mle", p.get("mean")) for p in j["points"]}


def slopes(j, sigma_max=0.10 + 1e-12):
    m = means(j)
    Ls = sorted({L for L, _ in m})
    out = {}
    for s in sorted({s for _, s in m if s <= sigma_max}):
        row = []
        for a, b in zip(Ls, Ls[1:]):
            if (a, s) in m and (b, s) in m and m[(a, s)] and m[(b, s)]:
                row.append(math.log(m[(b, s)] / m[(a, s)]) / math.log(b / a))
            else:
                row.append(None)
        out[s] = (Ls, row)
    return out


def sign_changes(row):
    r = [x for x in row if x is not None]
    return sum(1 for x, y in zip(r, r[1:]) if (x > 0) != (y > 0))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("walled")
    ap.add_argument("wallfree")
    ap.add_argument("--out")
    a = ap.parse_args()
    J = [json.load(open(p)) for p in (a.walled, a.wallfree)]
    F = [fss(j) for j in J]
    H = [f["headline"] for f in F]
    dim = F[0].get("dim")
    lines = [f"# Walled against wall-free, {dim}D (docs/analysis-plan.md Addendum A)", "",
             f"walled: `{a.walled}` ({F[0].get('geometry')}); wall-free: `{a.wallfree}` "
             f"({F[1].get('geometry')}); plan {J[0].get('analysis_plan')} / "
             f"{J[1].get('analysis_plan')}.", "",
             "| quantity | walled | wall-free | verdict (Addendum A) |", "|---|---|---|---|"]
    for k, name in (("sigma_c", "Sigma_c"), ("nu", "nu"), ("beta_over_nu", "beta/nu")):
        # Addendum A: Sigma_c by its profile intervals always; nu and beta/nu only where both
        # studies determine them.
        lines.append(value_line(name, H[0].get(k, {}), H[1].get(k, {}), k == "sigma_c"))
    ml = [f.get("model_light", {}) for f in F]
    def mls(m):
        s = m.get("sigma_c")
        return (f"{s:.4g} (68 % {iv(m.get('interval_68'))}, {m.get('n_ok')}/{m.get('n_resamples')} "
                f"resamples)" if s is not None else f"none ({m.get('n_ok')}/{m.get('n_resamples')} "
                "resamples give one)")
    lines.append(f"| model-light Sigma_c (shown, not used for the verdict) | {mls(ml[0])} | "
                 f"{mls(ml[1])} | |")
    lines += ["", "## phi_ms against L (the analysis's nu_J input: MS packings pooled over every Sigma; the "
              "preparation's packings alone: results/systematics.py)", "",
              "| L | walled | wall-free |", "|---|---|---|"]
    nj = [j.get("nu_J", [{}])[0] if j.get("nu_J") else {} for j in J]
    by = [dict(zip(n.get("L", []), zip(n.get("phi_ms", []), n.get("phi_ms_sem", [])))) for n in nj]
    for L in sorted(set(by[0]) | set(by[1])):
        cell = [f"{by[i][L][0]:.4f} +- {by[i][L][1]:.4f}" if L in by[i] else "-" for i in (0, 1)]
        lines.append(f"| {int(L)} | {cell[0]} | {cell[1]} |")
    def njs(n):
        if not n or n.get("nu_J") is None:
            return "not fitted"
        return (f"nu_J = {n['nu_J']:.3g} +- {n.get('nu_J_err', float('nan')):.2g}, phi_J = "
                f"{n.get('phi_J', float('nan')):.4f} ({'fitted' if n.get('phi_J_fitted') else 'fixed'})")
    lines += [f"| fit | {njs(nj[0])} | {njs(nj[1])} |", "",
              "## Local slopes d ln<gamma_ms>/d ln L below Sigma_c (Sigma <= 0.10)", ""]
    S = [slopes(j) for j in J]
    for s in sorted(set(S[0]) | set(S[1])):
        for i, tag in ((0, "walled"), (1, "wall-free")):
            if s in S[i]:
                Ls, row = S[i][s]
                txt = ", ".join(f"{Ls[k]}-{Ls[k + 1]}: {x:+.2f}" if x is not None else "-"
                                for k, x in enumerate(row))
                lines.append(f"- Sigma = {s:g}, {tag}: {txt} ({sign_changes(row)} sign changes)")
    emit("\n".join(lines) + "\n", a.out)


if __name__ == "__main__":
    main()
