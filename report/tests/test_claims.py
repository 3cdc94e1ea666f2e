"""claims: the registry of rules, and verdicts worked out by hand on small studies."""
import json
import os

from uavca_report.claims import BY_ID, VALUE_RULES, Evaluator
from uavca_report.claims.values import OtherValue, Probability, Quantile
from uavca_report.data import Study

from .support import FolderTest, run_row, uav_rows, write_study

THESIS_FIGURES = os.path.join(os.path.dirname(__file__), "..", "..", "reference", "thesis-figures.json")


def conflicts_study(d, conservative, aggressive=None, settings=None):
    """500 m, 4 UAVs: one run per scenario of each planner, with these conflicts."""
    runs, uavs = [], []
    for planner, values in (("astar-conservative", conservative), ("astar-aggressive", aggressive)):
        for s, c in enumerate(values or []):
            rid = f"{planner}-{s}"
            runs.append(run_row(rid, planner, s, uavs=4, conflicts=c, deviation_ratio_mean=1.0 + c / 1000))
            uavs += uav_rows(rid, 4, deviation=1.0 + c / 1000)
    write_study(d, runs, uavs, settings if settings is not None else {"scenarios": len(conservative)})
    return Study(d)


def probability_claim(value):
    return {"id": "conf-500-cons-4", "metric": "P(conflicts <= 100)", "field_m": 500,
            "heuristic": "conservative", "uavs": 4, "value": value}


class Registry(FolderTest):
    def test_every_statement_of_the_thesis_has_its_rule(self):
        with open(THESIS_FIGURES, encoding="utf-8") as f:
            claims = json.load(f)["claims"]
        relations = [c["id"] for c in claims if "value" not in c]
        self.assertEqual(sorted(set(relations) - set(BY_ID)), [])
        # the value statements go to the value rules, the catch-all last
        self.assertIsInstance(VALUE_RULES[-1], OtherValue)
        for c in claims:
            if "value" in c and c["id"] not in BY_ID:
                rule = next(r for r in VALUE_RULES if r.matches(c))
                self.assertNotIsInstance(rule, OtherValue, c["id"])

    def test_rules_answer_their_own_statement_only(self):
        for cid, rule in BY_ID.items():
            self.assertEqual(rule.id, cid)
            self.assertTrue(rule.matches({"id": cid}))
            self.assertFalse(rule.matches({"id": cid + "-not"}))
        self.assertTrue(Probability().matches(probability_claim(0.5)))
        self.assertFalse(Quantile().matches(probability_claim(0.5)))


class Verdicts(FolderTest):
    def test_a_probability_within_its_tolerance(self):
        # conflicts 0, 50, 150, 250: P(conflicts <= 100) = 0.50, within ±0.05 of 0.54, not of 0.56
        s = conflicts_study(self.tmp, [0, 50, 150, 250])
        ev = Evaluator(s)
        for thesis, status, diff in ((0.5, "MATCHES", "+0.00"), (0.54, "MATCHES", "-0.04"),
                                     (0.46, "MATCHES", "+0.04"), (0.56, "DIFFERS", "-0.06")):
            v = ev.evaluate(probability_claim(thesis))
            self.assertEqual((v.status, v.ours, v.diff), (status, "0.50", diff), thesis)
            self.assertEqual(v.gap[0], "prob")
        self.assertEqual(v.thesis, "P(conflicts <= 100) = 0.56")

    def test_a_nearest_rank_percentile(self):
        # deviation ratios 1.000, 1.050, 1.150, 1.250: the 50th percentile is 1.05 (nearest rank),
        # 3.5 % off 1.0875, within 15 %; 1.30 is 19 % off
        s = conflicts_study(self.tmp, [0, 50, 150, 250])
        claim = {"id": "x", "metric": "deviation ratio, 50th percentile", "field_m": 500,
                 "heuristic": "conservative", "uavs": 4}
        v = Evaluator(s).evaluate(dict(claim, value=1.0875))
        self.assertEqual((v.status, v.ours), ("MATCHES", "1.05"))
        v = Evaluator(s).evaluate(dict(claim, value=1.30))
        self.assertEqual((v.status, v.ours, v.diff), ("DIFFERS", "1.05", "-19%"))

    def test_the_order_at_a_threshold(self):
        # at 200 conflicts: conservative P = 3/4, aggressive P = 1/4, so aggressive has more runs
        # above it, as the thesis says
        s = conflicts_study(self.tmp, [0, 50, 150, 250], [100, 300, 400, 500])
        claim = {"id": "conf-500-16-order", "metric": "conflicts", "field_m": 500, "uavs": 4,
                 "relation": "aggressive > conservative (compared at 200 conflicts)"}
        v = Evaluator(s).evaluate(claim)
        self.assertEqual(v.status, "MATCHES")
        self.assertTrue(v.ours.startswith("P(≤200): aggressive 0.25, conservative 0.75"), v.ours)
        self.assertEqual(v.gap, ("cdf", -0.5))

    def test_what_is_not_evaluated_says_why(self):
        s = conflicts_study(self.tmp, [0, 50])
        ev = Evaluator(s)
        self.assertEqual(ev.evaluate({"id": "new", "metric": "conflicts", "relation": "fewer"}).note,
                         "no mechanical rule for this relation")
        self.assertEqual(ev.evaluate(dict(probability_claim(0.5), metric="median of something")).note,
                         "no mechanical rule for this metric")
        self.assertEqual(ev.evaluate(dict(probability_claim(0.5), uavs=16)).note,
                         "the study has no runs with 16 UAVs")
        self.assertEqual(ev.evaluate(dict(probability_claim(0.5), heuristic=None)).note,
                         "the claim does not name one field, heuristic and UAV count")
        # a rule that raises gives "evaluation failed", and the report goes on
        broken = {"id": "dev-500-ratio-4-8", "metric": "deviation ratio", "field_m": 500, "uavs": [4],
                  "heuristic": "conservative", "relation": "no number here"}
        self.assertTrue(ev.evaluate(broken).note.startswith("evaluation failed: "))

    def test_a_course_study_is_not_the_thesis_grid(self):
        s = conflicts_study(self.tmp, [0, 50], settings={"courses": ["a", "b"]})
        v = Evaluator(s).evaluate(probability_claim(0.5))
        self.assertEqual((v.status, v.note), ("not evaluated",
                                              "the study flew course files, not the thesis's generated scenarios"))
