#!/usr/bin/python3
"""yieldscale.analyze() takes what `yieldscale analyze` takes (a store, several, a dump, a CSV
file of trials) and writes its files atomically (campaign/analysis_input.hpp).

Run: PYTHONPATH=build/python /usr/bin/python3 tests/python/test_analyze.py build/yieldscale
(`ctest -R python.analyze` runs it.)
"""
import json
import os
import pathlib
import random
import subprocess
import sys
import tempfile
import unittest

import yieldscale as ys

CLI = os.path.abspath(sys.argv.pop(1)) if len(sys.argv) > 1 else "build/yieldscale"
WORK = pathlib.Path(tempfile.mkdtemp(prefix="ys_py_analyze_"))


def cli(*args):
    return subprocess.run([CLI, *map(str, args)], check=True, capture_output=True, text=True)


def write_csv(path, seed=1):
    """Synthetic trials: exponential strains whose mean grows with L below Sigma = 0.1."""
    rng = random.Random(seed)
    lines = ["dim,L,sigma,trial,gamma_ms,censored"]
    for L in (6, 8, 10, 12):
        for sigma in (0.05, 0.08, 0.11, 0.14):
            mean = 0.02 * (L / 6) ** (1.0 if sigma < 0.1 else -1.0)
            for t in range(12):
                g = rng.expovariate(1.0 / mean)
                lines.append(f"2,{L},{sigma},{t},{min(g, 1.0):.6g},{int(g >= 1.0)}")
    path.write_text("\n".join(lines) + "\n")
    return path


def without_paths(j):
    """analysis.json without what names the inputs (source, sources' paths)."""
    j = dict(j)
    j.pop("source", None)
    j["sources"] = [{k: v for k, v in s.items() if k != "path"} for s in j.get("sources") or []]
    return j


class CsvInput(unittest.TestCase):
    def test_csv_is_analysed_as_the_command_line_analyses_it(self):
        csv = write_csv(WORK / "synthetic.csv")
        a = ys.analyze(csv, WORK / "csv_py", bootstrap=0)
        self.assertEqual(a["json"]["source"], str(csv))
        self.assertEqual(len(a["points"]), 16)
        self.assertEqual(sorted(set(a["points"].L)), [6, 8, 10, 12])
        cli("analyze", csv, "-o", WORK / "csv_cli", "--bootstrap", 0)
        for name in ("analysis.json", "points.csv", "fss_scan.csv"):
            self.assertEqual((WORK / "csv_py" / name).read_bytes(),
                             (WORK / "csv_cli" / name).read_bytes(), name)

    def test_a_bad_csv_row_is_a_value_error_naming_its_line(self):
        bad = WORK / "bad.csv"
        bad.write_text("dim,L,sigma,gamma_ms,censored\n2,6,0.1,0.5,0\n2,6,0.1,abc,0\n")
        with self.assertRaisesRegex(ValueError, r"bad\.csv:3: column 'gamma_ms'"):
            ys.analyze(bad, WORK / "bad_out")

    def test_a_csv_file_with_other_inputs_is_refused(self):
        csv = write_csv(WORK / "alone.csv")
        with self.assertRaisesRegex(ValueError, "analysed on its own"):
            ys.analyze([csv, csv], WORK / "two_out")

    def test_a_missing_input_is_a_value_error(self):
        with self.assertRaisesRegex(ValueError, "no such CSV file"):
            ys.analyze(WORK / "missing.csv", WORK / "missing_out")
        with self.assertRaisesRegex(ValueError, "no such campaign database"):
            ys.analyze(WORK / "missing.db", WORK / "missing_out")


_TINY = {}


