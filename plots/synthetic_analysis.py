#!/usr/bin/python3
"""Write a synthetic analysis.json (docs/analysis-json.md, schema 1) for tests and for
developing the report figures.

2D simple shear, 4 sizes, 8 Sigma values. Arrest strains are exponential with the mean of the
paper's scaling form (Eq. 1 / Eq. B1 of Clark et al.):
    <g>^-1 = L^(-beta/nu) G((Sigma - Sigma_c) L^(1/nu)),  log G = cubic,
with the 2D values Sigma_c = 0.11, nu = 1.84, beta/nu = 0.57 (App. B), censored at
gamma_max = 10. Microstructure follows Figs. 5-6 (phi_J - phi_ms ~ L^(-1/nu_J), nu_J = 0.8;
sigma_xy/sigma_yy = -Sigma; R_xy/R_yy = -0.33 Sigma). The fss block is not a real fit: its
scan entries are the true values perturbed by their quoted errors, and "best" carries the
true cubic, so a drawn collapse must pass through the data.

usage: synthetic_analysis.py OUT_DIR [--seed N]   (writes OUT_DIR/analysis.json)
"""
import argparse
import json
import os

import numpy as np

SIZES = [8, 12, 20, 32]
SIGMAS = [0.06, 0.08, 0.09, 0.10, 0.12, 0.13, 0.14, 0.16]
SIGMA_C, NU, BETA_OVER_NU = 0.11, 1.84, 0.57
POLY = [0.8, -4.0, -3.0, 5.0]
GAMMA_MAX = 10.0
N_TRIALS = 80
PHI_J, NU_J = 0.842, 0.8
REFERENCE = {"shear2": {"sigma_c": [0.11, 0.01], "nu": [1.84, 0.3], "beta_over_nu": [0.57, 0.06]},
             "shear3": {"sigma_c": [0.109, 0.005], "nu": [1.7, 0.5], "beta_over_nu": [0.57, 0.07]},
             "riverbed2": {"sigma_c": [0.41, 0.015], "nu": [1.75, 0.1], "beta_over_nu": [1.7, 0.2]}}


def true_mean(L, sigma):
    x = (sigma - SIGMA_C) * L ** (1 / NU)
    return L ** BETA_OVER_NU / np.exp(np.polyval(POLY[::-1], x))


def kaplan_meier(values, censored):
    """KM step function (t, S) at the event times, median and restricted mean."""
    order = np.argsort(values, kind="stable")
    v, c = values[order], censored[order]
    t, S, s, at_risk = [], [], 1.0, len(v)
    for time in np.unique(v):
        here = v == time
        events = int(np.sum(here & ~c))
        if events:
            s *= 1 - events / at_risk
            t.append(float(time))
            S.append(s)
        at_risk -= int(np.sum(here))
    median = next((ti for ti, si in zip(t, S) if si <= 0.5), None)
    edges = np.concatenate([[0.0], t, [v[-1]]])
    levels = np.concatenate([[1.0], S])
    return t, S, median, float(np.sum(levels * np.diff(edges)))


def ks_exponential(values, rng, n_boot=100):
    """KS distance to the fitted exponential, p-value by parametric (Lilliefors) bootstrap."""
    def distance(x):
        x = np.sort(x)
        cdf = 1 - np.exp(-x / x.mean())
        i = np.arange(1, len(x) + 1)
        return float(max(np.max(i / len(x) - cdf), np.max(cdf - (i - 1) / len(x))))
    d = distance(values)
    boot = [distance(rng.exponential(1.0, len(values))) for _ in range(n_boot)]
    return {"statistic": d, "p_value": float(np.mean(np.array(boot) >= d)),
            "test": "KS (Lilliefors-corrected by parametric bootstrap)"}


def field(mean, sem, n):
    return {"mean": float(mean), "sem": float(sem), "n": int(n)}


