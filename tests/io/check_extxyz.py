#!/usr/bin/python3
"""Our extended XYZ files as the real readers see them.

usage: check_extxyz.py ovito|ase FILE...

ovito: the format against the extended XYZ columns OVITO documents for its XYZ reader
  (ovito.org/manual/reference/file_formats/input/xyz.html): line 1 the particle count, line 2
  key=value pairs with Lattice (9 reals), Origin (3 reals), pbc (3 of T/F) and
  Properties=name:type:count,... with types S, R, I, L; every particle line has exactly the
  columns Properties declares, of the declared types; the columns OVITO maps to its standard
  properties are present with its names and shapes (species -> Particle Type, pos -> Position,
  velo -> Velocity, force -> Force, radius -> Radius); every frame of a multi-frame file too.
  Since OVITO is not packaged for Debian, this is the check that runs everywhere.
ase: reads every frame with ase.io.read (Debian's python3-ase) and checks particle count,
  symbols (stand-in elements), cell, pbc, positions, the extra columns and the comment keys
  against the file, and that Atoms.get_masses() gives the engine's masses (the masses column).
  Exit code 77 (skipped) if ase is not installed.
Both: every particle lies whole inside the cell placed at Origin (in y, the open axis: the
  centre +- radius; in x and z, the periodic axes, the centre inside [Origin, Origin + L)).
"""
import shlex
import sys

OVITO_STANDARD = {"species": ("S", 1), "pos": ("R", 3), "velo": ("R", 3), "force": ("R", 3),
                  "radius": ("R", 1)}
SPECIES = {"S": "small", "La": "large", "W": "wall", "Pt": "plate"}


def comment_fields(line):
    kv = {}
    for tok in shlex.split(line):
        k, sep, v = tok.partition("=")
        assert sep, f"comment field {tok!r} is not key=value"
        kv[k] = v
    return kv


def frames(path):
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if not lines[i].strip():
            i += 1
            continue
        n = int(lines[i])
        yield comment_fields(lines[i + 1]), [ln.split() for ln in lines[i + 2:i + 2 + n]]
        i += 2 + n


def columns(props):
    t = props.split(":")
    assert len(t) % 3 == 0, props
    out, col = {}, 0
    for k in range(0, len(t), 3):
        name, typ, cnt = t[k], t[k + 1], int(t[k + 2])
        assert typ in "SRIL" and len(typ) == 1, f"{name}: type {typ}"
        out[name] = (typ, cnt, col)
        col += cnt
    return out, col


def check_inside(lat, origin, pos, radius, what):
    for a in range(3):
        lo, hi = origin[a], origin[a] + lat[a]
        for x, r in zip(pos, radius):
            if a == 1:
                assert lo <= x[1] - r and x[1] + r <= hi, f"{what}: y {x[1]} r {r} outside [{lo}, {hi}]"
            else:
                assert lo <= x[a] < hi or (lat[a] == 1.0 and lo <= x[a] <= hi), \
                    f"{what}: axis {a} {x[a]} outside [{lo}, {hi})"


def check_ovito(path):
    nframes = 0
    for kv, rows in frames(path):
        nframes += 1
        lat = [float(v) for v in kv["Lattice"].split()]
        assert len(lat) == 9 and all(lat[k] == 0.0 for k in (1, 2, 3, 5, 6, 7)), kv["Lattice"]
        origin = [float(v) for v in kv["Origin"].split()]
        assert len(origin) == 3
        pbc = kv["pbc"].split()
        assert pbc == ["T", "F", "T"], pbc
        cols, ncol = columns(kv["Properties"])
        for name, (typ, cnt) in OVITO_STANDARD.items():
            assert name in cols and cols[name][:2] == (typ, cnt), f"{name}: {cols.get(name)}"
        pos, rad = [], []
        for r in rows:
            assert len(r) == ncol, f"{len(r)} columns, Properties declares {ncol}"
            for name, (typ, cnt, c) in cols.items():
                for v in r[c:c + cnt]:
                    if typ == "R":
                        float(v)
                    elif typ in "IL":
                        int(v)
            sp = r[cols["species"][2]]
            assert sp in SPECIES, f"species {sp}"
            if "class" in cols:
                assert SPECIES[sp] == r[cols["class"][2]], (sp, r[cols["class"][2]])
            c = cols["pos"][2]
            pos.append([float(v) for v in r[c:c + 3]])
            rad.append(float(r[cols["radius"][2]]))
        check_inside([lat[0], lat[4], lat[8]], origin, pos, rad, path)
    assert nframes > 0, f"{path}: no frame"
    return nframes


def check_ase(path):
    try:
        import ase.io
    except ImportError:
        print("python3-ase is not installed: skipped")
        sys.exit(77)
    import numpy as np
    ours = list(frames(path))
    got = ase.io.read(path, index=":", format="extxyz")
    assert len(got) == len(ours), f"ase read {len(got)} frames, the file holds {len(ours)}"
    for atoms, (kv, rows) in zip(got, ours):
        assert len(atoms) == len(rows)
        assert list(atoms.get_chemical_symbols()) == [r[0] for r in rows]
        lat = np.array([float(v) for v in kv["Lattice"].split()]).reshape(3, 3)
        assert np.array_equal(atoms.cell.array, lat), atoms.cell
        assert list(atoms.pbc) == [True, False, True], atoms.pbc
        cols, _ = columns(kv["Properties"])
        col = {name: c for name, (_, _, c) in cols.items()}
        pos = np.array([[float(v) for v in r[col["pos"]:col["pos"] + 3]] for r in rows])
        assert np.array_equal(atoms.positions, pos)
        assert np.array_equal(atoms.arrays["radius"], [float(r[col["radius"]]) for r in rows])
        assert list(atoms.arrays["kind"]) == [int(r[col["kind"]]) for r in rows]
        assert list(atoms.arrays["class"]) == [r[col["class"]] for r in rows]
        # The masses column is what ASE uses (not the stand-in elements' S and La masses): a
        # grain's (D_i/D)^d, 1 and 1.96 in 2D, 1 and 1.728 in 3D; wall particles 1; a plate
        # particle the plate's mass L^(d-1) over their count.
        masses = atoms.get_masses()
        assert np.array_equal(masses, [float(r[col["masses"]]) for r in rows])
        dim, L = int(kv["dim"]), float(kv["L"])
        kind = atoms.arrays["kind"]
        want = {2: {1.0, 1.96}, 3: {1.0, 1.728}}[dim]
        grain_masses = {round(m, 12) for m in masses[kind == 0]}
        assert grain_masses == want, (grain_masses, want)
        assert set(masses[kind == 1]) == {1.0}
        n_plate = int(np.sum(kind == 2))
        assert np.allclose(masses[kind == 2], L ** (dim - 1) / n_plate, rtol=1e-15, atol=0)
        origin = np.asarray(atoms.info["Origin"], dtype=float)
        check_inside(np.diag(atoms.cell.array), origin, atoms.positions, atoms.arrays["radius"],
                     path)
        for key in ("dim", "L", "step", "time", "strain", "plate_x", "plate_y", "plate_vx",
                    "plate_vy", "outcome", "n_grains"):
            assert key in atoms.info, key
    return len(got)


def main():
    mode, files = sys.argv[1], sys.argv[2:]
    assert files, __doc__
    check = {"ovito": check_ovito, "ase": check_ase}[mode]
    for f in files:
        print(f"{mode}: {f}: {check(f)} frame(s) ok")


if __name__ == "__main__":
    main()
