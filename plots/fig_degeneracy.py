#!/usr/bin/python3
"""How well the headline window's data fix Sigma_c, and what it trades against (issue #32): the
profile likelihood of Sigma_c (all other parameters minimised at each Sigma_c) and the
(Sigma_c, beta/nu) and (Sigma_c, nu) contours, from analysis.json fss.profile
(docs/analysis-json.md "profile"). Delta chi^2 is scaled by s = max(1, chi^2_min/dof); the
68 % region is Delta <= 1 in one parameter, the contours are drawn at the 2-parameter 68 % and
95 % levels (2.30 and 5.99). The headline value is the cross; the model-light Sigma_c (curvature
sign change) is the vertical band when there is one.
"""
import numpy as np

from common import Drawn, Skip, new_figure

Y_MAX = 8.0


def figures(group):
    return [(f"sigma_c_profile_{group.key}", lambda: draw(group))]


def arr(v):
    return np.array([np.nan if x is None else x for x in v], dtype=float)


def draw(group):
    prof = (group.fss or {}).get("profile")
    if not prof:
        raise Skip("no profile likelihood in analysis.json (fss.profile: no headline window)")
    c = prof["contour"]
    sc, nu, bn = arr(c["sigma_c"]), arr(c["nu"]), arr(c["beta_over_nu"])
    d_nu = arr(c["delta_sigma_c_nu"]).reshape(len(sc), len(nu))
    d_bn = arr(c["delta_sigma_c_beta_over_nu"]).reshape(len(sc), len(bn))
    p1 = prof["sigma_c"]
    fig, axes = new_figure(1, 3, size=(10.5, 3.4))
    ax = axes[0]
    d1 = arr(p1["delta"])
    ax.plot(arr(p1["x"]), np.minimum(d1, Y_MAX), "-", color="C0", lw=1.5)
    ax.axhline(1.0, color="k", ls=":", lw=1)
    ax.axhline(3.84, color="0.5", ls=":", lw=1)
    ax.set_ylim(0, Y_MAX)
    ax.set_xlabel(f"${group.Sc}$")
    ax.set_ylabel(r"$\Delta\chi^2 / s$")
    ax.set_title(f"profile of ${group.Sc}$", fontsize=9)
    h = group.headline or {}
    value = (h.get("sigma_c") or {}).get("value")
    ml = (group.fss or {}).get("model_light") or {}
    for a in axes:
        if ml.get("interval_68"):
            a.axvspan(*ml["interval_68"], color="C2", alpha=0.15, lw=0, label="model-light 68 %")
        if value is not None:
            a.axvline(value, color="k", lw=0.8, ls="--")
    n_data = int(np.isfinite(d1).sum())
    for a, grid, d, name in ((axes[1], bn, d_bn, rf"${group.beta}/\nu$"), (axes[2], nu, d_nu, r"$\nu$")):
        if np.isfinite(d).any():
            a.contourf(sc, grid, d.T, levels=[0, 2.30, 5.99], colors=["C0", "#9ecae1"], alpha=0.8)
            a.contour(sc, grid, d.T, levels=[2.30, 5.99], colors="k", linewidths=0.6)
            n_data += int(np.isfinite(d).sum())
        a.set_xlabel(f"${group.Sc}$")
        a.set_ylabel(name)
    axes[2].set_yscale("log")
    best = (group.fss or {}).get("best") or {}
    if best.get("sigma_c") is not None:
        axes[1].plot(best["sigma_c"], best["beta_over_nu"], "kx", ms=7)
        axes[2].plot(best["sigma_c"], best["nu"], "kx", ms=7)
    axes[1].set_title(f"${group.Sc}$ against ${group.beta}/\\nu$", fontsize=9)
    axes[2].set_title(f"${group.Sc}$ against $\\nu$", fontsize=9)
    if ml.get("interval_68"):
        axes[0].legend(fontsize=7, frameon=False, loc="upper right")
    fig.suptitle(f"{group.title}: what the headline window's points say about ${group.Sc}$",
                 fontsize=10)
    fig.tight_layout()
    w = prof.get("window") or {}
    caption = (f"Profile likelihood on the headline window's {prof['n_points']} points "
               f"(X_max = {w.get('x_max')}, L_min = {w.get('L_min')}; generalised chi^2 with the "
               f"points' correlation, scaled by s = {prof['scale']:.3g}). Left: Delta chi^2/s "
               f"against Sigma_c with nu, beta/nu and the cubic minimised (dotted: 1 and 3.84, "
               f"the 68 % and 95 % levels). Middle and right: the 2-parameter 68 % (dark) and 95 % "
               f"(light) regions of (Sigma_c, beta/nu) and (Sigma_c, nu). Cross and dashed line: "
               f"the headline fit; green band: the model-light Sigma_c's 68 % interval. An "
               f"elongated region is the degeneracy: Sigma_c moves with beta/nu.")
    return Drawn(fig, n_data, caption)