def tiny_store():
    """A small campaign (2D, L = 4, 5, two Sigma, 4 trials), its dump and its per-size dumps; made
    once."""
    if not _TINY:
        toml = WORK / "tiny.toml"
        toml.write_text('name = "tiny"\ndim = 2\nL = [4, 5]\nsigma = [0.05, 0.3]\ntrials = 4\n'
                        'seed = 3\ngamma_max = 2.0\n')
        assert ys.run_campaign(toml, jobs=1) == 16
        db, dump = WORK / "tiny.db", WORK / "tiny.jsonl.gz"
        cli("campaign", "dump", db, "-o", dump)
        for L in (4, 5):
            cli("campaign", "dump", db, "--size", L, "-o", WORK / f"tiny_L{L}.jsonl.gz")
        _TINY.update(db=db, dump=dump)
    return _TINY


class DumpInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.db = tiny_store()["db"]
        cls.dump = tiny_store()["dump"]

    def test_a_dump_analyses_as_its_store(self):
        from_db = ys.analyze(self.db, WORK / "db_out", bootstrap=10, seed=2)
        from_dump = ys.analyze(self.dump, WORK / "dump_out", bootstrap=10, seed=2)
        self.assertEqual(from_dump["json"]["source"], str(self.dump))  # never the temporary
        self.assertEqual(without_paths(from_dump["json"]), without_paths(from_db["json"]))
        self.assertTrue(from_dump["points"].equals(from_db["points"]))

    def test_per_size_dumps_merge_into_one_study(self):
        parts = [WORK / "tiny_L4.jsonl.gz", WORK / "tiny_L5.jsonl.gz"]
        merged = ys.analyze(parts, WORK / "parts_out", bootstrap=0)
        whole = ys.analyze(self.dump, WORK / "whole_out", bootstrap=0)
        self.assertEqual(merged["json"]["source"], " + ".join(map(str, parts)))
        self.assertTrue(merged["points"].equals(whole["points"]))
        cli("analyze", *parts, "-o", WORK / "parts_cli", "--bootstrap", 0)
        self.assertEqual((WORK / "parts_cli" / "analysis.json").read_bytes(),
                         (WORK / "parts_out" / "analysis.json").read_bytes())

    def test_a_dump_together_with_its_own_store_is_refused(self):
        # Each (L, Sigma) point comes from one store (campaign/store_union.hpp).
        with self.assertRaises(ValueError):
            ys.analyze([self.dump, self.db], WORK / "twice_out", bootstrap=0)

    def test_output_onto_the_input_is_refused(self):
        with self.assertRaises(ValueError):
            ys.analyze(self.dump, self.dump)


class AtomicOutput(unittest.TestCase):
    """Outputs through io::AtomicFile: all written before any is renamed into place."""

    def test_a_failed_write_leaves_the_previous_files(self):
        for name, source in (("store", tiny_store()["db"]), ("csv", write_csv(WORK / "atomic.csv"))):
            out = WORK / f"atomic_{name}_out"
            out.mkdir()
            (out / "analysis.json").write_text("previous analysis\n")
            (out / "points.csv").write_text("previous points\n")
            (out / "fss_scan.csv").mkdir()  # the last file cannot be written
            with self.assertRaises(ValueError):
                ys.analyze(source, out, bootstrap=0)
            self.assertEqual((out / "analysis.json").read_text(), "previous analysis\n")
            self.assertEqual((out / "points.csv").read_text(), "previous points\n")
            self.assertEqual(sorted(p.name for p in out.iterdir()),
                             ["analysis.json", "fss_scan.csv", "points.csv"])  # no temporary

    def test_a_successful_write_replaces_every_file(self):
        csv = write_csv(WORK / "replace.csv", seed=2)
        out = WORK / "replace_out"
        out.mkdir()
        for name in ("analysis.json", "points.csv", "fss_scan.csv"):
            (out / name).write_text("previous\n")
        a = ys.analyze(csv, out, bootstrap=0)
        self.assertEqual(json.loads((out / "analysis.json").read_text()), a["json"])
        self.assertEqual(len(a["points"]), 16)
        self.assertEqual(sorted(p.name for p in out.iterdir()),
                         ["analysis.json", "fss_scan.csv", "points.csv"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
