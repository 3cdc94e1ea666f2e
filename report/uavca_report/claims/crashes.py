"""Rules of the thesis's statements on crashes (Fig. 4.3, 4.6, 4.8)."""
import re

import numpy as np

from ..formatting import ffield
from ..statistics import mean
from .base import REL_TOL, Rule, Verdict, as_list, not_eval, rule


@rule
class FewCrashes(Rule):
    """crash-500-small: below 4 in every run, and none in over half of the runs."""

    id = "crash-500-small"

    def evaluate(self, ev, c):
        field = c["field_m"]
        counts = as_list(c["uavs"])
        r = ev.check_all(c, counts)
        if r:
            return not_eval(r)
        lim = float(re.search(r"below (\d+)", c["relation"]).group(1))
        ok, parts = True, []
        for h in ev.heuristics(c):
            for n in counts:
                v = ev.s.values("crashed_uavs", field, n, ev.planner(h))
                mx, zero = float(v.max()), float(np.mean(v == 0))
                ok &= mx < lim and zero > 0.5
                parts.append(f"{h} {n}: max {int(mx)}, P(0) {zero:.2f}")
        base = ev.baseline_of(lambda pl: "; ".join(
            f"{n}: max {int(ev.s.values('crashed_uavs', field, n, pl).max())}, "
            f"P(0) {np.mean(ev.s.values('crashed_uavs', field, n, pl) == 0):.2f}" for n in counts), field, counts[0])
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       f"matches if, for both heuristics and each of {counts} UAVs, every run loses fewer than "
                       f"{lim:g} UAVs and more than half the runs lose none")


@rule
class CrashOrder(Rule):
    """crash-500-order: aggressive > conservative above 8 UAVs, similar below 8."""

    id = "crash-500-order"

    def evaluate(self, ev, c):
        field = c["field_m"]
        pa, pc = ev.planner("aggressive"), ev.planner("conservative")
        r = ev.check_all(c, ev.s.counts)
        if r:
            return not_eval(r)
        above = [n for n in ev.s.counts if n > 8]
        below = [n for n in ev.s.counts if n < 8]
        if not above:
            return not_eval("the study has no UAV count above 8")
        ok, parts = True, []
        for n in above:
            ma = mean(ev.s.values("crashed_uavs", field, n, pa))
            mc = mean(ev.s.values("crashed_uavs", field, n, pc))
            ok &= ma > mc
            parts.append(f"{n} UAVs: aggressive {ma:.2f} vs conservative {mc:.2f}")
        for n in below:
            sim, ma, mc = ev.similar(field, n, pa, pc, "crashed_uavs")
            ok &= sim
            parts.append(f"{n} UAVs: {ma:.2f} vs {mc:.2f} ({'similar' if sim else 'not similar'})")
        base = ev.baseline_of(lambda pl: "; ".join(
            f"{n}: {mean(ev.s.values('crashed_uavs', field, n, pl)):.2f}" for n in ev.s.counts), field, ev.s.counts[0])
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       "mean crashed UAVs per run; '>' compares the means; 'similar' means within "
                       f"{REL_TOL:.0%} relative or a paired 95 % bootstrap interval of the difference that includes 0"
                       + ev.paired_note("crashed_uavs", field, above[-1], pa, pc))


@rule
class CrashesInTheLargerField(Rule):
    """crash-1000-order: far fewer at 16 UAVs than in 500 m; aggressive slightly more."""

    id = "crash-1000-order"

    def evaluate(self, ev, c):
        big = c["field_m"]
        small = 500.0
        if 16 not in ev.s.counts:
            return not_eval("the study has no runs with 16 UAVs")
        r = ev.check_all(c, ev.s.counts, [big, small])
        if r:
            return not_eval(r)
        ok, parts = True, []
        for h in ev.heuristics(c):
            p = ev.planner(h)
            mb, ms = mean(ev.s.values("crashed_uavs", big, 16, p)), mean(ev.s.values("crashed_uavs", small, 16, p))
            ok &= mb <= 0.5 * ms and ms > 0
            parts.append(f"{h} 16 UAVs: {ms:.2f} (500 m) → {mb:.2f}")
        pa, pc = ev.planner("aggressive"), ev.planner("conservative")
        tot = lambda pl: float(np.concatenate([ev.s.values("crashed_uavs", big, n, pl) for n in ev.s.counts]).mean())  # noqa: E731
        ta, tc = tot(pa), tot(pc)
        ok &= ta > tc
        parts.append(f"{ffield(big)} m, all UAV counts: aggressive {ta:.3f} vs conservative {tc:.3f}")
        base = ev.baseline_of(lambda pl: f"16 UAVs: {mean(ev.s.values('crashed_uavs', small, 16, pl)):.2f} → "
                                f"{mean(ev.s.values('crashed_uavs', big, 16, pl)):.2f}; all: {tot(pl):.3f}", big, 16)
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       "mean crashed UAVs per run; 'far fewer' means at most half the 500 m mean at 16 UAVs; "
                       "'slightly more' is checked as aggressive > conservative over all the field's runs")
