#!/usr/bin/python3
"""Where is the top of a sedimented riverbed? (issue #7, fluid_height)

Reads the stored Sigma' = 0 packings of a riverbed campaign database and prints, per L, three
heights above the wall centres, averaged over the packings:
  max-top        the top of the highest grain (what y_initial and phi_ms use),
  column-surface the highest grain top in each 1 D wide column, averaged over the columns,
  half-density   the height above 4 D where the horizontal area fraction falls below half
                 its value in 2-4 D (the density profile's midpoint),
and the mean height of the grain centres (the mean lever arm of the fluid force B v0 y/H).

The packings are read through the yieldscale module (yieldscale.load_packings: the store's own
decoder, read-only), not from the database's tables.

usage: PYTHONPATH=build/python /usr/bin/python3 validation/riverbed_surface.py CAMPAIGN.db
"""
import sys

import numpy as np

import yieldscale


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    by_size = {}
    for k in yieldscale.load_packings(sys.argv[1]):
        by_size.setdefault(k["L"], []).append((k["pos"], k["diameter"]))
    ys = np.linspace(0.0, 14.0, 1401)
    print("   L   n  max-top  column-surface  half-density  mean-y")
    for L, packings in sorted(by_size.items()):
        tops, surf, half, ymean = [], [], [], []
        for pos, dia in packings:
            top = pos[:, 1] + dia / 2
            tops.append(top.max())
            col = np.floor(np.mod(pos[:, 0], L)).astype(int)
            surf.append(np.mean([top[col == c].max() for c in range(L) if np.any(col == c)]))
            ymean.append(pos[:, 1].mean())
            chord = 2 * np.sqrt(np.clip((dia / 2) ** 2 - (pos[:, 1][None, :] - ys[:, None]) ** 2,
                                        0, None))
            frac = chord.sum(axis=1) / L
            bulk = frac[(ys > 2) & (ys < 4)].mean()
            half.append(ys[np.where((ys > 4) & (frac < 0.5 * bulk))[0][0]])
        print(f"{L:4d} {len(tops):3d}  {np.mean(tops):7.2f}  {np.mean(surf):14.2f}  "
              f"{np.mean(half):12.2f}  {np.mean(ymean):6.2f}")


if __name__ == "__main__":
    main()
