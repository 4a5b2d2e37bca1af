"""What the data say about nu: the profile Delta chi^2(nu)/s of each fit window, with Sigma_c
(inside the window's Sigma range), beta/nu and the cubic minimised at every nu
(analysis.json fss.nu_profile, docs/analysis-json.md). Not a figure of the paper; it is how the
paper's statement "good scaling collapses are possible with nu from 1.2 to 2.2" (App. B) is
made quantitative. Below the dotted line (Delta = 1) is the one-standard-deviation range of nu;
the grey band is the paper's nu +- its uncertainty; the black dashed curve is the paper's
window (its Sigma_c, the widest X_max, every size). A label "Sigma_c at lower/upper edge" says
that at the minimum the profiled Sigma_c is pinned to the edge of the window's Sigma range.
"""
import numpy as np

from common import Drawn, Skip, new_figure

Y_MAX = 12.0


def figures(group):
    return [(f"nu_profile_{group.key}", lambda: draw(group))]


def delta(w):
    chi2 = np.array([np.nan if c is None else c for c in w["chi2"]], dtype=float)
    return (chi2 - w["chi2_min"]) / w["scale"]


def edge_note(w, group):
    """Where the profiled Sigma_c sits at the chi2 minimum when it is pinned to the window's edge."""
    edge = w.get("sigma_c_at_edge")
    return f", ${group.Sc}$ at {edge} edge" if edge else ""


def label(w, group):
    by = ", ".join(f"{s['x_max']:g}/{s['L_min']}" for s in w.get("selected_by", []))
    return f"$X_{{\\rm max}}/L_{{\\rm min}}$ {by} ({w['n_points']} pts{edge_note(w, group)})"


def draw(group):
    prof = (group.fss or {}).get("nu_profile")
    if not prof or not (prof.get("windows") or prof.get("reference_window")):
        raise Skip("no nu profile in analysis.json (fss.nu_profile: no window with dof >= 1)")
    nu = np.array(prof["nu"], dtype=float)
    fig, ax = new_figure(size=(8.2, 3.8))
    n_data = 0
    for w in prof.get("windows") or []:
        d = delta(w)
        ax.plot(nu, np.minimum(d, Y_MAX), "-", lw=1.2, label=label(w, group))
        n_data += int(np.isfinite(d).sum())
    ref_w = prof.get("reference_window")
    if ref_w:
        d = delta(ref_w)
        ax.plot(nu, np.minimum(d, Y_MAX), "k--", lw=1.5,
                label=f"paper's window ($X\\leq{ref_w['x_max']:g}$ about "
                      f"${group.Sc}={ref_w['sigma_c_centre']:g}$, {ref_w['n_points']} pts"
                      f"{edge_note(ref_w, group)})")
        n_data += int(np.isfinite(d).sum())
    ref = (group.reference or {}).get("nu")
    if ref:
        ax.axvspan(ref[0] - ref[1], ref[0] + ref[1], color="0.85", zorder=0, label="paper's $\\nu$")
    ax.axhline(1.0, color="k", ls=":", lw=1)
    ax.axhline(4.0, color="0.5", ls=":", lw=1)
    ax.set_xscale("log")
    ax.set_xlim(nu[0], nu[-1])
    ticks = [t for t in (0.3, 0.5, 0.7, 1, 1.5, 2, 3, 5, 8) if nu[0] <= t <= nu[-1]]
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"{t:g}" for t in ticks])
    ax.minorticks_off()
    ax.set_ylim(0, Y_MAX)
    ax.set_xlabel(r"$\nu$")
    ax.set_ylabel(r"$\Delta\chi^2 / s$")
    # The legend beside the axes, not over them: with ten windows it covered the curves' right
    # half, where the profiles of the small-X_max windows rise.
    ax.legend(fontsize=6, frameon=False, loc="upper left", bbox_to_anchor=(1.01, 1.0),
              borderaxespad=0.0)
    ax.set_title(f"{group.title}: profile of $\\chi^2$ in $\\nu$", fontsize=10)
    fig.tight_layout()
    caption = (f"Profile of chi^2 in nu per fit window ({group.estimator}): at each nu, Sigma_c "
               f"(within the window's Sigma range), beta/nu and the cubic are fitted; Delta chi^2 "
               f"is scaled by s = max(1, chi^2_min/dof). Dotted lines: Delta = 1 (one standard "
               f"deviation) and 4 (two); grey band: the paper's nu; black dashed: the paper's "
               f"window (its Sigma_c, the widest X_max); curves are cut at {Y_MAX:g}. "
               f"'Sigma_c at lower/upper edge': at the minimum the profiled Sigma_c is pinned to "
               f"the edge of the window's Sigma range (the window is not centred on its own "
               f"Sigma_c; the curve is conditional on that bound).")
    if ref and ref_w and ref_w.get("delta_at_reference_nu") is not None:
        caption += (f" At the paper's nu = {ref[0]:g} the paper's window is "
                    f"Delta = {ref_w['delta_at_reference_nu']:.2f} from its minimum.")
    return Drawn(fig, n_data, caption)
