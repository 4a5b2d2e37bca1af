"""Figs. 2d (3D shear), 3b (2D shear), 4b (riverbed): the two-branch collapse
<g>^-1/|Sigma - Sigma_c|^beta vs L^-1/|Sigma - Sigma_c|^nu (paper Eq. 1), with the fitted
f_+- and, inset, <g>^-1 vs Sigma per L with the large-L limit; and Fig. 7: the one-branch
collapse <g>^-1 L^(beta/nu) vs (Sigma - Sigma_c) L^(1/nu) with the fitted cubic g (Eq. B1).

Both use fss.best. Large-L limit (inset): <g>^-1 = A_- |Sigma - Sigma_c|^beta below Sigma_c and
0 above, with A_- = f_-(u) at the smallest u = L^-1/|Sigma - Sigma_c|^nu the fit covers (the
cubic cannot be extrapolated to u -> 0). Filled markers: points inside the fit window; error
bars: the standard error of the estimator, propagated.
"""
import numpy as np

from common import Drawn, MARKERS, log_yerr, new_figure, paper_number, size_colors
from scaling import Collapse


def figures(group):
    number = paper_number(group)
    panel = "d" if number == 2 else "b"
    return [(f"fig{number}{panel}_{group.key}", lambda: draw_two_branch(group)),
            (f"fig7_{group.key}", lambda: draw_one_branch(group))]


def fit_label(group, c):
    label = (f"${group.beta}/\\nu={c.bn:.2f}$, $\\nu={c.nu:.2f}$, "
             f"${group.Sc}={c.sigma_c:.3f}$ ({group.estimator})")
    if c.fixed:  # no accepted fit: the paper's values, only the cubic fitted
        label += f"\npaper's values held fixed, $\\chi^2/n={c.best['chi2_per_n']:.2f}$"
    return label


def which_fit(c):
    if c.fixed:
        return ("the paper's critical values held fixed (no accepted fit of our own; only the cubic "
                f"is fitted, chi2/n = {c.best['chi2_per_n']:.2f})")
    return "the headline window's fit"


def window_text(c):
    """X_max and L_min of the fit; the paper's-values check uses every size (L_min null)."""
    L_min = c.best.get("L_min")
    return f"X_max = {c.best['x_max']}, " + (f"L_min = {L_min}" if L_min is not None else "all sizes")


def dS(group, c):
    return f"|{group.S}-{group.Sc}|"


def plot_points(ax, group, c, xy):
    """Plot every point of c.data at xy(p, g, e) -> (x, y, yerr), markers and colours per L,
    filled inside the fit window and open outside; both callers draw a log y axis. Returns the
    number of points."""
    colors = size_colors(group.sizes)
    for i, L in enumerate(group.sizes):
        label = f"$L={L}$"
        for inside in (True, False):
            rows = [xy(p, g, e) for p, g, e in c.data if p["L"] == L and c.in_fit(p) == inside]
            if rows:
                x, y, err = zip(*rows)
                ax.errorbar(x, y, yerr=log_yerr(y, err), fmt=MARKERS[i % len(MARKERS)],
                            color=colors[L], ms=4, lw=0.8, mfc=colors[L] if inside else "none",
                            label=label)
                label = None
    return len(c.data)


