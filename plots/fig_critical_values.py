"""Figs. 8 (3D shear) and 9 (riverbed): the Levenberg-Marquardt critical values (a) nu,
(b) Sigma_c, (c) beta/nu and (d) chi^2/n vs L_min, one line per X_max, error bars = one
standard deviation of the fit (App. B). 2D shear gets the same figure (the paper: "not shown").

The grey band is the paper's value +- its uncertainty (analysis.json "reference"); the dotted
line in (d) is the good-fit threshold chi^2/n = 2.5. Filled markers: acceptable windows (the
headline rule's, docs/analysis-json.md); open: fitted but not acceptable; the star is the
headline window. When no window is acceptable, panels (a)-(c) say so instead of showing
rejected values on an empty scale.
"""
import numpy as np

from common import Drawn, MARKERS, Skip, new_figure

GOOD_CHI2 = 2.5


def figures(group):
    number = 9 if group.riverbed else 8
    return [(f"fig{number}_{group.key}", lambda: draw(group))]


def panels(group):
    return [("nu", r"$\nu$"), ("sigma_c", f"${group.Sc}$"),
            ("beta_over_nu", f"${group.beta}/\\nu$"), ("chi2_per_n", r"$\chi^2/n$")]


def accepted(e):
    """Acceptable for the headline (analyses with the flag), else good by chi2/n (older ones)."""
    if "acceptable" in e:
        return bool(e["acceptable"])
    return e.get("chi2_per_n") is not None and e["chi2_per_n"] < GOOD_CHI2


def value_range(scan, key, ref):
    """y range of panels (a)-(c): the values of the acceptable fits and the paper's band, with a
    margin. A poor fit (nu = 50 +- 200 on a handful of points is common) or a large error bar
    would otherwise set the scale and flatten the fits that matter; it is cut off."""
    vals = [e[key] for e in scan if e.get(key) is not None and accepted(e)]
    if ref:
        vals += [ref[0] - ref[1], ref[0] + ref[1]]
    if not vals:
        return None
    lo, hi = min(vals), max(vals)
    pad = 0.3 * (hi - lo) if hi > lo else 0.1 * abs(hi) or 1.0
    return lo - pad, hi + pad


def mark_beyond(ax, L, v, limits, color, row):
    """Values outside the y range of a panel (poor fits, nu = 50 +- 200 and the like): a triangle
    at the panel's edge, pointing out, with the value beside it (one text row per X_max, `row`,
    so the values of several windows at one L_min do not overprint), so no fitted window
    disappears. Returns how many were marked."""
    lo, hi = limits
    trans = ax.get_xaxis_transform()  # x in data, y in axes coordinates
    n = 0
    for x, y in zip(L, v):
        if lo <= y <= hi:
            continue
        top = y > hi
        ax.plot([x], [0.97 if top else 0.03], "^" if top else "v", ms=5, color=color,
                mfc="none", transform=trans, clip_on=False, zorder=4)
        ax.text(x, 0.89 - 0.07 * row if top else 0.11 + 0.07 * row, f"{y:.3g}", transform=trans,
                fontsize=6, color=color, ha="center", va="center")
        n += 1
    return n


def draw(group):
    scan = [e for e in (group.fss or {}).get("scan") or []
            if e.get("converged") and (e.get("dof") or 0) >= 1]
    if not scan:
        raise Skip("no converged fit in fss.scan")
    any_accepted = any(accepted(e) for e in scan)
    headline = next((e for e in scan if e.get("headline")), None)
    x_maxes = sorted({e["x_max"] for e in scan})
    sizes = sorted({e["L_min"] for e in scan})
    fig, axes = new_figure(2, 2, size=(7.0, 5.2), sharex=True)
    n_data = 0
    n_beyond = 0
    for ax, (key, label), letter in zip(axes.flat, panels(group), "abcd"):
        ref = (group.reference or {}).get(key)
        limits = value_range(scan, key, ref) if key != "chi2_per_n" else None
        if key != "chi2_per_n" and not any_accepted:
            ax.text(0.5, 0.5, "no acceptable fit in the scan\n(why: the scan table of the report)",
                    transform=ax.transAxes, ha="center", va="center", fontsize=8, color="0.3")
        for i, x_max in enumerate(x_maxes):
            rows = sorted((e["L_min"], e[key], e.get(key + "_err"), accepted(e)) for e in scan
                          if e["x_max"] == x_max and e.get(key) is not None)
            if key != "chi2_per_n" and not any_accepted:
                rows = []
            if not rows:
                continue
            L, v, err, ok = zip(*rows)
            shift = 1 + 0.02 * (i - (len(x_maxes) - 1) / 2)  # keep error bars apart
            line = ax.errorbar(np.array(L) * shift, v, yerr=[e or 0.0 for e in err],
                               fmt=MARKERS[i % len(MARKERS)] + "-", ms=4, capsize=2, lw=1,
                               mfc="none", label=f"$X_{{\\rm max}}={x_max:g}$")
            color = line[0].get_color()
            filled = [(Li * shift, vi) for Li, vi, oki in zip(L, v, ok) if oki]
            if filled:
                ax.plot(*zip(*filled), MARKERS[i % len(MARKERS)], ms=4, color=color)
            if limits:
                n_beyond += mark_beyond(ax, np.array(L) * shift, v, limits, color, i)
            n_data += len(rows)
        if headline is not None and headline.get(key) is not None and (any_accepted or key == "chi2_per_n"):
            i = x_maxes.index(headline["x_max"])
            shift = 1 + 0.02 * (i - (len(x_maxes) - 1) / 2)
            ax.plot([headline["L_min"] * shift], [headline[key]], "*", ms=12, mfc="none", mec="k",
                    mew=1.2, label="headline window", zorder=5)
        if ref:
            ax.axhspan(ref[0] - ref[1], ref[0] + ref[1], color="0.85", zorder=0, label="paper")
        if key == "chi2_per_n":
            ax.axhline(GOOD_CHI2, color="k", ls=":", lw=1)
        elif limits:
            ax.set_ylim(*limits)
        ax.set_ylabel(label)
        ax.set_title(f"({letter})", loc="left", fontsize=9)
    for ax in axes[1]:
        ax.set_xlabel(r"$L_{\rm min}$")
        ax.set_xticks(sizes)
        ax.set_xticklabels([str(s) for s in sizes])
    handles, labels = (axes[0, 0] if any_accepted else axes[1, 1]).get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=len(labels), fontsize=7, frameon=False,
               bbox_to_anchor=(0.5, 0.95))
    fig.suptitle(f"{group.title}: critical values vs $L_{{\\rm min}}$", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.92))
    caption = (f"Critical values and chi^2/n of the converged scan fits vs L_min per X_max "
               f"({group.estimator}); filled: acceptable windows, open: fitted but not acceptable, "
               f"star: the headline window; grey: paper value +- uncertainty; dotted: chi^2/n = "
               f"{GOOD_CHI2}; the y ranges of (a)-(c) follow the acceptable fits and the paper's band: "
               f"a value beyond them is a triangle at the panel's edge with the value beside it, "
               f"error bars beyond them run to the edge.")
    if n_beyond:
        caption += f" {n_beyond} value{'s' if n_beyond > 1 else ''} beyond the y range marked so."
    if not any_accepted:
        caption += " No window is acceptable, so (a)-(c) show no values (the scan table says why)."
    return Drawn(fig, n_data, caption)
