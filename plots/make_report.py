#!/usr/bin/python3
"""Build the yieldscale report from analysis.json (docs/analysis-json.md).

usage: make_report.py ANALYSIS_DIR -o OUT_DIR

Writes OUT_DIR/figures/<name>.png and .pdf for every figure the data supports (paper numbering
of Clark et al.: 2a,b distributions, 2c/3a/4a <g> vs N, 2d/3b/4b and 7 collapses, 5 phi_ms,
6 anisotropies, 8/9 critical values vs L_min, 10 constant L~^-1, plus a Kaplan-Meier figure),
OUT_DIR/manifest.json and the self-contained OUT_DIR/index.html. A figure the data cannot
support is skipped with its reason. If reading the input or drawing a figure fails, the exit
status is non-zero, manifest.json says "complete": false, and no index.html is left behind.
"""
import argparse
import json
import os
import sys
import traceback

import fig_anisotropy
import fig_collapse
import fig_constant_Ltilde
import fig_critical_values
import fig_degeneracy
import fig_distributions
import fig_mean_vs_N
import fig_nu_profile
import fig_phi
import fig_profile
import fig_survival
import html_report
from common import DPI, Skip, group_analysis, plt

FAMILIES = [fig_distributions, fig_survival, fig_mean_vs_N, fig_collapse, fig_critical_values,
            fig_nu_profile, fig_degeneracy,
            fig_constant_Ltilde, fig_phi, fig_anisotropy, fig_profile]
POINT_KEYS = {"geometry": str, "dim": int, "L": int, "sigma": (int, float)}


class InputError(Exception):
    """analysis.json is missing, unreadable or does not follow the schema."""


def reject_constant(name):
    raise ValueError(f"{name} is not allowed (the schema writes null for missing numbers)")


def load(analysis_dir):
    path = os.path.join(analysis_dir, "analysis.json")
    try:
        with open(path, encoding="utf-8") as f:
            analysis = json.load(f, parse_constant=reject_constant)
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from e
    except ValueError as e:
        raise InputError(f"{path} is not valid analysis JSON: {e}") from e
    if not isinstance(analysis, dict) or analysis.get("schema") != 1:
        raise InputError(f"{path}: expected an object with \"schema\": 1")
    points = analysis.get("points")
    if not isinstance(points, list) or not points:
        raise InputError(f"{path}: \"points\" must be a non-empty list")
    for i, p in enumerate(points):
        for key, kind in POINT_KEYS.items():
            if not isinstance(p, dict) or not isinstance(p.get(key), kind):
                raise InputError(f"{path}: points[{i}] lacks a valid \"{key}\"")
    return analysis


def count_data_artists(ax):
    """Lines, collections and patches that carry data, in ax and its insets."""
    n = sum(1 for line in ax.lines if len(line.get_xdata()) > 0)
    n += sum(1 for coll in ax.collections if len(coll.get_paths()) > 0)
    n += len(ax.patches)
    return n + sum(count_data_artists(child) for child in ax.child_axes)


def save(drawn, name, fig_dir):
    files = []
    for ext in ("png", "pdf"):
        path = os.path.join(fig_dir, f"{name}.{ext}")
        drawn.fig.savefig(path, dpi=DPI)
        files.append(os.path.join("figures", f"{name}.{ext}"))
    n_artists = sum(count_data_artists(ax) for ax in drawn.fig.axes)
    # Per visible top-level panel (insets count with their parent): its data artists and its
    # texts, so a test can tell an empty panel (no data and no words saying why) from a full one.
    panels = [{"n_artists_with_data": count_data_artists(ax), "n_texts": len(ax.texts)}
              for ax in drawn.fig.axes if ax.get_visible() and ax.get_axes_locator() is None
              and not any(ax in other.child_axes for other in drawn.fig.axes)]
    plt.close(drawn.fig)
    return {"name": name, "files": files, "n_artists_with_data": n_artists,
            "n_data_points": drawn.n_data_points, "caption": drawn.caption, "panels": panels}


def draw_all(groups, fig_dir):
    """Draw every figure of every group: (drawn manifest entries, skipped, failed)."""
    drawn, skipped, failed = [], [], []
    for group in groups:
        for family in FAMILIES:
            for name, draw in family.figures(group):
                try:
                    drawn.append(save(draw(), name, fig_dir))
                except Skip as why:
                    plt.close("all")
                    skipped.append({"name": name, "reason": str(why)})
                except Exception as e:  # any drawing bug: reported, and the report is incomplete
                    plt.close("all")
                    failed.append({"name": name, "error": f"{type(e).__name__}: {e}",
                                   "traceback": traceback.format_exc()})
    return drawn, skipped, failed


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Build the yieldscale report from analysis.json.")
    parser.add_argument("analysis_dir")
    parser.add_argument("-o", "--out", required=True, help="output directory")
    args = parser.parse_args(argv)
    index = os.path.join(args.out, "index.html")
    manifest_path = os.path.join(args.out, "manifest.json")
    os.makedirs(os.path.join(args.out, "figures"), exist_ok=True)
    for stale in (index, manifest_path):
        if os.path.exists(stale):
            os.remove(stale)
    try:
        analysis = load(args.analysis_dir)
    except InputError as e:
        write_atomic(manifest_path, json.dumps(
            {"complete": False, "error": str(e), "figures": [], "skipped": []}, indent=1))
        print(f"make_report: error: {e}", file=sys.stderr)
        return 2
    groups = group_analysis(analysis)
    drawn, skipped, failed = draw_all(groups, os.path.join(args.out, "figures"))
    manifest = {"complete": not failed, "figures": drawn, "skipped": skipped}
    if failed:
        manifest["failed"] = failed
        write_atomic(manifest_path, json.dumps(manifest, indent=1))
        for f in failed:
            print(f"make_report: error: figure {f['name']} failed to draw:\n{f['traceback']}",
                  file=sys.stderr)
        print(f"make_report: {len(failed)} figure(s) failed; no index.html written", file=sys.stderr)
        return 1
    html = html_report.render(analysis, groups, drawn, skipped, args.out)
    write_atomic(manifest_path, json.dumps(manifest, indent=1))
    write_atomic(index, html)
    print(f"make_report: {len(drawn)} figures, {len(skipped)} skipped -> {index}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
