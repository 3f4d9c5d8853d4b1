"""Unit tests of fdem report's helpers (src/fdem/report), run by ctest as
Report.PythonHelpers: /usr/bin/python3 -B test_report_helpers.py (unittest, stdlib only)."""
import itertools
import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "src", "fdem", "report"))

import numpy as np  # noqa: E402

from report_geometry import pair_positions  # noqa: E402
from report_pages import table_html  # noqa: E402
from report_style import distinct_colors, noise_floor, point_label, show, show_cell  # noqa: E402


class FakeRun:
    """What pair_positions reads of a run: summary.json and case.resolved.toml."""

    def __init__(self, summary, case):
        self.summary, self.case = summary, case

    def from_summary(self, keys, kind, default=None):
        from report_files import setting
        return setting("summary.json", self.summary, keys, kind, default)

    def from_case(self, keys, kind, default=None):
        from report_files import setting
        return setting("case.resolved.toml", self.case, keys, kind, default)


CASE = {"geometry": {"cracks": [{"name": "crack", "center": [0.0125, 0.025], "length": 0.0166667,
                                 "angle": 30.0, "tip_taper": 1e-3, "aperture": 5e-8}]},
        "monitors": {"crack_pairs": 15}}


class NoiseFloor(unittest.TestCase):
    def test_median_away_from_harmonics(self):
        # A white floor of 1e-6 with harmonics of 1, 0.1, ... at k f: the floor
        # must come out as the floor, untouched by the lines (which a mean
        # over all bins would not be: 1.11 / 120 bins = 9e-3).
        f = np.arange(0, 600e3, 5e3)
        amp = np.full(f.size, 1e-6)
        for k in range(1, 6):
            i = int(k * 100e3 / 5e3)
            amp[i - 2:i + 3] = 10.0 ** -(k - 1)
        self.assertAlmostEqual(noise_floor(f, amp, 100e3, 5), 1e-6, delta=1e-12)

    def test_no_fundamental_no_floor(self):
        self.assertTrue(math.isnan(noise_floor(np.arange(4.0), np.ones(4), None, 5)))


class PositionAxis(unittest.TestCase):
    def test_fallback_from_the_case_is_centred_on_zero(self):
        xyz, source = pair_positions(FakeRun({}, CASE), "crack", 15)
        s, x, y = xyz
        self.assertIn("case.resolved.toml", source)
        # Pairs at the centres of 15 equal intervals of the uniform part
        # [-L/2 + taper, L/2 - taper]: symmetric about 0 to rounding.
        self.assertAlmostEqual(s.mean(), 0.0, delta=1e-15)
        self.assertAlmostEqual(s[0], -0.0166667 / 2 + 1e-3 + (0.0166667 - 2e-3) / 30, delta=1e-15)
        self.assertTrue(np.all(np.diff(s) > 0))
        # On the crack's line, at 30 degrees through its centre.
        np.testing.assert_allclose(y - 0.025, np.tan(math.radians(30)) * (x - 0.0125), atol=1e-15)

    def test_from_summary_pairs(self):
        pairs = [{"s": v, "x": 0.0125 + v, "y": 0.025} for v in np.linspace(-7e-3, 7e-3, 15)]
        xyz, source = pair_positions(FakeRun({"cracks": {"crack": {"pairs": pairs}}}, CASE),
                                     "crack", 15)
        self.assertIn("summary.json", source)
        np.testing.assert_allclose(xyz[0], np.linspace(-7e-3, 7e-3, 15), atol=0)
        self.assertAlmostEqual(xyz[0].mean(), 0.0, delta=1e-18)


class Colours(unittest.TestCase):
    def test_thirty_lines_thirty_distinct_colours(self):
        colors = np.array(distinct_colors(30))
        self.assertEqual(colors.shape, (30, 3))
        nearest = min(np.linalg.norm(a - b) for a, b in itertools.combinations(colors, 2))
        # 0.1 in RGB (of sqrt(3) = 1.73) tells two lines apart at a glance;
        # a 10-colour cycle repeats, at distance 0.
        self.assertGreater(nearest, 0.1)


class Tables(unittest.TestCase):
    def test_no_python_spellings(self):
        cells = [show(True), show(False), show(None), show([1.0, None]), show_cell(""),
                 show_cell("true"), show_cell("1e-08")]
        text = table_html(["a"] * len(cells), [cells])
        for word in ("True", "False", "None"):
            self.assertNotIn(word, text)
        self.assertEqual(cells[:3], ["true", "false", "\u2014"])

    def test_labels_in_strain_and_millimetres(self):
        label = point_label(["geometry.cracks.0.enabled", "excitation.0.displacement_amplitude"],
                            ["false", "5e-10"], 0.05)
        self.assertEqual(label, "intact, \u03b5 = 1e-08, A_d = 5e-07 mm")
        self.assertEqual(point_label(["geometry.cracks.0.aperture"], ["5e-08"]), "a = 5e-05 mm")


if __name__ == "__main__":
    unittest.main()
