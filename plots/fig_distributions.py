"""Fig. 2a,b: distributions P(gamma_ms) for one Sigma below and one above Sigma_c, several L,
with the exponential form <g>^-1 exp(-g/<g>) the paper compares them to (Sec. III A).

Histograms hold the MS (uncensored) trials, normalised by all n trials, so censored mass is
missing rather than piled at gamma_max; the legend counts the censored trials. The dashed
exponential uses the censoring-aware ML mean sum(gamma)/n_ms.
"""
import numpy as np

from common import Drawn, Skip, illustrative_sigmas, log_yerr, new_figure, size_colors, MARKERS


def figures(group):
    return [(f"fig2{panel}_{group.key}", lambda side=side: draw(group, side))
            for panel, side in (("a", "below"), ("b", "above"))]


def draw(group, side):
    chosen, sigma_c, source = illustrative_sigmas(group)
    sigma = chosen[side]
    if sigma is None:
        raise Skip(f"no point with trial values {side} {source} Sigma_c = {sigma_c:g}")
    points = [p for p in group.points if p["sigma"] == sigma and p.get("gammas")]
    colors = size_colors(group.sizes)
    fig, ax = new_figure()
    g_max = max(max(p["gammas"]) for p in points)
    bins = np.linspace(0, g_max, 16)
    n_data = 0
    for i, p in enumerate(points):
        g = np.array(p["gammas"], dtype=float)
        ms = g[~np.array(p["censored"], dtype=bool)]
        counts, edges = np.histogram(ms, bins=bins)
        density = counts / (len(g) * np.diff(edges))
        centres = 0.5 * (edges[1:] + edges[:-1])
        keep = counts > 0
        label = f"$L={p['L']}$" + (f" ({p['n_censored']} cens.)" if p.get("n_censored") else "")
        # Counting (Poisson) error of each bin: sqrt(count), on the same normalisation.
        err = np.sqrt(counts) / (len(g) * np.diff(edges))
        ax.errorbar(centres[keep], density[keep], yerr=log_yerr(density[keep], err[keep]),
                    fmt=MARKERS[i % len(MARKERS)], color=colors[p["L"]], label=label, ms=5,
                    lw=0.8, capsize=2)
        n_data += int(keep.sum())
        if p.get("mean_mle"):
            m = p["mean_mle"]
            ax.plot(bins, np.exp(-bins / m) / m, "--", color=colors[p["L"]], lw=1)
    if n_data == 0:
        raise Skip(f"no uncensored trial at Sigma = {sigma:g}")
    ax.set_yscale("log")
    ax.set_xlabel(f"${group.obs}$")
    ax.set_ylabel(f"$P({group.obs})$")
    rel = "<" if side == "below" else ">"
    ax.set_title(f"{group.title}: ${group.S}={sigma:g} {rel} {group.Sc}$", fontsize=10)
    ax.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    caption = (f"P({group.obs_text}) at {group.S_text} = {sigma:g} ({side} the {source} "
               f"{group.S_text}_c = {sigma_c:g}); "
               "error bars: counting errors sqrt(n) of each bin; "
               "dashed: exponential with the ML mean.")
    return Drawn(fig, n_data, caption)
