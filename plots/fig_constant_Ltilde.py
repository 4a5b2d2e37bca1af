"""Fig. 10 (App. C): <gamma_ms>^-1 vs Sigma at constant L~^-1 = L^-1/|Sigma - Sigma_c|^nu,
data within 10% of each L~^-1 value, with the curves A |Sigma - Sigma_c|^beta where
A = f_+(L~^-1) above and f_-(L~^-1) below Sigma_c, read off the fitted collapse (Figs. 2d, 3b).

Bins are chosen from the data: greedily, the point whose L~^-1 has the most other points within
10% is a bin centre; a bin needs >= 2 points; at most MAX_BINS bins. A branch gets its curve only
where its L~^-1 lies in the range the fit covers (the cubic is not extrapolated). The dashed
line is the large-L limit of Fig. 2d's inset.
"""
import numpy as np

from common import Drawn, MARKERS, Skip, new_figure, plt
from scaling import Collapse

MAX_BINS = 6
TOLERANCE = 0.1


def figures(group):
    return [(f"fig10_{group.key}", lambda: draw(group))]


def constant_bins(c):
    """[(centre, [(point, <g>), ...])] with every member within 10% of the centre."""
    left = [(p, g, c.u(p)) for p, g, _ in c.data]
    bins = []
    while left and len(bins) < MAX_BINS:
        members = {id(p): [m for m in left if abs(m[2] / u - 1) <= TOLERANCE] for p, _, u in left}
        centre = max(left, key=lambda m: len(members[id(m[0])]))
        chosen = members[id(centre[0])]
        if len(chosen) < 2:
            break
        bins.append((centre[2], [(p, g) for p, g, _ in chosen]))
        taken = {id(m[0]) for m in chosen}
        left = [m for m in left if id(m[0]) not in taken]
    return bins


def in_range(c, u, sign):
    rng = c.u_range(sign)
    return rng is not None and rng[0] * (1 - TOLERANCE) <= u <= rng[1] * (1 + TOLERANCE)


def draw(group):
    c = Collapse(group)
    bins = constant_bins(c)
    if not bins:
        raise Skip("no two points share L^-1/|Sigma-Sigma_c|^nu within 10%")
    cmap = plt.get_cmap("plasma")
    fig, ax = new_figure(size=(5.6, 3.8))
    n_data = 0
    for i, (u, members) in enumerate(sorted(bins, key=lambda b: b[0])):
        color = cmap(0.85 * i / max(len(bins) - 1, 1))
        sig = [p["sigma"] for p, _ in members]
        ax.plot(sig, [1 / g for _, g in members], MARKERS[i % len(MARKERS)], color=color, ms=5,
                label=f"$\\tilde L^{{-1}}={u:.3g}$")
        n_data += len(members)
        for sign in (1, -1):
            side = [s for s in sig if (s - c.sigma_c) * sign > 0]
            if side and in_range(c, u, sign):
                far = max(abs(s - c.sigma_c) for s in side) * 1.15
                d = np.linspace(0, far, 40)
                ax.plot(c.sigma_c + sign * d, c.f_branch(u, sign) * d ** c.beta, "-", color=color, lw=1)
    u_lo = c.u_range(-1)
    if u_lo:
        s = np.linspace(min(group.sigmas), c.sigma_c, 50)
        ax.plot(s, c.f_branch(u_lo[0], -1) * (c.sigma_c - s) ** c.beta, "k--", lw=1,
                label="large-$L$ limit")
    ax.axvline(c.sigma_c, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel(f"${group.S}$")
    ax.set_ylabel(f"${group.mean_obs}^{{-1}}$")
    ax.set_title(f"{group.title}: constant $\\tilde L^{{-1}}=L^{{-1}}/|{group.S}-{group.Sc}|^{{\\nu}}$"
                 + ("\n(paper's critical values held fixed)" if c.fixed else ""), fontsize=9)
    ax.legend(fontsize=7, frameon=False, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    source = ("the collapse with the paper's critical values held fixed (no accepted fit of our "
              "own; only the cubic is fitted)") if c.fixed else "the best fit of the collapse"
    caption = (f"<{group.obs_text}>^-1 vs {group.S_text} for points within 10% of a common "
               f"L^-1/|Sigma-Sigma_c|^nu; solid: A|Sigma-Sigma_c|^beta with A read off {source}.")
    return Drawn(fig, n_data, caption)
