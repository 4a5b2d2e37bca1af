#!/usr/bin/env python3
"""The rooms of src/yieldscale/ and what each may include (ARCHITECTURE.md "Rooms"): fails, naming
file and line, when a room includes a header of a room it may not use (a higher one), or when a
folder is not in the table. The CMake targets (src/yieldscale/CMakeLists.txt) link the same edges.
    scripts/check_rooms.py [SRC_DIR]      (default: the src/ next to this script)
"""
import pathlib
import re
import sys

# Direct dependencies; a room may include its own headers and those of every room below it
# (the transitive closure).
DEPENDS = {
    "core": [],
    "io": [],
    "neighbor": ["core"],
    "contact": ["neighbor"],
    "dynamics": ["core"],
    "measure": ["contact", "dynamics", "io"],
    "geometry": ["dynamics", "io"],
    "protocol": ["geometry", "measure"],
    "snapshot": ["protocol"],
    "analysis": ["core"],
    "campaign": ["protocol", "analysis"],
    "cli": ["snapshot", "campaign"],
}


# Layers inside the analysis room (src/yieldscale/analysis/CMakeLists.txt): a folder may include
# its own headers and those of the folders below it; the room's root files (the entry points)
# may include every folder.
ANALYSIS_LAYERS = ["numerics", "stats", "fit", "procedure", "output"]


def include_errors(d, include, ok, src, what):
    """The lines of d's sources that include (by the pattern's group 1) something not in ok."""
    errors = []
    for f in sorted(d.rglob("*")):
        if f.suffix not in (".hpp", ".cpp", ".h", ".cc"):
            continue
        for n, line in enumerate(f.read_text().splitlines(), 1):
            m = include.match(line)
            if m and m.group(1) not in ok:
                errors.append(f"{f.relative_to(src.parent)}:{n}: {what} may not include "
                              f"'{m.group(1)}/' (allowed: {', '.join(sorted(ok))})")
    return errors


def analysis_layer_errors(root, src):
    errors = []
    include = re.compile(r'^\s*#\s*include\s*"yieldscale/analysis/([a-z_]+)/')
    for d in sorted(p for p in (root / "analysis").iterdir() if p.is_dir()):
        if d.name not in ANALYSIS_LAYERS:
            errors.append(f"{d}: folder '{d.name}' is not in scripts/check_rooms.py ANALYSIS_LAYERS")
            continue
        below = set(ANALYSIS_LAYERS[: ANALYSIS_LAYERS.index(d.name) + 1])
        errors += include_errors(d, include, below, src, f"analysis/{d.name}/")
    return errors


def allowed(room):
    seen, todo = {room}, list(DEPENDS[room])
    while todo:
        r = todo.pop()
        if r not in seen:
            seen.add(r)
            todo.extend(DEPENDS[r])
    return seen


def main():
    src = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1] / "src"
    root = src / "yieldscale"
    include = re.compile(r'^\s*#\s*include\s*"yieldscale/([a-z_]+)/')
    errors = []
    for d in sorted(p for p in root.iterdir() if p.is_dir()):
        if d.name not in DEPENDS:
            errors.append(f"{d}: room '{d.name}' is not in scripts/check_rooms.py DEPENDS")
            continue
        errors += include_errors(d, include, allowed(d.name), src, f"room '{d.name}'")
    errors += analysis_layer_errors(root, src)
    for e in errors:
        print(e)
    print(f"check_rooms: {len(errors)} problem(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
