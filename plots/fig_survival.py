"""Kaplan-Meier survival S(gamma_ms) = P(gamma_ms > gamma), beyond the paper: the
censoring-aware view of the Fig. 2a,b distributions (docs/protocol.md, "Ensemble analysis").

Same two Sigma values as Fig. 2a,b; one step curve per L from points[].km, the KM median
marked, and the exponential survival exp(-g/<g>_ML) dashed for comparison.
"""
import numpy as np

from common import Drawn, Skip, illustrative_sigmas, new_figure, size_colors


def figures(group):
    return [(f"km_{group.key}", lambda: draw(group))]


def draw(group):
    chosen, sigma_c, source = illustrative_sigmas(group)
    sides = [(side, s) for side, s in chosen.items() if s is not None]
    if not sides:
        raise Skip("no Sigma with trial values on either side of Sigma_c")
    colors = size_colors(group.sizes)
    fig, axes = new_figure(1, len(sides), size=(4.2 * len(sides), 3.6), squeeze=False)
    n_data = 0
    for ax, (side, sigma) in zip(axes[0], sides):
        for p in group.points:
            km = p.get("km") or {}
            if p["sigma"] != sigma or not km.get("t"):
                continue
            t = np.concatenate([[0.0], km["t"]])
            S = np.concatenate([[1.0], km["S"]])
            ax.step(t, S, where="post", color=colors[p["L"]], label=f"$L={p['L']}$")
            n_data += len(km["t"])
            if p.get("mean_mle"):
                ax.plot(t, np.exp(-t / p["mean_mle"]), "--", color=colors[p["L"]], lw=0.8)
            if p.get("median_km") is not None:
                ax.plot([p["median_km"]], [0.5], "o", color=colors[p["L"]], ms=4)
        rel = "<" if side == "below" else ">"
        ax.set_title(f"${group.S}={sigma:g} {rel} {group.Sc}$", fontsize=10)
        ax.set_yscale("log")
        ax.set_xlabel(f"${group.obs}$")
        ax.set_ylabel(f"$S({group.obs})$ (Kaplan-Meier)")
        ax.legend(fontsize=8, frameon=False)
    if n_data == 0:
        raise Skip("no Kaplan-Meier curve at the illustrative Sigma values")
    fig.tight_layout()
    caption = (f"Kaplan-Meier survival of {group.obs_text} per L ({group.title}); dots: KM median; "
               f"dashed: exponential with the ML mean; Sigma_c = {sigma_c:g} ({source}).")
    return Drawn(fig, n_data, caption)
