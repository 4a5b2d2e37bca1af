"""yieldscale from Python: run trials and campaigns, load stores and analyses as pandas DataFrames.

    import yieldscale as ys
    r = ys.run_trial(dim=2, L=6, sigma=0.2)      # keyword arguments = the configuration keys
    r["gamma_ms"], r["status"]
    ys.run_campaign("campaign.toml", jobs=2)
    t = ys.load_store("campaign.db")             # one row per trial, flat columns
    a = ys.analyze("campaign.db", "out")         # {"json": ..., "points": DataFrame, ...}
    a = ys.analyze("trials.jsonl.gz", "out")     # a dump, or a CSV file of trials, likewise

Keyword arguments are checked by the same key table as the command line and campaign files
(`ys.keys()`; `yieldscale keys`): an unknown key, a value of the wrong type or out of range
raises ValueError with the same message. The compiled part is `yieldscale._yieldscale`.
"""
import io
import json
import os

from . import _yieldscale as _core

__all__ = ["version", "keys", "run_trial", "run_campaign", "load_store", "load_packings",
           "load_analysis", "analyze"]


def version():
    return _core.version()


def keys():
    """The configuration keys: a list of dicts (name, type, default, allowed, doc, physics)."""
    return _core.keys()


def run_trial(*, snapshot_dir="", snapshot_every=0, thermo="", thermo_every=100, **params):
    """Runs one trial with the configuration keys as keyword arguments; returns its result (the
    JSON `yieldscale trial` prints) as a dict. snapshot_dir, snapshot_every, thermo and
    thermo_every are the CLI's --snapshot-dir, --snapshot-every, --thermo, --thermo-every."""
    return json.loads(_core.run_trial(params, snapshot_dir, snapshot_every, thermo, thermo_every))


def run_campaign(path, jobs=0):
    """Runs (or resumes) the campaign file path; returns the number of trials run now."""
    return _core.run_campaign(os.fspath(path), jobs)


def load_store(db):
    """A campaign database as a pandas DataFrame: one row per trial, the flat columns of
    `yieldscale campaign export --format csv` (docs/campaigns.md)."""
    import pandas as pd
    return pd.read_csv(io.StringIO(_core.export_csv(os.fspath(db))))


def load_packings(db, L=None):
    """The MS packings a campaign database stores (one per (L, trial), the start of every Sigma),
    read-only, ordered by (L, trial); only size L when given. Each is a dict: L, trial, dim,
    "pos" (numpy array, one row of dim coordinates per grain, wrapped into the box), "diameter"
    (numpy array), plate_x, plate_y (the plate's height; the riverbed: the bed's), plate_z."""
    import numpy as np
    out = _core.packings(os.fspath(db), 0 if L is None else int(L))
    for k in out:
        k["pos"] = np.asarray(k["pos"], dtype=float).reshape(-1, k["dim"])
        k["diameter"] = np.asarray(k["diameter"], dtype=float)
    return out


def load_analysis(folder):
    """An analysis folder (`yieldscale analyze -o DIR`) as a dict: "json" (analysis.json), and
    "points", "fss_scan" as pandas DataFrames (None where the file is absent)."""
    import pandas as pd
    folder = os.fspath(folder)
    with open(os.path.join(folder, "analysis.json"), encoding="utf-8") as f:
        out = {"json": json.load(f)}
    for name in ("points", "fss_scan"):
        path = os.path.join(folder, f"{name}.csv")
        out[name] = pd.read_csv(path) if os.path.exists(path) else None
    return out


def analyze(db, out_dir, estimator="mean_mle", bootstrap=200, covariance="paired", allow_mixed=(),
            seed=None):
    """Analyses what `yieldscale analyze` analyses into out_dir, then loads it. db: a campaign
    database, a dump (.jsonl.gz or .jsonl, `yieldscale campaign dump`: read as the database it
    was dumped from), a list of databases and dumps as one study (they may differ only in the
    seed, or in the keys of allow_mixed such as "dt_frac"; each (L, Sigma) point from one store),
    or one CSV file of trials (.csv; columns in docs/analysis-json.md "CSV input"). The options
    are `yieldscale analyze`'s, parsed by the same code with the same defaults: estimator
    (mean_mle, mean, rmean_km), bootstrap (resamples of the whole procedure, 0..100000),
    covariance ("paired", "diagonal" or "paired:SCALE"), allow_mixed (keys), seed (the resampling
    streams' seed; None: the command line's default). Bad input raises ValueError with the
    command line's message. The files are written as the command line writes them: each through
    a temporary file renamed into place, all finished before any is renamed, so a failure leaves
    out_dir's previous files as they were."""
    dbs = [os.fspath(d) for d in db] if isinstance(db, (list, tuple)) else [os.fspath(db)]
    opts = [("estimator", str(estimator)), ("bootstrap", str(bootstrap)),
            ("covariance", str(covariance))]
    if allow_mixed:
        opts.append(("allow-mixed", ",".join(allow_mixed)))
    if seed is not None:
        opts.append(("seed", str(seed)))
    _core.analyze(dbs, os.fspath(out_dir), opts)
    return load_analysis(out_dir)
