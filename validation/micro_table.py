#!/usr/bin/python3
"""Markdown table of the microstructure of MS packings (issue #3 measurement) from one or more
analysis.json files (yieldscale analyze DB -o DIR):

    validation/micro_table.py DIR1/analysis.json [DIR2/analysis.json ...]

Columns: ensemble means +- standard errors over the MS trials of each point of phi_ms,
(R_xy/R_yy)/(-Sigma), (sigma_xy/sigma_yy)/(-Sigma), lambda_x, Z (rattlers excluded).
"""
import json
import sys


def fmt(m, scale=1.0):
    if not m or m.get("mean") is None:
        return "-"
    return f"{m['mean'] * scale:.4f} +- {abs(m['sem'] * scale) if m.get('sem') is not None else float('nan'):.4f}"


def main():
    print("| geometry | d | L | Sigma | n (MS) | phi_ms | (R_xy/R_yy)/(-Sigma) | "
          "(sigma_xy/sigma_yy)/(-Sigma) | lambda_x | Z |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for path in sys.argv[1:]:
        a = json.load(open(path))
        for p in a["points"]:
            m = p.get("micro", {})
            s = p["sigma"]
            inv = -1.0 / s if s else float("nan")
            print(f"| {p['geometry']} | {p['dim']} | {p['L']} | {s:g} | {p['n']} ({p['n_ms']}) | "
                  f"{fmt(m.get('phi_ms'))} | {fmt(m.get('R_xy_over_yy'), inv)} | "
                  f"{fmt(m.get('sigma_xy_over_yy'), inv)} | {fmt(m.get('lambda_x'))} | "
                  f"{fmt(m.get('Z'))} |")


if __name__ == "__main__":
    main()
