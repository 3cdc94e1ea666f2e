"""Rules of the value statements ("P(conflicts <= 100) = 0.01", "deviation ratio, 99th
percentile = 3.5", "max deviation ratio = 6", "survivors in the worst run = 3"): this study's
value beside the thesis's, within the rule's tolerance. Asked in the order they are registered."""
import math
import re

import numpy as np

from ..formatting import fnum
from ..statistics import nearest_rank
from .base import COUNT_TOL, PROB_TOL, REL_TOL, Rule, metric_column, not_eval, rule


@rule
class WorstRunSurvivors(Rule):
    """The fewest survivors in any run of either heuristic, in UAVs."""

    def matches(self, c):
        return "value" in c and "survivors in the worst run" in c.get("metric", "")

    def evaluate(self, ev, c):
        field, n, val = c["field_m"], c["uavs"], c["value"]
        r = ev.check_all(c, [n])
        if r:
            return not_eval(r)
        parts, worst = [], math.inf
        stat = lambda pl: float(ev.s.values("survivors", field, n, pl).min())  # noqa: E731
        for h in ev.heuristics(c):
            w = stat(ev.planner(h))
            worst = min(worst, w)
            parts.append(f"{h} {int(w)}")
        return ev.num_verdict("count", worst, val, ev.base_num(stat, field, n),
                                f"fewest survivors in any run of either heuristic; tolerance ±{COUNT_TOL} UAV",
                                f"{int(worst)} ({', '.join(parts)})", col="survivors")


class OneConfiguration(Rule):
    """A value of one field, heuristic and UAV count: `judge` gives the verdict once the study is
    known to have run that configuration."""

    pattern = None      # what the metric's text starts with (re.match)

    def matches(self, c):
        return "value" in c and bool(self.pattern.match(c.get("metric", "")))

    def evaluate(self, ev, c):
        field, h, n = c.get("field_m"), c.get("heuristic"), c.get("uavs")
        if field is None or h is None or n is None or isinstance(n, list):
            return not_eval("the claim does not name one field, heuristic and UAV count")
        p = ev.planner(h)
        r = ev.need(field, n, p)
        if r:
            return not_eval(r)
        return self.judge(ev, field, n, p, c["value"], self.pattern.match(c.get("metric", "")))

    def judge(self, ev, field, n, p, val, m):
        raise NotImplementedError


@rule
class Probability(OneConfiguration):
    """P(metric <= x): the fraction of the runs, within PROB_TOL absolute."""

    pattern = re.compile(r"P\((.+?)\s*<=\s*([\d.]+)\)")

    def judge(self, ev, field, n, p, val, m):
        col = metric_column(m.group(1))
        thr = float(m.group(2))
        stat = lambda pl: float(np.mean(ev.s.values(col, field, n, pl) <= thr))  # noqa: E731
        note = f"fraction of the {len(ev.s.values(col, field, n, p))} runs; tolerance ±{PROB_TOL}"
        return ev.num_verdict("prob", stat(p), val, ev.base_num(stat, field, n), note, col=col)


@rule
class Quantile(OneConfiguration):
    """A nearest-rank percentile over the runs, within REL_TOL relative; for the deviation ratio
    the note gives the same percentile over the UAVs."""

    pattern = re.compile(r"(.+?),\s*(\d+(?:\.\d+)?)(?:st|nd|rd|th) percentile")

    def judge(self, ev, field, n, p, val, q):
        col = metric_column(q.group(1))
        qq = float(q.group(2)) / 100
        stat = lambda pl: nearest_rank(ev.s.values(col, field, n, pl), qq)  # noqa: E731
        note = f"nearest-rank quantile over {len(ev.s.values(col, field, n, p))} runs; tolerance ±{REL_TOL:.0%} relative"
        if col == "deviation_ratio_mean":
            uv = ev.s.uav_deviation(field, n, p)
            note += f"; over the {len(uv)} UAVs instead of the runs: {fnum(nearest_rank(uv, qq), 2)}"
        return ev.num_verdict("rel", stat(p), val, ev.base_num(stat, field, n), note, col=col)


@rule
class Maximum(OneConfiguration):
    """The largest per-run value, within REL_TOL relative."""

    pattern = re.compile(r"max ", re.IGNORECASE)

    def judge(self, ev, field, n, p, val, m):
        metric = m.string
        col = metric_column(metric)
        stat = lambda pl: (float(ev.s.values(col, field, n, pl).max())  # noqa: E731
                           if len(ev.s.values(col, field, n, pl)) else math.nan)
        note = f"largest per-run value of {len(ev.s.values(col, field, n, p))} runs; tolerance ±{REL_TOL:.0%} relative"
        if col == "deviation_ratio_mean":
            dm = ev.s.values("deviation_ratio_max", field, n, p)
            if len(dm):
                note += f"; largest single UAV's ratio: {fnum(float(dm.max()), 2)}"
        return ev.num_verdict("rel", stat(p), val, ev.base_num(stat, field, n), note, col=col)


@rule
class OtherValue(OneConfiguration):
    """Any other value statement: not evaluated, once the configuration is known to exist."""

    pattern = re.compile("")

    def judge(self, ev, field, n, p, val, m):
        return not_eval("no mechanical rule for this metric")