def micro(rng, L, sigma, n):
    lam = 0.1 / np.sqrt(L) + 0.8 * max(sigma - SIGMA_C, 0.0) + rng.normal(0, 0.003)
    rho = 0.6 * lam + rng.normal(0, 0.003)
    phi = PHI_J - 0.15 * L ** (-1 / NU_J) + 0.002 * sigma + rng.normal(0, 0.0003)
    return {"phi_ms": field(phi, 0.0004, n),
            "sigma_xy_over_yy": field(-sigma + rng.normal(0, 0.001), 0.001, n),
            "R_xy_over_yy": field(-0.33 * sigma + rng.normal(0, 0.002), 0.002, n),
            "lambda_x": field(lam, 0.004, n), "rho_x": field(rho, 0.004, n),
            "Z": field(4.0 + 0.3 / L + rng.normal(0, 0.01), 0.01, n),
            "Sigma_i": field(np.sqrt(4 * sigma ** 2 + lam ** 2) / (2 + lam), 0.002, n)}


def flow_profile(rng, sigma):
    """A no-slip profile, curved in flow above SIGMA_C (u = y^(1 + k)), as analysis/flow_profile
    pools it: band centres y, u / U, local slips, the trials pooled."""
    y = (np.arange(8) + 0.5) / 8
    u = y ** (1.0 + 4.0 * max(sigma - SIGMA_C, 0.0)) + rng.normal(0, 0.005, 8)
    line = np.polyval(np.polyfit(y, u, 1), y)
    return {"y": [float(v) for v in y], "u": [float(v) for v in u],
            "wall_slip": float(u[0] - 0.5 * (u[1] - u[0])),
            "plate_slip": float(1 - (u[7] + 0.5 * (u[7] - u[6]))),
            "nonlinearity": float(np.max(np.abs(u - line))),
            "deviation": float(np.max(np.abs(u - y))), "plate_dx": 10.0, "n": N_TRIALS}


def make_point(rng, L, sigma):
    g = rng.exponential(true_mean(L, sigma), N_TRIALS)
    censored = g >= GAMMA_MAX
    g = np.minimum(g, GAMMA_MAX)
    n_ms = int(np.sum(~censored))
    t, S, median, rmean = kaplan_meier(g, censored)
    mle = float(g.sum() / n_ms)
    return {"geometry": "shear", "dim": 2, "L": L, "sigma": sigma,
            "n": N_TRIALS, "n_ms": n_ms, "n_censored": int(censored.sum()), "n_failed": 0,
            "mean": float(g.mean()), "sem": float(g.std(ddof=1) / np.sqrt(N_TRIALS)),
            "mean_mle": mle, "sem_mle": mle / np.sqrt(n_ms),
            "median_km": median, "rmean_km": rmean,
            "exp_gof": ks_exponential(g[~censored], rng),
            "gammas": [float(v) for v in g], "censored": [bool(c) for c in censored],
            "km": {"t": t, "S": S}, "micro": micro(rng, L, sigma, n_ms),
            "flow_profile": flow_profile(rng, sigma)}


def scan_entry(rng, x_max, L_min):
    n_points = sum(1 for L in SIZES for s in SIGMAS
                   if L >= L_min and abs(s - SIGMA_C) / SIGMA_C < x_max)
    dof = n_points - 7
    if dof < 1:
        return None
    errs = {"sigma_c": 0.004, "nu": 0.25, "beta_over_nu": 0.05}
    truth = {"sigma_c": SIGMA_C, "nu": NU, "beta_over_nu": BETA_OVER_NU}
    entry = {"x_max": x_max, "L_min": L_min, "n_points": n_points, "n_params": 7, "dof": dof}
    for k, e in errs.items():
        entry[k] = float(truth[k] + rng.normal(0, e / 2))
        entry[k + "_err"] = e * (1 + 0.3 * L_min / SIZES[-1])
    chi2n = float((1.1 if x_max < 0.3 else 3.2) * rng.uniform(0.8, 1.2))
    entry.update(chi2=chi2n * dof, chi2_per_n=chi2n, poly=list(POLY), converged=True,
                 good=chi2n < 2.5, settled=True, acceptable=chi2n < 2.5 and dof >= 7,
                 rejected=None if chi2n < 2.5 and dof >= 7 else "chi2/n or dof", headline=False)
    return entry


