"""formatting and plotting: numbers, tables and settings as report.md shows them, and each
planner's colour from study.json's planner_info."""
import math
import unittest

from uavca_report.formatting import ffield, fnum, md_table, setting_text, with_ci
from uavca_report.plotting import EXTRA_COLORS, planner_color


class Text(unittest.TestCase):
    def test_numbers(self):
        self.assertEqual(fnum(0.12345), "0.123")
        self.assertEqual(fnum(3), "3")
        self.assertEqual(fnum(math.nan), "n/a")
        self.assertEqual(fnum(None), "n/a")
        self.assertEqual(ffield(500.0), "500")
        self.assertEqual(ffield(707.5), "707.5")
        self.assertEqual(with_ci(0.5, 0.25, 0.75, 2), "0.50 [0.25, 0.75]")
        self.assertEqual(with_ci(0.5, -0.25, math.nan, 1, sign=True), "+0.5 [-0.2, n/a]")
        self.assertEqual(with_ci(math.nan, 0, 1, 1), "n/a")

    def test_a_table_escapes_its_cells(self):
        self.assertEqual(md_table(["a", "b"], [(1, "x|y")]), "| a | b |\n|---|---|\n| 1 | x\\|y |")

    def test_settings(self):
        self.assertEqual(setting_text({}), "none")
        self.assertEqual(setting_text({"b": 2, "a": "x"}), "`a=x`; `b=2`")
        self.assertEqual(setting_text([1, 2]), "1, 2")


class Study:
    def __init__(self, planners, info):
        self.planners = planners
        self.settings = {"planner_info": info} if info is not None else {}


class Colours(unittest.TestCase):
    def test_from_the_registry_through_study_json(self):
        s = Study(["none", "orca", "new-one", "other"], {"none": {"colour": "#444444"}, "orca": {"colour": "#ff0000"}})
        self.assertEqual(planner_color(s, "none"), "#444444")
        self.assertEqual(planner_color(s, "orca"), "#ff0000")
        # a planner that planner_info does not name takes a spare colour by its place among those
        self.assertEqual(planner_color(s, "new-one"), EXTRA_COLORS[0])
        self.assertEqual(planner_color(s, "other"), EXTRA_COLORS[1])
        self.assertEqual(planner_color(Study(["a", "b"], None), "b"), EXTRA_COLORS[1])
