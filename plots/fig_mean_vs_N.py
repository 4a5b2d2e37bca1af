"""Figs. 2c (3D shear), 3a (2D shear), 4a (riverbed): <gamma_ms> vs N = L^d (riverbed
<delta_ms> vs N = 5L), one line per Sigma, error bars = standard error; solid (dashed) lines
for |Sigma - Sigma_c|/Sigma_c below (above) 0.5, as in the paper's captions.

The per-point mean is the one the FSS fit used (fss.estimator), the plain mean without a fit.
"""
from common import Drawn, MARKERS, log_yerr, need_sizes, new_figure, paper_number, sigma_colors


def figures(group):
    number = paper_number(group)
    panel = "c" if number == 2 else "a"
    return [(f"fig{number}{panel}_{group.key}", lambda: draw(group))]


def draw(group):
    need_sizes(group, 2)
    sigma_c, source = group.sigma_c()
    colors = sigma_colors(group.sigmas)
    fig, ax = new_figure(size=(5.6, 3.8))
    n_data = 0
    for i, sigma in enumerate(group.sigmas):
        rows = sorted((p["L"], *group.mean_sem(p)) for p in group.points if p["sigma"] == sigma)
        rows = [r for r in rows if r[1] is not None and r[1] > 0]
        if not rows:
            continue
        near = sigma_c is None or abs(sigma - sigma_c) / sigma_c < 0.5
        ax.errorbar([group.n_grains(L) for L, _, _ in rows], [g for _, g, _ in rows],
                    yerr=log_yerr([g for _, g, _ in rows], [e for _, _, e in rows]), fmt=MARKERS[i % len(MARKERS)],
                    ls="-" if near else "--", color=colors[sigma], ms=4, capsize=2,
                    label=f"${group.S}={sigma:g}$")
        n_data += len(rows)
    ax.set_xscale("log")
    ax.set_yscale("log")
    # Ticks at the sizes run, plain numbers (log minor labels like 3x10^1 4x10^1 collide).
    ns = sorted({group.n_grains(p["L"]) for p in group.points})
    ax.set_xticks(ns)
    ax.set_xticks([], minor=True)
    ax.set_xticklabels([f"{n:g}" for n in ns])
    ax.set_xlabel(group.n_label)
    ax.set_ylabel(f"${group.mean_obs}$")
    ax.set_title(group.title, fontsize=10)
    ax.legend(fontsize=7, frameon=False, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.tight_layout()
    where = f"Sigma_c = {sigma_c:g} ({source})" if sigma_c is not None else "no Sigma_c"
    caption = (f"<{group.obs_text}> ({group.estimator}) vs N per {group.S_text}, error bars = sem; "
               f"solid: |X| < 0.5, dashed: |X| > 0.5 with {where}.")
    return Drawn(fig, n_data, caption)