def draw_two_branch(group):
    c = Collapse(group)

    def xy(p, g, e):
        y = (1 / g) / abs(p["sigma"] - c.sigma_c) ** c.beta
        return c.u(p), y, (y * e / g if e else 0.0)

    fig, ax = new_figure(size=(5.8, 4.2))
    n_data = plot_points(ax, group, c, xy)
    for sign, style, name in ((1, "-", "f_+"), (-1, "--", "f_-")):
        rng = c.u_range(sign)
        if rng:
            u = np.geomspace(*rng, 60)
            ax.plot(u, [c.f_branch(v, sign) for v in u], style, color="k", lw=1.2, label=f"${name}$")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(f"$L^{{-1}}/{dS(group, c)}^{{\\nu}}$")
    ax.set_ylabel(f"${group.mean_obs}^{{-1}}/{dS(group, c)}^{{{group.beta}}}$")
    # The title over the whole figure, wrapped, so it fits however long the fit label is (inside
    # the axes' width it was clipped at both ends).
    fig.suptitle(f"{group.title}\n" + fit_label(group, c), fontsize=8, x=0.5, ha="center")
    ax.legend(fontsize=7, frameon=False, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    draw_inset(ax.inset_axes([1.08, 0.04, 0.5, 0.42]), group, c)
    n_lines = 2 + fit_label(group, c).count("\n")
    fig.subplots_adjust(left=0.14, right=0.66, bottom=0.13, top=0.95 - 0.04 * n_lines)
    caption = (f"Two-branch collapse of <{group.obs_text}>^-1 with {which_fit(c)} ({window_text(c)}); "
               f"filled: the {len(c.fitted_x)} points "
               f"in the fit window (the fit reports n_points = {c.best.get('n_points')}). "
               f"Inset: <{group.obs_text}>^-1 vs {group.S_text} per L, dashed: large-L limit "
               f"(cut at the top of the data's range).")
    return Drawn(fig, n_data, caption)


def draw_inset(ax, group, c):
    """<g>^-1 vs Sigma at constant L, and the large-L limit A_-|Sigma - Sigma_c|^beta."""
    colors = size_colors(group.sizes)
    values = []
    for L in group.sizes:
        rows = sorted((p["sigma"], 1 / g) for p, g, _ in c.data if p["L"] == L)
        ax.plot(*zip(*rows), ".-", color=colors[L], ms=3, lw=0.8)
        values += [v for _, v in rows]
    u_lo = c.u_range(-1)
    sigmas = np.array(group.sigmas)
    if u_lo:
        a_minus = c.f_branch(u_lo[0], -1)
        s = np.linspace(sigmas.min(), c.sigma_c, 50)
        ax.plot(s, a_minus * (c.sigma_c - s) ** c.beta, "k--", lw=1)
        ax.plot([c.sigma_c, sigmas.max()], [0, 0], "k--", lw=1)
    # The y range is the data's: the limit grows without bound as Sigma falls below Sigma_c
    # (A_- |Sigma - Sigma_c|^beta with a large A_-), and left to autoscale it squashed the data
    # into the bottom tenth of the inset. The dashed curve is cut at the top instead.
    if values:
        lo, hi = min(0.0, min(values)), max(values)
        pad = 0.08 * (hi - lo) if hi > lo else 1.0
        ax.set_ylim(lo - pad, hi + pad)
    ax.set_xlabel(f"${group.S}$", fontsize=7, labelpad=1)
    ax.set_ylabel(f"${group.mean_obs}^{{-1}}$", fontsize=7, labelpad=1)
    ax.tick_params(labelsize=6)


def draw_one_branch(group):
    c = Collapse(group)

    def xy(p, g, e):
        y = (1 / g) * p["L"] ** c.bn
        return c.x(p), y, (y * e / g if e else 0.0)

    fig, ax = new_figure(size=(5.4, 3.8))
    n_data = plot_points(ax, group, c, xy)
    x = np.linspace(*c.x_range, 80)
    ax.plot(x, [c.G(v) for v in x], "k-", lw=1.2, label="cubic fit $g$")
    ax.set_yscale("log")
    ax.set_xlabel(f"$({group.S}-{group.Sc})L^{{1/\\nu}}$")
    ax.set_ylabel(f"${group.mean_obs}^{{-1}}L^{{{group.beta}/\\nu}}$")
    ax.set_title(f"{group.title}: " + fit_label(group, c), fontsize=8)
    ax.legend(fontsize=7, frameon=False, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    caption = (f"One-branch collapse (Eq. B1) with {which_fit(c)}, cubic g over the fitted range "
               f"({window_text(c)}); filled: points in the fit.")
    return Drawn(fig, n_data, caption)