def nu_profile_window(nu, n_points, width, shift, **extra):
    """A parabola in log nu about NU * exp(shift): chi2 = chi2_min + ((log nu - log nu0)/width)^2."""
    dof = n_points - 7
    chi2_min = 1.1 * dof
    chi2 = chi2_min + ((np.log(nu) - np.log(NU) - shift) / width) ** 2
    at_ref = ((np.log(REFERENCE["shear2"]["nu"][0]) - np.log(NU) - shift) / width) ** 2
    return {"n_points": n_points, "dof": dof, "sigma_c_range": [0.09, 0.13],
            "chi2": chi2.tolist(), "sigma_c": [SIGMA_C] * len(nu),
            "beta_over_nu": [BETA_OVER_NU] * len(nu), "chi2_min": chi2_min,
            "nu_best": float(NU * np.exp(shift)), "scale": 1.1,
            "nu_interval": [float(NU * np.exp(shift - width * 1.1 ** 0.5)),
                            float(NU * np.exp(shift + width * 1.1 ** 0.5))],
            "sigma_c_best": SIGMA_C, "sigma_c_at_edge": extra.pop("edge", None),
            "delta_at_reference_nu": float(at_ref / 1.1), "sigma_c_at_reference_nu": SIGMA_C,
            "sigma_c_at_edge_at_reference_nu": None, **extra}


def make_nu_profile():
    nu = np.exp(np.linspace(np.log(0.25), np.log(8.0), 71))
    return {"nu": nu.tolist(), "reference_nu": REFERENCE["shear2"]["nu"][0],
            "level": "Delta chi2 / scale <= 1, scale = max(1, chi2_min/dof)",
            "windows": [nu_profile_window(nu, 16, 0.2, 0.05, edge="lower",
                                          selected_by=[{"x_max": 0.2, "L_min": 8}]),
                        nu_profile_window(nu, 24, 0.15, -0.03,
                                          selected_by=[{"x_max": 0.3, "L_min": 8}])],
            "reference_window": nu_profile_window(nu, 24, 0.15, 0.0, x_max=0.3,
                                                  sigma_c_centre=SIGMA_C)}


def make_profile():
    """A profile likelihood block (fss.profile) of a quadratic chi2 about the truth, with the
    correlation of Sigma_c and beta/nu that the real fits show."""
    sc = np.linspace(SIGMA_C - 0.04, SIGMA_C + 0.04, 41)
    nu = np.geomspace(0.3, 8.0, 25)
    bn = np.linspace(-1.0, 3.0, 33)
    s_sc, s_lnu, s_bn, rho = 0.006, 0.25, 0.08, 0.8
    d_sc = ((sc - SIGMA_C) / s_sc) ** 2
    d_nu = (((sc[:, None] - SIGMA_C) / s_sc) ** 2 + (np.log(nu[None, :] / NU) / s_lnu) ** 2)
    a, b = (sc[:, None] - SIGMA_C) / s_sc, (bn[None, :] - BETA_OVER_NU) / s_bn
    d_bn = (a * a - 2 * rho * a * b + b * b) / (1 - rho * rho)
    one = lambda x, d, lo, hi: {"x": x.tolist(), "delta": d.tolist(), "interval_68": [lo, hi],
                                "interval_95": [lo, hi], "open_68": [False, False], "open_95": [False, False]}
    return {"n_points": 24, "dof": 17, "chi2_min": 17.0, "scale": 1.0,
            "window": {"x_max": 0.2, "L_min": SIZES[0]},
            "sigma_c": one(sc, d_sc, SIGMA_C - s_sc, SIGMA_C + s_sc),
            "nu": one(nu, np.log(nu / NU) ** 2 / s_lnu ** 2, NU * np.exp(-s_lnu), NU * np.exp(s_lnu)),
            "beta_over_nu": one(bn, ((bn - BETA_OVER_NU) / s_bn) ** 2, BETA_OVER_NU - s_bn, BETA_OVER_NU + s_bn),
            "contour": {"sigma_c": sc.tolist(), "nu": nu.tolist(), "beta_over_nu": bn.tolist(),
                        "delta_sigma_c_nu": d_nu.ravel().tolist(), "delta_sigma_c_beta_over_nu": d_bn.ravel().tolist()}}


