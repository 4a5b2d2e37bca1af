#!/usr/bin/python3
"""The time series of one trial's shear stage (`yieldscale trial --thermo FILE`), in the report's
style: strain, plate height, largest grain force (the MS residual) and kinetic energy against
time, four panels sharing the time axis.

usage: fig_thermo.py thermo.csv -o figure.png [--title TEXT]
"""
import argparse
import csv
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from common import DPI, new_figure  # noqa: E402

COLUMNS = ["step", "time", "strain", "plate_x", "plate_y", "plate_vx", "plate_vy", "grain_fmax",
           "kinetic_energy", "contacts"]


def read_thermo(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    missing = [c for c in COLUMNS if c not in rows[0]]
    if missing:
        raise SystemExit(f"{path}: missing columns {missing}")
    return {c: [float(r[c]) for r in rows] for c in COLUMNS}


def draw(t, title=None):
    fig, axes = new_figure(4, 1, size=(4.8, 6.4), sharex=True)
    time = t["time"]
    panels = [
        (axes[0], t["strain"], r"$\gamma$", "linear"),
        (axes[1], t["plate_y"], r"plate height $y$", "linear"),
        (axes[2], t["grain_fmax"], r"max$_i\,|F_i|$", "log"),
        (axes[3], t["kinetic_energy"], r"$E_{\rm kin}$", "log"),
    ]
    for ax, y, label, scale in panels:
        if scale == "log":
            pos = [(a, b) for a, b in zip(time, y) if b > 0]
            ax.plot([a for a, _ in pos], [b for _, b in pos], "-", color="C0", lw=1.2)
            ax.set_yscale("log")
        else:
            ax.plot(time, y, "-", color="C0", lw=1.2)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel(r"time $t$")
    axes[0].set_title(title or "shear stage of one trial", fontsize=10)
    fig.align_ylabels(axes)
    fig.tight_layout()
    return fig


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("thermo")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--title")
    a = ap.parse_args()
    fig = draw(read_thermo(a.thermo), a.title)
    fig.savefig(a.output, dpi=DPI)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
