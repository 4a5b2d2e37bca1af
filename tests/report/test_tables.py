#!/usr/bin/python3
"""results/tables.py (the Markdown tables of docs/reproduction.md) on the synthetic analysis.json
of plots/synthetic_analysis.py: each (L, Sigma) cell is the point's mean with its robust error in
brackets, the headline row carries the fitted values beside the paper's, and a file that is not
an analysis.json exits non-zero naming it.

Run: /usr/bin/python3 tests/report/test_tables.py
"""
import json
import pathlib
import subprocess
import sys
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "results"))
from tables import bracket  # noqa: E402


def run(*args):
    return subprocess.run([sys.executable, str(ROOT / "results" / "tables.py"), *map(str, args)],
                          capture_output=True, text=True, timeout=60)


class BracketTest(unittest.TestCase):
    def test_two_digits_of_the_error_in_the_last_places(self):
        self.assertEqual(bracket(0.010912, 0.00118), "0.0109(12)")
        self.assertEqual(bracket(0.2743, 0.0441), "0.274(44)")
        self.assertEqual(bracket(14.83, 2.41), "14.8(24)")
        self.assertEqual(bracket(123.4, 15.2), "123(15)")

    def test_an_error_that_rounds_up_a_decade_keeps_two_digits(self):
        self.assertEqual(bracket(0.5, 0.0999), "0.50(10)")

    def test_no_error_gives_three_significant_digits(self):
        self.assertEqual(bracket(0.123456, None), "0.123")
        self.assertEqual(bracket(None, 0.1), "-")


class TablesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = pathlib.Path(cls.tmp.name)
        gen = subprocess.run([sys.executable, str(ROOT / "plots" / "synthetic_analysis.py"),
                              root], capture_output=True, text=True, timeout=120)
        assert gen.returncode == 0, gen.stderr
        cls.path = root / "analysis.json"
        cls.analysis = json.loads(cls.path.read_text())
        cls.res = run(cls.path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_every_point_is_a_cell_of_its_size_row(self):
        self.assertEqual(self.res.returncode, 0, self.res.stderr)
        rows = {line.split("|")[1].strip(): line for line in self.res.stdout.splitlines()
                if line.startswith("| ") and line.split("|")[1].strip().isdigit()}
        points = [p for p in self.analysis["points"] if p["geometry"] == "shear" and p["dim"] == 2]
        self.assertEqual(sorted(int(L) for L in rows), sorted({p["L"] for p in points}))
        for p in points:
            cell = bracket(p["mean_mle"], p["sem_mle"]) + f" [{p['n']}]"
            self.assertIn(cell, rows[str(p["L"])], (p["L"], p["sigma"]))

    def test_sizes_option_keeps_only_those_rows(self):
        L = min(p["L"] for p in self.analysis["points"])
        res = run(self.path, "--sizes", L)
        self.assertEqual(res.returncode, 0, res.stderr)
        size_rows = [line for line in res.stdout.splitlines()
                     if line.startswith("| ") and line.split("|")[1].strip().isdigit()]
        self.assertEqual([int(r.split("|")[1]) for r in size_rows], [L])

    def test_headline_beside_the_paper(self):
        h = self.analysis["fss"][0]["headline"]
        line = next(x for x in self.res.stdout.splitlines() if x.startswith("| Sigma_c |"))
        self.assertIn("0.11 +- 0.01", line)
        self.assertIsNotNone(h["sigma_c"]["value"])  # the synthetic file has a headline
        self.assertIn(f"{h['sigma_c']['value']:.3g} +- {h['sigma_c']['err']:.2g}", line)

    def test_no_headline_says_not_determined_and_why(self):
        a = json.loads(self.path.read_text())
        h = a["fss"][0]["headline"]
        for k in ("sigma_c", "nu", "beta_over_nu"):
            h[k] = None
        h["reason"] = "no headline estimate: none of the 8 scan windows is acceptable"
        path = pathlib.Path(self.tmp.name) / "none.json"
        path.write_text(json.dumps(a))
        res = run(path)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertIn("| nu | 1.84 +- 0.3 | not determined |", res.stdout)
        self.assertIn("- no headline estimate: none of the 8", res.stdout)

    def test_a_file_that_is_not_analysis_json_exits_nonzero_naming_it(self):
        bad = pathlib.Path(self.tmp.name) / "broken.json"
        bad.write_text("{not json")
        res = run(bad)
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("broken.json", res.stderr)


if __name__ == "__main__":
    unittest.main()
