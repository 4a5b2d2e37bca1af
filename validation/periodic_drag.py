#!/usr/bin/python3
"""Does the wall-free cell's grain drag choice change the ensemble? (issue #37)

grain_drag = "affine" drags grains relative to the cell's affine flow, "lab" relative to rest.
Both runs use the same seeds, so each (trial) starts from the same sparse placement. MS states
are defined with velocities ignored; the drag changes only the path to them, so in the
quasi-static limit the ensembles of phi_ms (preparation) and gamma_ms (each Sigma) should agree.
Compares them with means +- sem, the two-sample KS test, and counts packings that come out
identical.

  validation/periodic_drag.py [--jobs N] [--out validation/results/periodic_drag.md]
"""
import argparse, json, os, subprocess, tempfile
import numpy as np
from scipy import stats

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--ys", default=os.path.join(here, "..", "build", "yieldscale"))
ap.add_argument("--jobs", type=int, default=2)
ap.add_argument("--out", default=os.path.join(here, "results", "periodic_drag.md"))
a = ap.parse_args()

runs = {}
with tempfile.TemporaryDirectory() as tmp:
    for drag in ("affine", "lab"):
        src = os.path.join(here, "campaigns", "periodic_drag", f"{drag}.toml")
        toml = os.path.join(tmp, f"{drag}.toml")
        with open(src) as f, open(toml, "w") as g:
            g.write(f.read().replace(f'db = "periodic-drag-{drag}.db"',
                                     f'db = "{os.path.join(tmp, drag + ".db")}"'))
        subprocess.run([a.ys, "campaign", "run", toml, "--jobs", str(a.jobs), "--quiet"], check=True)
        out = subprocess.run([a.ys, "campaign", "export", os.path.join(tmp, drag + ".db"),
                              "--format", "json"], check=True, capture_output=True, text=True)
        runs[drag] = json.loads(out.stdout)

def table(rows):
    return {(r["sigma"], r["trial"]): (r.get("gamma_ms"), r.get("status"), r.get("initial_phi_ms"))
            for r in rows}

A, B = table(runs["affine"]), table(runs["lab"])
lines = ["# Wall-free cell: grain_drag affine against lab (validation/periodic_drag.py)", "",
         "2D L = 10, dt_frac 0.1, seed 37, 100 packings; the same sparse starts for both.", "",
         "| quantity | affine | lab | KS p | identical |", "|---|---|---|---|---|"]
sig = sorted({k[0] for k in A})
phiA = np.array([A[(sig[0], t)][2] for t in range(100)])
phiB = np.array([B[(sig[0], t)][2] for t in range(100)])
def ms(x): return f"{x.mean():.4f} +- {x.std(ddof=1) / np.sqrt(len(x)):.4f}"
lines.append(f"| phi_ms (preparation) | {ms(phiA)} | {ms(phiB)} | {stats.ks_2samp(phiA, phiB).pvalue:.2f} "
             f"| {int(np.sum(phiA == phiB))} |")
for s in sig:
    ga = np.array([A[(s, t)][0] for t in range(100)]); gb = np.array([B[(s, t)][0] for t in range(100)])
    ca = sum(A[(s, t)][1] != "ms" for t in range(100)); cb = sum(B[(s, t)][1] != "ms" for t in range(100))
    lines.append(f"| <gamma_ms> at Sigma = {s:g} (not MS: {ca} / {cb}) | {ms(ga)} | {ms(gb)} | "
                 f"{stats.ks_2samp(ga, gb).pvalue:.2f} | {int(np.sum(ga == gb))} |")
lines += ["", "The KS test is of the two ensembles; 'identical' counts packings (or trials) whose "
          "number is bitwise the same under both drags."]
text = "\n".join(lines) + "\n"
with open(a.out + ".tmp", "w") as f: f.write(text)
os.replace(a.out + ".tmp", a.out)
print(text)
