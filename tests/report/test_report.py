#!/usr/bin/python3
"""The report (plots/make_report.py) from the synthetic analysis.json of
plots/synthetic_analysis.py: every expected figure of the paper's numbering is drawn with data,
the html is self-contained and shows the reference values, a null fss summary skips the
collapses with a reason, and bad input or a failing figure exits non-zero without index.html.

Run: /usr/bin/python3 tests/report/test_report.py   (YS_PLOTS_DIR overrides the plots folder)
"""
import copy
from html import escape as html_escape
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

PLOTS = pathlib.Path(os.environ.get("YS_PLOTS_DIR",
                                    pathlib.Path(__file__).resolve().parents[2] / "plots"))
KEY = "shear2d"
EXPECTED = ["fig2a", "fig2b", "km", "fig3a", "fig3b", "fig7", "fig8", "nu_profile", "fig10", "fig5a",
            "fig5b", "fig6", "profile", "sigma_c_profile"]
COLLAPSES = ["fig3b", "fig7", "fig10"]


def run(script, *args):
    return subprocess.run([sys.executable, str(PLOTS / script), *map(str, args)],
                          capture_output=True, text=True, timeout=120)


def write_analysis(folder, analysis):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "analysis.json").write_text(json.dumps(analysis))


class ReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.root = pathlib.Path(cls.tmp.name)
        gen = run("synthetic_analysis.py", cls.root / "synthetic")
        assert gen.returncode == 0, gen.stderr
        cls.analysis = json.loads((cls.root / "synthetic" / "analysis.json").read_text())
        cls.full = run("make_report.py", cls.root / "synthetic", "-o", cls.root / "full")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def manifest(self, out):
        return json.loads((self.root / out / "manifest.json").read_text())

    def test_full_report_builds(self):
        self.assertEqual(self.full.returncode, 0, self.full.stderr)
        manifest = self.manifest("full")
        self.assertTrue(manifest["complete"])
        self.assertEqual(manifest["skipped"], [])
        drawn = {f["name"]: f for f in manifest["figures"]}
        for fig in EXPECTED:
            with self.subTest(figure=fig):
                entry = drawn[f"{fig}_{KEY}"]
                self.assertGreater(entry["n_data_points"], 0)
                self.assertGreater(entry["n_artists_with_data"], 0)
                for ext, magic in (("png", b"\x89PNG"), ("pdf", b"%PDF")):
                    path = self.root / "full" / "figures" / f"{fig}_{KEY}.{ext}"
                    self.assertIn(f"figures/{fig}_{KEY}.{ext}", entry["files"])
                    self.assertTrue(path.read_bytes().startswith(magic), path)

    def assert_no_empty_panel(self, manifest):
        """Every drawn figure has a caption and every panel shows data or says why it has none."""
        for f in manifest["figures"]:
            with self.subTest(figure=f["name"]):
                self.assertTrue(f.get("caption", "").strip(), f"{f['name']}: no caption")
                self.assertTrue(f.get("panels"), f"{f['name']}: no panels recorded")
                for i, panel in enumerate(f["panels"]):
                    self.assertTrue(panel["n_artists_with_data"] > 0 or panel["n_texts"] > 0,
                                    f"{f['name']}: panel {i} is empty (no data, no text)")

    def test_no_empty_panel_or_missing_caption(self):
        self.assert_no_empty_panel(self.manifest("full"))
        analysis = copy.deepcopy(self.analysis)
        analysis["fss"][0]["summary"] = None
        write_analysis(self.root / "nullfss_panels", analysis)
        result = run("make_report.py", self.root / "nullfss_panels", "-o", self.root / "np_out")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assert_no_empty_panel(self.manifest("np_out"))
        # The check itself fails on an empty panel and on a missing caption.
        for bad in ({"name": "x", "caption": "c", "panels": [{"n_artists_with_data": 0, "n_texts": 0}]},
                    {"name": "y", "caption": " ", "panels": [{"n_artists_with_data": 3, "n_texts": 0}]}):
            with self.assertRaises(AssertionError):
                ReportTest.assert_no_empty_panel(unittest.TestCase(), {"figures": [bad]})

    def test_html_is_self_contained_with_references(self):
        html = (self.root / "full" / "index.html").read_text()
        for fig in EXPECTED:
            self.assertIn(f'<figure id="{fig}_{KEY}"><img alt="{fig}_{KEY}" src="data:image/png;base64,', html)
        for value, err in self.analysis["reference"]["shear2"].values():
            self.assertIn(f"{value:g} &plusmn; {err:g}", html)
        self.assertIn(self.analysis["version"], html)
        self.assertIn(self.analysis["warnings"][0], html)
        self.assertIn('class="warnings"', html)
        for section in ("Houdayer-Hartmann", "bootstrap", "FSS scan", "KM median", "GOF p"):
            self.assertIn(section, html)
        self.assertNotIn('src="figures/', html)
        self.assertNotIn("<link", html)

    def test_several_stores_are_listed_with_their_time_steps(self):
        analysis = copy.deepcopy(self.analysis)
        analysis["sources"] = [
            {"path": "small.db", "trials": 400, "dt_frac": 0.05, "seed": 2018,
             "points": [[2, 7, 0.1], [2, 10, 0.1]]},
            {"path": "large.db", "trials": 100, "dt_frac": 0.1, "seed": 7, "points": [[2, 28, 0.1]]}]
        write_analysis(self.root / "two_stores", analysis)
        result = run("make_report.py", self.root / "two_stores", "-o", self.root / "two_out")
        self.assertEqual(result.returncode, 0, result.stderr)
        html = (self.root / "two_out" / "index.html").read_text()
        self.assertIn("Stores analysed together", html)
        self.assertIn("<tr><td>small.db</td><td>0.05</td><td>2018</td><td>400</td><td>7, 10</td></tr>",
                      html)
        self.assertIn("<tr><td>large.db</td><td>0.1</td><td>7</td><td>100</td><td>28</td></tr>", html)
        # One store (or CSV input): no table.
        self.assertNotIn("Stores analysed together", (self.root / "full" / "index.html").read_text())

    def test_headline_block(self):
        html = (self.root / "full" / "index.html").read_text()
        self.assertIn('class="headline"', html)
        h = self.analysis["fss"][0]["headline"]
        self.assertIn(f"{h['sigma_c']['value']:.4g} &plusmn; {h['sigma_c']['err']:.2g}", html)
        self.assertIn("68 % interval", html)
        self.assertIn("Bold: the headline window", html)
        self.assertIn(html_escape(self.analysis["fss"][0]["warnings"][0]["message"]), html)

    def test_no_headline_says_why(self):
        # Issue #15 items: no accepted fit gives a sentence, Fig. 8 (a)-(c) say so, no bold row is
        # announced without one, unfitted rows are not shown as results, the p floor is "< x".
        analysis = copy.deepcopy(self.analysis)
        fss = analysis["fss"][0]
        fss["headline"] = {"sigma_c": None, "nu": None, "beta_over_nu": None,
                           "reason": "no headline estimate: none of the 12 scan windows is acceptable (12 span too few sizes)"}
        fss["best"] = None
        for e in fss["scan"]:
            e.update(acceptable=False, rejected="2 sizes < 3", headline=False)
        fss["scan"].append({"x_max": 0.1, "L_min": 32, "n_points": 2, "n_params": 7, "dof": -5,
                            "converged": False, "acceptable": False, "rejected": "dof = -5 < 1: not fitted"})
        analysis["points"][0]["exp_gof"]["p_value"] = 1 / 201
        analysis["points"][0]["exp_gof"]["n_resamples"] = 200
        write_analysis(self.root / "nohead", analysis)
        result = run("make_report.py", self.root / "nohead", "-o", self.root / "nohead_out")
        self.assertEqual(result.returncode, 0, result.stderr)
        html = (self.root / "nohead_out" / "index.html").read_text()
        self.assertIn("No headline estimate.</b> no headline estimate: none of the 12", html)
        self.assertNotIn("Bold: the headline window", html)
        self.assertIn("not fitted (dof &lt; 1)", html)
        self.assertIn("&lt; 0.005", html)
        fig8 = next(f for f in self.manifest("nohead_out")["figures"] if f["name"] == f"fig8_{KEY}")
        self.assertIn("No window is acceptable", fig8["caption"])

    def test_null_summary_skips_collapses(self):
        analysis = copy.deepcopy(self.analysis)
        analysis["fss"][0]["summary"] = None
        analysis["fss"][0]["headline"]["sigma_c"] = None  # the collapses follow the headline
        write_analysis(self.root / "nullfss", analysis)
        result = run("make_report.py", self.root / "nullfss", "-o", self.root / "nullfss_out")
        self.assertEqual(result.returncode, 0, result.stderr)
        manifest = self.manifest("nullfss_out")
        self.assertTrue(manifest["complete"])
        skipped = {s["name"]: s["reason"] for s in manifest["skipped"]}
        drawn = {f["name"] for f in manifest["figures"]}
        for fig in COLLAPSES:
            self.assertIn("summary", skipped[f"{fig}_{KEY}"])
            self.assertNotIn(f"{fig}_{KEY}", drawn)
            self.assertFalse((self.root / "nullfss_out" / "figures" / f"{fig}_{KEY}.png").exists())
        self.assertIn(f"fig3a_{KEY}", drawn)
        html = (self.root / "nullfss_out" / "index.html").read_text()
        self.assertIn("fss summary is null", html)

    def assert_fails_cleanly(self, folder, out, needle):
        (self.root / out).mkdir(parents=True, exist_ok=True)
        (self.root / out / "index.html").write_text("stale report from an earlier run")
        result = run("make_report.py", self.root / folder, "-o", self.root / out)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn(needle, result.stderr)
        self.assertFalse((self.root / out / "index.html").exists())
        self.assertFalse(self.manifest(out)["complete"])

    def test_missing_analysis_fails(self):
        (self.root / "empty").mkdir()
        self.assert_fails_cleanly("empty", "empty_out", "cannot read")

    def test_garbled_analysis_fails(self):
        (self.root / "garbled").mkdir()
        (self.root / "garbled" / "analysis.json").write_text('{"schema": 1, "points": [')
        self.assert_fails_cleanly("garbled", "garbled_out", "not valid analysis JSON")

    def test_point_without_size_fails(self):
        analysis = copy.deepcopy(self.analysis)
        del analysis["points"][3]["L"]
        write_analysis(self.root / "nosize", analysis)
        self.assert_fails_cleanly("nosize", "nosize_out", 'points[3] lacks a valid "L"')

    def test_failing_figure_leaves_no_index(self):
        analysis = copy.deepcopy(self.analysis)
        for p in analysis["points"]:
            p["gammas"] = ["not a number"] * len(p["gammas"])
        write_analysis(self.root / "badgammas", analysis)
        self.assert_fails_cleanly("badgammas", "badgammas_out", f"figure fig2a_{KEY} failed")
        failed = {f["name"] for f in self.manifest("badgammas_out")["failed"]}
        self.assertIn(f"fig2a_{KEY}", failed)


if __name__ == "__main__":
    unittest.main(verbosity=2)
