"""Rules of the thesis's statements on the deviation ratio (Fig. 4.2, 4.5, 4.9)."""
import math
import re

from ..formatting import fnum
from ..statistics import mean
from .base import REL_TOL, Rule, Verdict, as_list, not_eval, rule


@rule
class RatioOfMeans(Rule):
    """dev-500-ratio-4-8: the conservative mean about 1.5 x the aggressive one."""

    id = "dev-500-ratio-4-8"

    def evaluate(self, ev, c):
        field = c["field_m"]
        counts = as_list(c["uavs"])
        r = ev.check_all(c, counts)
        if r:
            return not_eval(r)
        want = float(re.search(r"about ([\d.]+)", c["relation"]).group(1))
        parts, ok, notes, gap = [], True, [], 0.0
        for n in counts:
            mc = mean(ev.s.values("deviation_ratio_mean", field, n, ev.planner("conservative")))
            ma = mean(ev.s.values("deviation_ratio_mean", field, n, ev.planner("aggressive")))
            ratio = mc / ma
            ok &= abs(ratio - want) / want <= REL_TOL
            if abs(ratio - want) >= abs(gap) * want:
                gap = (ratio - want) / want
            parts.append(f"{n} UAVs: {mc:.3f} / {ma:.3f} = {ratio:.2f}")
            ex = (mc - 1) / (ma - 1) if ma > 1 else math.nan
            notes.append(f"{n} UAVs {fnum(ex, 2)}")
        base = ev.baseline_of(lambda pl: "; ".join(
            f"{n}: {mean(ev.s.values('deviation_ratio_mean', field, n, pl)):.3f}" for n in counts), field, counts[0])
        v = Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                    f"ratio of the mean per-run deviation ratios (conservative / aggressive) at each UAV count, "
                    f"tolerance ±{REL_TOL:.0%} relative of {want:g}; ratio of the excess deviations (ratio − 1): "
                    + ", ".join(notes))
        v.gap = ("rel", gap)         # the UAV count farthest from the thesis's ratio
        return v


@rule
class RatioOfMaxima(Rule):
    """dev-500-8-max: the aggressive maximum about 1.5 x the conservative one."""

    id = "dev-500-8-max"

    def evaluate(self, ev, c):
        field, n = c["field_m"], c["uavs"]
        r = ev.check_all(c, [n])
        if r:
            return not_eval(r)
        want = float(re.search(r"about ([\d.]+)", c["relation"]).group(1))
        ma = float(ev.s.values("deviation_ratio_mean", field, n, ev.planner("aggressive")).max())
        mc = float(ev.s.values("deviation_ratio_mean", field, n, ev.planner("conservative")).max())
        ratio = ma / mc
        ok = abs(ratio - want) / want <= REL_TOL
        base = ev.baseline_of(lambda pl: fnum(float(ev.s.values("deviation_ratio_mean", field, n, pl).max()), 2), field, n)
        v = Verdict("MATCHES" if ok else "DIFFERS", f"{ma:.2f} / {mc:.2f} = {ratio:.2f}", "", base,
                    f"largest per-run deviation ratio, aggressive / conservative; tolerance ±{REL_TOL:.0%} relative of {want:g}")
        v.gap = ("rel", (ratio - want) / want)
        return v
