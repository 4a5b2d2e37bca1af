"""Shared pieces of the report figures: the per-(geometry, dim) data group, the paper's
symbols in mathtext, colours per L, and the Skip/Drawn results every figure returns.

Symbols follow Clark et al., "Critical scaling near the yielding transition in granular
media": simple shear uses Sigma, gamma_ms, N = L^d (Figs. 2, 3); the riverbed uses
Sigma', delta_ms, beta', N = 5L (Fig. 4).
"""
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

DPI = 110
FIGSIZE = (4.8, 3.6)
MARKERS = "os^Dv<>ph*"
# Per-point estimators and the standard error that goes with each (analysis-json.md).
SEM_OF = {"mean": "sem", "mean_mle": "sem_mle"}


class Skip(Exception):
    """The data cannot support a figure; the message is the reason given in the manifest."""


@dataclass
class Drawn:
    """A finished figure, the number of measured data points it shows, and its caption."""
    fig: object
    n_data_points: int
    caption: str


@dataclass
class Group:
    """All of analysis.json that belongs to one (geometry, dim)."""
    geometry: str
    dim: int
    points: list
    fss: dict | None = None
    nu_j: dict | None = None
    reference: dict | None = None

    @property
    def key(self):
        return f"{self.geometry}{self.dim}d"

    @property
    def riverbed(self):
        return self.geometry == "riverbed"

    @property
    def title(self):
        if self.riverbed:
            return "2D riverbed"
        if self.geometry == "periodic_shear":
            return f"{self.dim}D wall-free simple shear"
        return f"{self.dim}D simple shear"

    # --- symbols (mathtext, without the surrounding $) ---
    @property
    def S(self):
        return r"\Sigma'" if self.riverbed else r"\Sigma"

    @property
    def Sc(self):
        return r"\Sigma'_c" if self.riverbed else r"\Sigma_c"

    @property
    def beta(self):
        return r"\beta'" if self.riverbed else r"\beta"

    @property
    def obs(self):
        return r"\delta_{\rm ms}" if self.riverbed else r"\gamma_{\rm ms}"

    @property
    def obs_text(self):
        """The observable's name in plain text (captions, tables)."""
        return "delta_ms" if self.riverbed else "gamma_ms"

    @property
    def S_text(self):
        return "Sigma'" if self.riverbed else "Sigma"

    @property
    def mean_obs(self):
        return rf"\langle {self.obs} \rangle"

    @property
    def n_label(self):
        return r"$N=5L$" if self.riverbed else rf"$N=L^{self.dim}$"

    def n_grains(self, L):
        return 5 * L if self.riverbed else L ** self.dim

    # --- data ---
    @property
    def sizes(self):
        return sorted({p["L"] for p in self.points})

    @property
    def sigmas(self):
        return sorted({p["sigma"] for p in self.points})

    @property
    def estimator(self):
        """The per-point mean the FSS fit used (mean_mle, ...); the plain mean without a fit."""
        return (self.fss or {}).get("estimator") or "mean"

    def mean_sem(self, p):
        """(<g>, e) of a point with the fit's estimator; e is None where it has none."""
        value = p.get(self.estimator)
        sem_key = SEM_OF.get(self.estimator)
        return value, (p.get(sem_key) if sem_key else None)

    @property
    def summary(self):
        return (self.fss or {}).get("summary")

    @property
    def headline(self):
        """The headline block (docs/analysis-json.md), None in analyses made before it existed."""
        return (self.fss or {}).get("headline")

    def has_estimate(self):
        """Whether the analysis has critical values of its own: the headline's (the summary's in
        an analysis.json without a headline block)."""
        h = self.headline
        if h is not None:
            return isinstance(h.get("sigma_c"), dict) and h["sigma_c"].get("value") is not None
        return bool(self.summary and self.summary.get("sigma_c") is not None)

    def sigma_c(self):
        """(Sigma_c, where it came from): the headline (or FSS summary), else the paper's value."""
        h = self.headline
        if h is not None and self.has_estimate():
            return h["sigma_c"]["value"], "headline estimate"
        if h is None and self.summary and self.summary.get("sigma_c") is not None:
            return self.summary["sigma_c"], "FSS summary"
        ref = (self.reference or {}).get("sigma_c")
        if ref:
            return ref[0], "paper reference"
        return None, None


def group_analysis(analysis):
    """Split analysis.json into Groups, one per (geometry, dim) that has points, sorted."""
    keys = sorted({(p["geometry"], p["dim"]) for p in analysis["points"]})
    refs = analysis.get("reference") or {}
    groups = []
    for geometry, dim in keys:
        match = lambda e: e.get("geometry") == geometry and e.get("dim") == dim  # noqa: E731
        groups.append(Group(
            geometry=geometry, dim=dim,
            points=[p for p in analysis["points"] if match(p)],
            fss=next((e for e in analysis.get("fss") or [] if match(e)), None),
            nu_j=next((e for e in analysis.get("nu_J") or [] if match(e)), None),
            reference=refs.get(f"{geometry}{dim}")))
    return groups


def size_colors(sizes):
    """One colour per L, from small (dark) to large (bright), as in the paper's legends."""
    cmap = plt.get_cmap("viridis")
    n = max(len(sizes) - 1, 1)
    return {L: cmap(0.9 * i / n) for i, L in enumerate(sizes)}


def sigma_colors(sigmas):
    """One colour per Sigma, from low (dark blue) to high (orange): plasma without its pale yellow
    end, so every colour stands out on white (coolwarm's grey middle did not)."""
    cmap = plt.get_cmap("plasma")
    n = max(len(sigmas) - 1, 1)
    return {s: cmap(0.8 * i / n) for i, s in enumerate(sigmas)}


def log_yerr(y, err):
    """Asymmetric error bars [[lower], [upper]] for a log axis: a lower bar that would reach zero
    or below (an error as large as the value, e.g. a heavily censored mean) stops one decade
    under the point instead of running off the axis and stretching it."""
    lower = [min(e or 0.0, 0.9 * v) for v, e in zip(y, err)]
    return [lower, [e or 0.0 for e in err]]


def new_figure(nrows=1, ncols=1, size=FIGSIZE, **kwargs):
    fig, axes = plt.subplots(nrows, ncols, figsize=size, dpi=DPI, **kwargs)
    return fig, axes


def need_sizes(group, k):
    if len(group.sizes) < k:
        raise Skip(f"needs >= {k} sizes L, have {len(group.sizes)}")


def illustrative_sigmas(group):
    """The Sigma below and the Sigma above Sigma_c shown in Fig. 2a,b: of each side, the
    value measured at the most sizes (ties: the one nearest Sigma_c).
    Returns ({"below": s or None, "above": s or None}, Sigma_c, its source)."""
    sigma_c, source = group.sigma_c()
    if sigma_c is None:
        raise Skip("no Sigma_c: neither an FSS summary nor a reference value")
    with_data = [p for p in group.points if p.get("gammas")]
    chosen = {}
    for side, on_side in (("below", lambda s: s < sigma_c), ("above", lambda s: s > sigma_c)):
        sigmas = {p["sigma"] for p in with_data if on_side(p["sigma"])}
        n_sizes = lambda s: sum(1 for p in with_data if p["sigma"] == s)  # noqa: E731
        chosen[side] = min(sigmas, key=lambda s: (-n_sizes(s), abs(s - sigma_c)), default=None)
    return chosen, sigma_c, source


def paper_number(group):
    """The paper's figure number for <g> vs N and its collapse: 2 (3D shear), 3 (2D), 4 (riverbed)."""
    return 4 if group.riverbed else (2 if group.dim == 3 else 3)
