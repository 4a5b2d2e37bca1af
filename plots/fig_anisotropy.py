"""Fig. 6 (b-d, f-h): ensemble averages vs Sigma per L of sigma_xy/sigma_yy (with the force
balance line -Sigma), R_xy/R_yy (with -a Sigma, a = 0.33 in 2D and 0.4 in 3D, Sec. III B),
lambda_x = sigma_xx/sigma_yy - 1, rho_x = R_xx/R_yy - 1 and, in 3D, lambda_z and rho_z.
Top row stress, bottom row fabric, as in the paper. Error bars = sem of points[].micro.
The reference lines are drawn for simple shear only (they are simple-shear results).
"""
import numpy as np

from common import Drawn, MARKERS, Skip, new_figure, size_colors

FABRIC_SLOPE = {2: 0.33, 3: 0.4}
LABELS = {"sigma_xy_over_yy": r"$\sigma_{xy}/\sigma_{yy}$", "R_xy_over_yy": r"$R_{xy}/R_{yy}$",
          "lambda_x": r"$\lambda_x$", "rho_x": r"$\rho_x$",
          "lambda_z": r"$\lambda_z$", "rho_z": r"$\rho_z$"}


def figures(group):
    return [(f"fig6_{group.key}", lambda: draw(group))]


def layout(dim):
    stress, fabric = ["sigma_xy_over_yy", "lambda_x"], ["R_xy_over_yy", "rho_x"]
    if dim == 3:
        stress.append("lambda_z")
        fabric.append("rho_z")
    return [stress, fabric]


def series(group, key, L):
    rows = sorted((p["sigma"], f["mean"], f.get("sem") or 0.0) for p in group.points
                  if p["L"] == L and (f := (p.get("micro") or {}).get(key)) and f.get("mean") is not None)
    return list(zip(*rows)) if rows else None


def reference_line(ax, group, key):
    if group.riverbed or key not in ("sigma_xy_over_yy", "R_xy_over_yy"):
        return
    s = np.array([0, max(group.sigmas)])
    a = 1.0 if key == "sigma_xy_over_yy" else FABRIC_SLOPE.get(group.dim)
    label = f"$-{group.S}$" if a == 1.0 else f"$-{a:g}{group.S}$"
    ax.plot(s, -a * s, "k--", lw=1, label=label)
    ax.legend(fontsize=7, frameon=False, loc="lower left")


def draw(group):
    grid = layout(group.dim)
    colors = size_colors(group.sizes)
    ncols = len(grid[0])
    fig, axes = new_figure(2, ncols, size=(3.3 * ncols, 5.4), squeeze=False, sharex=True)
    n_data = 0
    for row, keys in zip(axes, grid):
        for ax, key in zip(row, keys):
            drawn_here = 0
            for i, L in enumerate(group.sizes):
                data = series(group, key, L)
                if data:
                    s, m, e = data
                    ax.errorbar(s, m, yerr=e, fmt=MARKERS[i % len(MARKERS)] + "-", color=colors[L],
                                ms=3, lw=0.8, capsize=1.5, label=f"$L={L}$" if key == "lambda_x" else None)
                    drawn_here += len(s)
            if drawn_here:
                reference_line(ax, group, key)
            else:
                ax.text(0.5, 0.5, "not measured", ha="center", va="center", transform=ax.transAxes)
            n_data += drawn_here
            ax.set_ylabel(LABELS[key])
    if n_data == 0:
        raise Skip("no point has stress or fabric fields in micro")
    for ax in axes[1]:
        ax.set_xlabel(f"${group.S}$")
    axes[0, 1].legend(fontsize=7, frameon=False)
    fig.suptitle(f"{group.title}: stress and fabric anisotropies at MS", fontsize=10)
    fig.tight_layout()
    caption = (f"Stress (top) and fabric (bottom) ratios vs {group.S_text} per L; dashed: "
               "-Sigma (force balance) and -a Sigma (paper: a = 0.33 in 2D, 0.4 in 3D).")
    return Drawn(fig, n_data, caption)