def make_fss(rng):
    scan = [e for x_max in (0.1, 0.15, 0.2, 0.3) for L_min in SIZES[:3]
            if (e := scan_entry(rng, x_max, L_min))]
    chosen = next(e for e in scan if e["x_max"] == 0.2 and e["L_min"] == SIZES[0])
    chosen["headline"] = True
    best = dict(chosen)
    best.update(sigma_c=SIGMA_C, nu=NU, beta_over_nu=BETA_OVER_NU)
    good = [e for e in scan if e["good"]]
    summary = {"n_good_fits": len(good),
               "rule": "scatter over good fits (chi2/n < 2.5) plus one standard deviation, as in the paper"}
    for k in ("sigma_c", "nu", "beta_over_nu"):
        vals = [e[k] for e in good]
        summary[k] = best[k]
        summary[k + "_err"] = float((max(vals) - min(vals)) / 2 + np.mean([e[k + "_err"] for e in good]))
    headline = {"window": best, "consistent": True, "n_acceptable_windows": sum(e["acceptable"] for e in scan),
                "n_windows": len(scan), "reason": None, "rule": "synthetic: the truth, not a fit",
                "bootstrap": {"n_resamples": 200, "n_ok": 200, "same_window_fraction": 0.8},
                "reference_comparison": None}
    for k, stat, sys_ in (("sigma_c", 0.004, 0.002), ("nu", 0.25, 0.1), ("beta_over_nu", 0.05, 0.02)):
        err = float(np.hypot(stat, sys_))
        headline[k] = {"value": best[k], "stat": stat, "sys": sys_, "err": err,
                       "interval_68": [best[k] - err, best[k] + err],
                       "interval_95": [best[k] - 1.96 * err, best[k] + 1.96 * err], "fit_err": stat,
                       "status": "measured", "open_68": [False, False], "open_95": [False, False]}
    return {"geometry": "shear", "dim": 2, "estimator": "mean_mle", "headline": headline,
            "scan": scan, "best": best, "summary": summary, "nu_profile": make_nu_profile(),
            "profile": make_profile(),
            "model_light": {"sigma_c": SIGMA_C + 0.003, "L": SIZES[-3:], "interval_68": [SIGMA_C - 0.006, SIGMA_C + 0.01],
                            "interval_95": [SIGMA_C - 0.015, SIGMA_C + 0.02], "n_resamples": 200, "n_ok": 190,
                            "triples": []},
            "warnings": [{"code": "paper_values_indistinguishable", "model": False,
                          "message": "synthetic: the data do not distinguish the paper's values"}],
            "bootstrap": {"n_resamples": 200, "level": 0.68,
                          "sigma_c": [0.106, 0.114], "nu": [1.6, 2.1], "beta_over_nu": [0.53, 0.61]},
            "hh_quality": {"sigma_c": 0.112, "nu": 1.75, "beta_over_nu": 0.56, "S": 1.1,
                           "sigma_c_err": 0.005, "nu_err": 0.2, "beta_over_nu_err": 0.04}}


def make_nu_j(points):
    phi = {L: [p["micro"]["phi_ms"]["mean"] for p in points if p["L"] == L] for L in SIZES}
    return {"geometry": "shear", "dim": 2, "phi_J": PHI_J, "phi_J_fitted": True, "nu_J": NU_J,
            "nu_J_err": 0.1, "L": SIZES, "phi_ms": [float(np.mean(phi[L])) for L in SIZES],
            "phi_ms_sem": [float(np.std(phi[L], ddof=1) / np.sqrt(len(phi[L]))) for L in SIZES]}


def make_analysis(seed=20240601):
    rng = np.random.default_rng(seed)
    points = [make_point(rng, L, s) for L in SIZES for s in SIGMAS]
    return {"schema": 1, "version": "yieldscale synthetic (plots/synthetic_analysis.py)",
            "source": f"synthetic, seed {seed}", "observable": "gamma_ms", "points": points,
            "fss": [make_fss(rng)], "nu_J": [make_nu_j(points)], "reference": REFERENCE,
            "warnings": ["synthetic data from a known scaling form, not a simulation"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir")
    parser.add_argument("--seed", type=int, default=20240601)
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, "analysis.json"), "w") as f:
        json.dump(make_analysis(args.seed), f, indent=1)


if __name__ == "__main__":
    main()
