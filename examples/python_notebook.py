#!/usr/bin/python3
"""yieldscale from Python, notebook style: each `# %%` block is a notebook cell.

Run: PYTHONPATH=build/python /usr/bin/python3 examples/python_notebook.py [workdir]
(`ctest -R python.example` runs it; it takes about half a minute on one core.)
"""
# %% The module and its configuration keys (the same table as `yieldscale keys`)
import pathlib
import sys
import tempfile
import time

import yieldscale as ys

t_start = time.time()
print(ys.version())
keys = {k["name"]: k for k in ys.keys()}
print(len(keys), "keys, e.g. sigma:", keys["sigma"]["doc"], "| default", keys["sigma"]["default"])
assert {"dim", "L", "sigma", "kappa", "Gamma", "f_tol"} <= set(keys)

# %% One trial, the configuration keys as keyword arguments
r = ys.run_trial(dim=2, L=6, sigma=0.05, seed=3)
print(f"status {r['status']}, gamma_ms = {r['gamma_ms']:.4g}, "
      f"phi_ms = {r['micro_final']['phi_ms']:.4f}, Z = {r['micro_final']['Z']:.3f}")
assert r["status"] == "ms" and r["gamma_ms"] > 0 and r["params"]["L"] == 6

# %% Keyword arguments are checked like the command line: a typo, a range, a type
for bad in ({"sigam": 0.1}, {"L": 1}, {"dim": "two"}, {"seed": True}):
    try:
        ys.run_trial(**bad)
    except ValueError as e:
        print(f"{bad}: ValueError: {e}")
    else:
        raise AssertionError(f"{bad} was accepted")

# %% A small campaign: three sizes, two stresses, six trials each
work = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix="ys_nb_"))
work.mkdir(parents=True, exist_ok=True)
for old in work.glob("nb.db*"):  # start afresh (a campaign database would resume)
    old.unlink()
toml = work / "nb.toml"
toml.write_text('name = "notebook"\ndim = 2\nL = [4, 5, 6]\nsigma = [0.05, 0.3]\ntrials = 6\n'
                'seed = 7\ngamma_max = 2.0\n')
ran = ys.run_campaign(toml, jobs=1)
print("ran", ran, "trials into", work / "nb.db")
assert ran == 36 and ys.run_campaign(toml, jobs=1) == 0  # a rerun resumes: nothing left to do

# %% The store as a pandas DataFrame: one row per trial, flat columns
t = ys.load_store(work / "nb.db")
print(t[["L", "sigma", "trial", "seed", "geometry", "status", "gamma_ms", "initial_phi_ms",
         "final_Z"]].head())
table = t[t.status == "ms"].groupby(["L", "sigma"]).gamma_ms.agg(["mean", "sem", "count"])
print(table)
print("censored per point:\n", t.groupby(["L", "sigma"]).censored.sum().unstack("sigma"))
assert len(t) == 36 and set(t.L) == {4, 5, 6} and (t.seed == 7).all()

# %% The analysis as DataFrames
a = ys.analyze(work / "nb.db", work / "nb_analysis")
pts = a["points"]
print(pts.head())
assert len(pts) == 6 and "mean_mle" in pts.columns

# %% A larger size at twice the time step, in a store of its own, analysed with the first (two
# time steps in one study only when asked: allow_mixed, recorded in analysis.json mixed_keys)
toml2 = work / "nb_L8.toml"
toml2.write_text('name = "notebook-L8"\ndim = 2\nL = [8]\nsigma = [0.05, 0.3]\ntrials = 3\n'
                 'seed = 8\ngamma_max = 2.0\ndt_frac = 0.1\n')
for old in work.glob("nb_L8.db*"):
    old.unlink()
assert ys.run_campaign(toml2, jobs=1) == 6
both = ys.analyze([work / "nb.db", work / "nb_L8.db"], work / "nb_both", allow_mixed=["dt_frac"])
assert both["json"]["mixed_keys"] == ["dt_frac"]
assert len(both["points"]) == 8 and set(both["points"].L) == {4, 5, 6, 8}
assert [s["dt_frac"] for s in both["json"]["sources"]] == [0.05, 0.1]

# %% The options are the command line's (one parser): paired:SCALE, seed, a bad value refused
scaled = ys.analyze(work / "nb.db", work / "nb_scaled", covariance="paired:0.5", seed=3,
                    bootstrap=20)
assert scaled["json"]["fss"][0]["bootstrap"]["n_resamples"] == 20
assert scaled["json"]["fss"][0]["point_correlation"]["scale"] == 0.5
try:
    ys.analyze(work / "nb.db", work / "nb_bad", covariance="paired:2")
    raise AssertionError("covariance paired:2 was accepted")
except ValueError as e:
    assert "covariance 'paired:2' is not allowed" in str(e), e
print(f"example done in {time.time() - t_start:.1f} s")
