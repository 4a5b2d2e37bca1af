"""Fig. 5: (a) phi_ms vs Sigma per L; (b) phi_ms vs L per Sigma, inset phi_J - phi_ms vs L on
log-log axes with the line ~ L^(-1/nu_J). The dashed line is phi_J. Error bars = sem.

phi_J, nu_J and the size-averaged phi_ms(L) of the inset come from the nu_J entry of
analysis.json; without one the figures are drawn without phi_J and the inset.
"""
import numpy as np
from matplotlib.ticker import NullFormatter

from common import Drawn, MARKERS, Skip, need_sizes, new_figure, sigma_colors, size_colors


# Our phi_ms counts the whole height between wall and plate, boundary layers included (grains
# pack less densely next to a flat boundary), so phi_ms and phi_J lie below the paper's bulk values.
BOUNDARY_NOTE = ("phi_ms is the grain volume over the whole height from the wall to the plate, "
                 "including the looser layers next to both boundaries, so phi_ms, phi_J and "
                 "nu_J are not directly comparable with the paper's bulk 3D values "
                 "(phi_J about 0.643, nu_J about 0.8).")

def figures(group):
    return [(f"fig5a_{group.key}", lambda: draw_vs_sigma(group)),
            (f"fig5b_{group.key}", lambda: draw_vs_L(group))]


def phi_rows(group):
    rows = [(p["L"], p["sigma"], p["micro"]["phi_ms"]) for p in group.points
            if ((p.get("micro") or {}).get("phi_ms") or {}).get("mean") is not None]
    if not rows:
        raise Skip("no point has micro.phi_ms")
    return [(L, s, f["mean"], f.get("sem") or 0.0) for L, s, f in rows]


def mark_phi_j(ax, group):
    if group.nu_j and group.nu_j.get("phi_J") is not None:
        ax.axhline(group.nu_j["phi_J"], color="k", ls="--", lw=1, label=r"$\phi_J$")


def set_size_ticks(ax, sizes):
    """Log L axis ticked at the measured sizes."""
    ax.set_xscale("log")
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xticks(sizes)
    ax.set_xticklabels([str(L) for L in sizes])


def draw_vs_sigma(group):
    rows = phi_rows(group)
    if len({s for _, s, _, _ in rows}) < 2:
        raise Skip("needs >= 2 Sigma values with phi_ms")
    colors = size_colors(group.sizes)
    fig, ax = new_figure()
    for i, L in enumerate(group.sizes):
        r = sorted((s, m, e) for l, s, m, e in rows if l == L)
        if r:
            s, m, e = zip(*r)
            ax.errorbar(s, m, yerr=e, fmt=MARKERS[i % len(MARKERS)] + "-", color=colors[L], ms=4,
                        lw=0.8, capsize=2, label=f"$L={L}$")
    mark_phi_j(ax, group)
    ax.set_xlabel(f"${group.S}$")
    ax.set_ylabel(r"$\phi_{\rm ms}$")
    ax.set_title(group.title, fontsize=10)
    ax.legend(fontsize=7, frameon=False, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    return Drawn(fig, len(rows), f"(a) phi_ms vs {group.S_text} per L; dashed: phi_J. " + BOUNDARY_NOTE)


def draw_vs_L(group):
    """phi_ms vs L per Sigma, and beside it (its own panel, so it covers no data) phi_J - phi_ms
    vs L on log-log axes."""
    need_sizes(group, 2)
    rows = phi_rows(group)
    colors = sigma_colors(group.sigmas)
    fig, (ax, side) = new_figure(1, 2, size=(7.6, 3.6), gridspec_kw={"width_ratios": [1.6, 1]})
    for i, s in enumerate(group.sigmas):
        r = sorted((L, m, e) for L, si, m, e in rows if si == s)
        if r:
            L, m, e = zip(*r)
            ax.errorbar(L, m, yerr=e, fmt=MARKERS[i % len(MARKERS)] + "-", color=colors[s], ms=4,
                        lw=0.8, capsize=2, label=f"${group.S}={s:g}$")
    mark_phi_j(ax, group)
    set_size_ticks(ax, group.sizes)
    ax.set_xlabel("$L$")
    ax.set_ylabel(r"$\phi_{\rm ms}$")
    ax.set_title(f"(b) {group.title}", fontsize=10)
    ax.legend(fontsize=7, frameon=False, loc="lower right", ncol=2)
    n_inset = draw_inset(side, group)
    caption = f"(b) phi_ms vs L per {group.S_text}; dashed: phi_J. "
    if n_inset:
        caption += (f"Right (the paper's inset): phi_J - phi_ms vs L, line ~ L^(-1/nu_J) with "
                    f"nu_J = {group.nu_j['nu_J']:.3g} +- {group.nu_j.get('nu_J_err') or 0:.2g}. ")
    else:
        side.remove()
        caption += "No phi_J - phi_ms panel: analysis.json has no nu_J entry with phi_J, nu_J and phi_ms(L). "
    caption += BOUNDARY_NOTE
    fig.tight_layout()
    return Drawn(fig, len(rows) + n_inset, caption)


def draw_inset(ax, group):
    """phi_J - phi_ms(L) (log-log) and the line ~ L^(-1/nu_J); returns the points drawn."""
    nj = group.nu_j or {}
    if any(nj.get(k) is None for k in ("phi_J", "nu_J", "L", "phi_ms")):
        return 0
    L = np.array(nj["L"], dtype=float)
    d = nj["phi_J"] - np.array(nj["phi_ms"], dtype=float)
    err = np.array(nj.get("phi_ms_sem") or [0.0] * len(L), dtype=float)
    keep = d > 0
    if not keep.any():
        return 0
    ax.errorbar(L[keep], d[keep], yerr=err[keep], fmt="ko", ms=3, lw=0.8)
    slope = -1 / nj["nu_J"]
    amp = np.exp(np.mean(np.log(d[keep]) - slope * np.log(L[keep])))
    ax.plot(L[keep], amp * L[keep] ** slope, "k-", lw=1, label=f"slope ${slope:.2f}$")
    set_size_ticks(ax, [int(v) for v in L[keep]])
    ax.set_yscale("log")
    ax.set_xlabel("$L$")
    ax.set_ylabel(r"$\phi_J-\phi_{\rm ms}$")
    ax.set_title(r"$\phi_J-\phi_{\rm ms}$ vs $L$", fontsize=10)
    ax.legend(fontsize=8, frameon=False)
    return int(keep.sum())
