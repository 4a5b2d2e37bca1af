"""Synthetic ensembles with a campaign's own design (issue #32 item 6), for coverage_study.py
--design: the sizes, stresses, trial indices per point and censoring cap of real stores, and each
size's spread and point-to-point correlation as estimated from them; the means from a known
scaling law (a truth that is not the paper's).

Per (store, L), from the trials of `campaign export --format csv`:
  spread       the trials' coefficient of variation per point, its median over the size's points,
               gives the shape k = 1/CV^2 of gamma-distributed strains (k = 1: exponential);
  correlation  the normal scores of each point's trials (ranks, censored trials tied at the top)
               over the packings sheared at every Sigma of the size: their Sigma x Sigma
               correlation matrix R (a Gaussian copula).
Each seed draws, per packing, z ~ N(0, R) and strains g = F_k^-1(Phi(z)) with the true mean,
censored at the store's gamma_max, keeping the store's trial indices (so the analysis pairs them).
The law's level is set so that the synthetic means have the real ones' geometric mean; its x span
is the design's.
"""
import math
import os
import subprocess
import tempfile

import numpy as np
import pandas as pd
from scipy import stats

GENERATORS = {
    # log G(u), u = x / span: the fitted cubic, a smooth non-polynomial, and the cubic with a
    # correction to scaling (1 + c/L)
    "exact": lambda u, L: 0.3 - 3.0 * u + 0.5 * u ** 2 + 0.3 * u ** 3,
    "smooth": lambda u, L: 0.3 - 1.2 * u - 1.2 * np.tanh(2 * u),
    "correction": lambda u, L: 0.3 - 3.0 * u + 0.5 * u ** 2 + 0.3 * u ** 3 + np.log1p(2.0 / L),
}


def export_store(yieldscale, db):
    with tempfile.TemporaryDirectory(prefix="ys_design_") as tmp:
        out = os.path.join(tmp, "trials.csv")
        p = subprocess.run([yieldscale, "campaign", "export", db, "--format", "csv", "-o", out],
                           capture_output=True, text=True)
        if p.returncode != 0:
            raise SystemExit(f"design_copy: campaign export {db} failed: {p.stderr.strip()}")
        df = pd.read_csv(out)
    return df[df["status"].isin(["ms", "censored"])]


class Design:
    """The design of one or several stores analysed as one study."""

    def __init__(self, yieldscale, dbs):
        self.sizes = []  # (set index, L, sigmas, trial ids, gamma_max, k, R, real geometric mean)
        self.dim = None
        logs = []
        for s, db in enumerate(dbs):
            df = export_store(yieldscale, db)
            self.dim = int(df["dim"].iloc[0])
            for L, d in df.groupby("L"):
                sig = sorted(d["sigma"].unique())
                piv = d.pivot_table(index="trial", columns="sigma", values="gamma_ms")
                cens = d.pivot_table(index="trial", columns="sigma", values="censored")
                full = piv.dropna()
                z = np.empty(full.shape)
                for j, sg in enumerate(full.columns):
                    col = full[sg].to_numpy().copy()
                    c = cens.loc[full.index, sg].to_numpy().astype(bool)
                    col[c] = np.inf  # censored: tied at the top
                    r = stats.rankdata(col)
                    z[:, j] = stats.norm.ppf((r - 0.5) / len(r))
                R = np.corrcoef(z, rowvar=False) if len(full) > 3 else np.eye(len(sig))
                w, V = np.linalg.eigh(np.nan_to_num(R))
                R = (V * np.clip(w, 1e-6, None)) @ V.T
                dR = np.sqrt(np.diag(R))
                R = R / np.outer(dR, dR)
                cv = [g.std(ddof=1) / g.mean() for _, g in d.groupby("sigma")["gamma_ms"] if len(g) > 2]
                k = float(np.clip(1.0 / np.median(np.square(cv)), 0.3, 5.0)) if cv else 1.0
                trials = {sg: sorted(d[d["sigma"] == sg]["trial"].astype(int)) for sg in sig}
                gmax = float(d["gamma_max"].iloc[0])
                self.sizes.append({"set": s, "L": int(L), "sigmas": list(full.columns), "all_sigmas": sig,
                                   "trials": trials, "gamma_max": gmax, "k": k, "R": R,
                                   "packings": list(full.index.astype(int))})
                logs += list(np.log(d.groupby("sigma")["gamma_ms"].mean()))
        self.log_level = float(np.mean(logs))
        self.sigma_lo = min(min(s["all_sigmas"]) for s in self.sizes)
        self.sigma_hi = max(max(s["all_sigmas"]) for s in self.sizes)
        self.L_max = max(s["L"] for s in self.sizes)

    def summary(self):
        rows = []
        for s in self.sizes:
            R = s["R"]
            nb = [R[i, i + 1] for i in range(len(R) - 1)]
            rows.append(f"set {s['set']} L = {s['L']}: {len(s['all_sigmas'])} stresses, "
                        f"{len(next(iter(s['trials'].values())))} trials, gamma_max {s['gamma_max']:g}, "
                        f"k = {s['k']:.2f}, neighbour correlation {np.median(nb):.2f}")
        return "\n".join(rows)

    def write_csv(self, path, shape, truth, seed):
        sc, nu, bn = truth["sigma_c"], truth["nu"], truth["beta_over_nu"]
        span = max(abs(self.sigma_lo - sc), abs(self.sigma_hi - sc)) * self.L_max ** (1 / nu)
        gen = GENERATORS[shape]

        def log_mean(L, sg):
            x = (sg - sc) * L ** (1 / nu)
            return bn * math.log(L) - gen(x / span, L)

        # the level: the real means' geometric mean
        pts = [(s["L"], sg) for s in self.sizes for sg in s["all_sigmas"]]
        offset = self.log_level - np.mean([log_mean(L, sg) for L, sg in pts])
        rng = np.random.default_rng(seed)
        with open(path, "w") as f:
            f.write(f"# design_copy.py shape={shape} seed={seed} truth={truth}\n")
            f.write("dim,L,sigma,gamma_ms,censored,trial\n")
            for s in self.sizes:
                L, k, gmax = s["L"], s["k"], s["gamma_max"]
                sig_corr = s["sigmas"]
                ids = sorted({t for ts in s["trials"].values() for t in ts})
                n = len(sig_corr)
                zs = rng.multivariate_normal(np.zeros(n), s["R"], size=len(ids)) if n else None
                u_of = {}
                for row, t in enumerate(ids):
                    for j, sg in enumerate(sig_corr):
                        u_of[(t, sg)] = stats.norm.cdf(zs[row, j])
                for sg in s["all_sigmas"]:
                    mean = math.exp(log_mean(L, sg) + offset)
                    for t in s["trials"][sg]:
                        u = u_of.get((t, sg))
                        if u is None:
                            u = rng.random()
                        g = stats.gamma.ppf(min(max(u, 1e-12), 1 - 1e-12), k, scale=mean / k)
                        cens = g > gmax
                        # the store's trial index, offset per store so that sets never pair
                        f.write(f"{self.dim},{L},{sg:.6g},{min(g, gmax):.6g},{int(cens)},"
                                f"{t + 100000 * s['set']}\n")
