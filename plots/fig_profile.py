"""Displacement profile by height (docs/boundaries.md): the shear stage's mean x displacement of
a grain per height band y/h, over the plate's, pooled over a point's trials, per Sigma at the
largest L; the straight line is a linear no-slip profile. The caption gives the wall's and the
plate's slip (the two bands next to each boundary extrapolated to it; <= 0: no slip).
Not a figure of the paper, which only states that its profiles are linear on both sides of
Sigma_c; ours curve in flow (the drag acts on absolute velocities).
"""
from common import Drawn, MARKERS, Skip, new_figure, sigma_colors


def figures(group):
    if group.riverbed:
        return []
    return [(f"profile_{group.key}", lambda: draw(group))]


def draw(group):
    rows = [p for p in group.points if p.get("flow_profile")]
    if not rows:
        raise Skip("no point recorded a displacement profile (a store made before profiles "
                   "were recorded, or no plate motion)")
    L = max(p["L"] for p in rows)
    rows = sorted((p for p in rows if p["L"] == L), key=lambda p: p["sigma"])
    colors = sigma_colors([p["sigma"] for p in rows])
    fig, ax = new_figure()
    ax.plot([0, 1], [0, 1], color="0.5", lw=1, ls="--", label="no slip, linear")
    slips = []
    for i, p in enumerate(rows):
        f = p["flow_profile"]
        ax.plot(f["u"], f["y"], MARKERS[i % len(MARKERS)] + "-", color=colors[p["sigma"]], ms=4,
                lw=0.9, label=f"${group.S}={p['sigma']:g}$ ({f['n']})")
        slips.append(f"{p['sigma']:g}: wall {f['wall_slip']:+.2f}, plate {f['plate_slip']:+.2f}")
    ax.set_xlabel(r"$u(y)\,/\,U_{\rm plate}$")
    ax.set_ylabel(r"$y / h$")
    ax.set_xlim(-0.05, 1.1)
    ax.set_ylim(0, 1)
    ax.set_title(f"{group.title}, L = {L}: displacement profile", fontsize=10)
    ax.legend(fontsize=7, frameon=False, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    caption = (f"Mean x displacement of the grains in 8 height bands over the shear stage, divided "
               f"by the plate's, pooled over each point's trials (in brackets), L = {L}; dashed: "
               f"the linear no-slip profile. Slips (fractions of the plate's displacement; <= 0: "
               f"none) by {group.S_text}: " + "; ".join(slips) + ". Curvature in flow comes from "
               "the drag on absolute velocities (docs/boundaries.md).")
    return Drawn(fig, sum(len(p["flow_profile"]["u"]) for p in rows), caption)
