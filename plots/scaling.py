"""The fitted finite-size-scaling form, as a report draws it (docs/protocol.md, analysis-json.md).

One branch (paper Eq. B1, Fig. 7):  <g>^-1 = L^(-beta/nu) G(x),  x = (Sigma - Sigma_c) L^(1/nu),
with log G = a0 + a1 x + a2 x^2 + a3 x^3 (natural log) from fss.best.poly.
Two branches (paper Eq. 1, Figs. 2d, 3b, 4b, 10): with u = L^-1/|Sigma - Sigma_c|^nu,
<g>^-1/|Sigma - Sigma_c|^beta = f_+-(u) = u^(beta/nu) G(+-u^(-1/nu)).
The cubic is only trusted over the x range of the points the fit used (X <= X_max, L >= L_min, as analysis/fss_scan.cpp selects).
"""
import math

from common import Skip


class Collapse:
    """The best fit of one (geometry, dim) and the points it was fitted to."""

    def __init__(self, group):
        if not group.fss:
            raise Skip(f"no fss entry for ({group.geometry}, {group.dim})")
        best = group.fss.get("best")  # the headline window's fit
        self.fixed = False  # True: the paper's critical values held fixed (reference_fit)
        if not group.has_estimate():
            best = group.fss.get("reference_fit")
            if not best:
                raise Skip("no headline estimate and the fss summary is null (no accepted scaling "
                           "fit), and no reference_fit")
            self.fixed = True
        if not best or any(best.get(k) is None for k in ("sigma_c", "nu", "beta_over_nu", "poly")):
            raise Skip("fss best fit is missing sigma_c, nu, beta_over_nu or poly")
        self.group = group
        self.best = best
        self.sigma_c, self.nu, self.bn = best["sigma_c"], best["nu"], best["beta_over_nu"]
        self.beta = self.bn * self.nu
        self.poly = best["poly"]
        self.data = []  # (point, <g>, e) for every point with a usable mean
        for p in group.points:
            g, e = group.mean_sem(p)
            if g is not None and g > 0 and p["sigma"] != self.sigma_c:
                self.data.append((p, g, e))
        if not self.data:
            raise Skip("no point with a positive mean")
        fitted = [self.x(p) for p, _, e in self.data if self.in_fit(p) and e]
        if not fitted:
            raise Skip("no point inside the best fit's X_max and L_min")
        self.fitted_x = fitted
        self.x_range = (min(fitted), max(fitted))

    def in_fit(self, p):
        """Whether a point lies inside the best fit's window X <= X_max, L >= L_min."""
        X = abs(p["sigma"] - self.sigma_c) / self.sigma_c
        L_min = self.best.get("L_min") or 0
        return X <= self.best["x_max"] * (1 + 1e-12) and p["L"] >= L_min

    def x(self, p):
        return (p["sigma"] - self.sigma_c) * p["L"] ** (1 / self.nu)

    def u(self, p):
        """L^-1/|Sigma - Sigma_c|^nu, the paper's inverse scaled size tilde-L^-1."""
        return 1 / (p["L"] * abs(p["sigma"] - self.sigma_c) ** self.nu)

    def G(self, x):
        return math.exp(sum(a * x ** k for k, a in enumerate(self.poly)))

    def f_branch(self, u, sign):
        """f_+ (sign=+1, Sigma > Sigma_c) or f_- (sign=-1) at u, from the fitted cubic."""
        return u ** self.bn * self.G(sign * u ** (-1 / self.nu))

    def u_range(self, sign):
        """(u_min, u_max) of the fitted points on one branch, or None if it has none."""
        us = [abs(x) ** (-self.nu) for x in self.fitted_x if x * sign > 0]
        return (min(us), max(us)) if us else None
