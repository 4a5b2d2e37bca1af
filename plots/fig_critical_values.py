"""Figs. 8 (3D shear) and 9 (riverbed): the Levenberg-Marquardt critical values (a) nu,
(b) Sigma_c, (c) beta/nu and (d) chi^2/n vs L_min, one line per X_max, error bars = one
standard deviation of the fit (App. B). 2D shear gets the same figure (the paper: "not shown").

The grey band is the paper's value +- its uncertainty (analysis.json "reference"); the dotted
line in (d) is the good-fit threshold chi^2/n = 2.5 used by the summary rule.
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


def value_range(scan, key, ref):
    """y range of panels (a)-(c): the values of the good fits (chi2/n < GOOD_CHI2) and the paper's
    band, with a margin. A poor fit (nu = 50 +- 200 on a handful of points is common) or a large
    error bar would otherwise set the scale and flatten the fits that matter; it is cut off."""
    vals = [e[key] for e in scan if e.get(key) is not None and e.get("chi2_per_n") is not None
            and e["chi2_per_n"] < GOOD_CHI2]
    if ref:
        vals += [ref[0] - ref[1], ref[0] + ref[1]]
    if not vals:
        return None
    lo, hi = min(vals), max(vals)
    pad = 0.3 * (hi - lo) if hi > lo else 0.1 * abs(hi) or 1.0
    return lo - pad, hi + pad


def draw(group):
    scan = [e for e in (group.fss or {}).get("scan") or [] if e.get("converged")]
    if not scan:
        raise Skip("no converged fit in fss.scan")
    x_maxes = sorted({e["x_max"] for e in scan})
    sizes = sorted({e["L_min"] for e in scan})
    fig, axes = new_figure(2, 2, size=(7.0, 5.2), sharex=True)
    n_data = 0
    for ax, (key, label), letter in zip(axes.flat, panels(group), "abcd"):
        for i, x_max in enumerate(x_maxes):
            rows = sorted((e["L_min"], e[key], e.get(key + "_err")) for e in scan
                          if e["x_max"] == x_max and e.get(key) is not None)
            if not rows:
                continue
            L, v, err = zip(*rows)
            shift = 1 + 0.02 * (i - (len(x_maxes) - 1) / 2)  # keep error bars apart
            ax.errorbar(np.array(L) * shift, v, yerr=[e or 0.0 for e in err],
                        fmt=MARKERS[i % len(MARKERS)] + "-", ms=4, capsize=2, lw=1,
                        label=f"$X_{{\\rm max}}={x_max:g}$")
            n_data += len(rows)
        ref = (group.reference or {}).get(key)
        if ref:
            ax.axhspan(ref[0] - ref[1], ref[0] + ref[1], color="0.85", zorder=0, label="paper")
        if key == "chi2_per_n":
            ax.axhline(GOOD_CHI2, color="k", ls=":", lw=1)
        else:
            limits = value_range(scan, key, ref)
            if limits:
                ax.set_ylim(*limits)
        ax.set_ylabel(label)
        ax.set_title(f"({letter})", loc="left", fontsize=9)
    for ax in axes[1]:
        ax.set_xlabel(r"$L_{\rm min}$")
        ax.set_xticks(sizes)
        ax.set_xticklabels([str(s) for s in sizes])
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=len(labels), fontsize=7, frameon=False,
               bbox_to_anchor=(0.5, 0.95))
    fig.suptitle(f"{group.title}: critical values vs $L_{{\\rm min}}$", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.92))
    caption = (f"Critical values and chi^2/n of the converged scan fits vs L_min per X_max "
               f"({group.estimator}); grey: paper value +- uncertainty; dotted: chi^2/n = {GOOD_CHI2}; "
               f"the y ranges of (a)-(c) follow the good fits and the paper's band, points and "
               f"error bars beyond them are cut off.")
    return Drawn(fig, n_data, caption)
