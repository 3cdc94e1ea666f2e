"""The Evaluator: a study, the helpers the rules share (which planner a heuristic is, whether the
study ran a configuration, the baseline's value, a numeric verdict), and the dispatch of each
statement to its rule."""
import math

from ..formatting import ffield, fnum
from ..planners import BASELINE, HEURISTIC_PLANNER
from ..statistics import bootstrap_mean_ci, mean
from .base import BY_ID, COUNT_TOL, PROB_TOL, REL_TOL, VALUE_RULES, Verdict, as_list, claim_thesis_text, not_eval


class Evaluator:
    """Judges the thesis's statements on one study (`s`)."""

    def __init__(self, study):
        self.s = study

    def evaluate(self, c):
        """The Verdict of one statement of thesis-figures.json. A rule that cannot run (it raised)
        gives "not evaluated" with the reason: it must not stop the report."""
        thesis = claim_thesis_text(c)
        cid = c.get("id", "")
        try:
            if self.s.settings.get("courses"):
                v = not_eval("the study flew course files, not the thesis's generated scenarios")
            elif cid in BY_ID:
                v = BY_ID[cid].evaluate(self, c)
            elif "value" in c:       # the last value rule, OtherValue, takes any
                v = next(r for r in VALUE_RULES if r.matches(c)).evaluate(self, c)
            else:
                v = not_eval("no mechanical rule for this relation")
        except Exception as e:  # a rule that cannot run must not stop the report
            v = not_eval(f"evaluation failed: {e}")
        v.thesis = v.thesis or thesis
        return v

    # -- helpers of the rules
    def need(self, field, uavs, planner):
        if float(field) not in self.s.fields:
            return f"the study has no {ffield(field)} m runs"
        if planner not in self.s.planners:
            return f"the study did not run planner `{planner}`"
        if int(uavs) not in self.s.counts:
            return f"the study has no runs with {uavs} UAVs"
        if len(self.s.runs(field, uavs, planner)) == 0:
            return f"no runs of `{planner}` with {uavs} UAVs in the {ffield(field)} m field"
        return None

    def planner(self, heuristic):
        return HEURISTIC_PLANNER.get(heuristic, f"astar-{heuristic}")

    def heuristics(self, c):
        if c.get("heuristic"):
            return [c["heuristic"]]
        return ["conservative", "aggressive"]

    def check_all(self, c, counts=None, fields=None):
        fields = fields or [c.get("field_m")]
        counts = counts or as_list(c.get("uavs")) or self.s.counts
        for f in fields:
            for h in self.heuristics(c):
                for n in counts:
                    r = self.need(f, n, self.planner(h))
                    if r:
                        return r
        return None

    def baseline_of(self, fn, field, n):
        if BASELINE in self.s.planners and len(self.s.runs(field, n, BASELINE)):
            return fn(BASELINE)
        return ""

    def base_num(self, stat, field, n):
        """stat(planner) for the baseline, or NaN when the study has no baseline runs there."""
        if BASELINE in self.s.planners and len(self.s.runs(field, n, BASELINE)):
            return float(stat(BASELINE))
        return math.nan

    @staticmethod
    def within(kind, x, val):
        if kind == "prob":
            return abs(x - val) <= PROB_TOL
        if kind == "count":
            return abs(x - val) <= COUNT_TOL
        return val != 0 and abs(x - val) / abs(val) <= REL_TOL

    @staticmethod
    def diff_text(kind, x, val):
        if kind == "prob":
            return f"{x - val:+.2f}"
        if kind == "count":
            return f"{x - val:+.0f} UAVs"
        return f"{(x - val) / val:+.0%}" if val else "n/a"

    def num_verdict(self, kind, ours, val, bnum, note, ours_text=None, col=None):
        if not math.isfinite(ours):
            return not_eval("no value in the data")
        ok = self.within(kind, ours, val)
        d = self.diff_text(kind, ours, val)
        dec = 0 if kind == "count" else 2
        v = Verdict("MATCHES" if ok else "DIFFERS", ours_text or fnum(ours, dec), "",
                    fnum(bnum, dec) if math.isfinite(bnum) else "", f"difference {d}; " + note, d)
        v.nums = (kind, val, ours, bnum, col)
        v.gap = (kind, (ours - val) / abs(val) if kind == "rel" and val else ours - val)
        return v

    def paired_note(self, metric, field, n, pa, pb):
        a, b = self.s.paired(metric, field, n, pa, pb)
        if len(a) < 2:
            return ""
        lo, hi = bootstrap_mean_ci(a - b, f"pair|{metric}|{field}|{n}|{pa}|{pb}")
        sig = "excludes 0" if lo > 0 or hi < 0 else "includes 0"
        return f"; paired mean difference {mean(a - b):+.2f} [{lo:+.2f}, {hi:+.2f}] ({sig})"

    def similar(self, field, n, pa, pb, metric):
        a, b = self.s.paired(metric, field, n, pa, pb)
        ma, mb = mean(self.s.values(metric, field, n, pa)), mean(self.s.values(metric, field, n, pb))
        rel = abs(ma - mb) / max(abs(ma), abs(mb)) if max(abs(ma), abs(mb)) > 0 else 0.0
        inc0 = True
        if len(a) >= 2:
            lo, hi = bootstrap_mean_ci(a - b, f"pair|{metric}|{field}|{n}|{pa}|{pb}")
            inc0 = lo <= 0 <= hi
        return rel <= REL_TOL or inc0, ma, mb
