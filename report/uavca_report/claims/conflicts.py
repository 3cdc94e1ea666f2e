"""Rules of the thesis's statements on conflicts (Fig. 4.1, 4.4, 4.7)."""
import re

import numpy as np

from ..formatting import ffield
from ..statistics import bootstrap_diff_ci, mean
from .base import Rule, Verdict, not_eval, rule


@rule
class OrderAtThreshold(Rule):
    """conf-500-16-order: aggressive > conservative, compared at the CDF's threshold."""

    id = "conf-500-16-order"

    def evaluate(self, ev, c):
        field, n = c["field_m"], c["uavs"]
        r = ev.check_all(c, [n])
        if r:
            return not_eval(r)
        thr = float(re.search(r"at (\d+(?:\.\d+)?)", c.get("relation", "at 200")).group(1))
        pa = ev.planner("aggressive")
        pc = ev.planner("conservative")
        cdf = lambda pl: float(np.mean(ev.s.values("conflicts", field, n, pl) <= thr))  # noqa: E731
        a, k = cdf(pa), cdf(pc)
        ma, mc = mean(ev.s.values("conflicts", field, n, pa)), mean(ev.s.values("conflicts", field, n, pc))
        ok = a < k
        base = ev.baseline_of(lambda pl: f"P(≤{thr:g}) {cdf(pl):.2f}, mean {mean(ev.s.values('conflicts', field, n, pl)):.1f}", field, n)
        v = Verdict("MATCHES" if ok else "DIFFERS",
                    f"P(≤{thr:g}): aggressive {a:.2f}, conservative {k:.2f}; means {ma:.1f} vs {mc:.1f}",
                    "", base, "matches if the aggressive CDF at the threshold is below the conservative one "
                    "(more runs above it)" + ev.paired_note("conflicts", field, n, pa, pc))
        v.gap = ("cdf", a - k)      # matches once negative
        return v


@rule
class FewerInTheLargerField(Rule):
    """conf-1000-better: fewer conflicts in the larger field, especially at the most UAVs."""

    id = "conf-1000-better"

    def evaluate(self, ev, c):
        big = c["field_m"]
        small = [f for f in ev.s.fields if f < big]
        if not small:
            return not_eval(f"the study has no field smaller than {ffield(big)} m to compare with")
        small = 500.0 if 500.0 in small else small[-1]
        r = ev.check_all(c, ev.s.counts, [big, small])
        if r:
            return not_eval(r)
        ok, parts, more = True, [], []
        top = max(ev.s.counts)
        for h in ev.heuristics(c):
            p = ev.planner(h)
            red = {}
            for n in ev.s.counts:
                vb = ev.s.values("conflicts", big, n, p)
                vs = ev.s.values("conflicts", small, n, p)
                mb, ms = mean(vb), mean(vs)
                red[n] = ms - mb
                if mb > ms:
                    lo, _ = bootstrap_diff_ci(vb, vs, f"fields|conflicts|{big}|{small}|{n}|{p}")
                    if lo > 0:          # significantly more in the larger field
                        ok = False
                    more.append(f"{h} {n} UAVs: {mb:.2f} vs {ms:.2f}" + (" (significant)" if lo > 0 else " (within noise)"))
            ok &= red[top] > 0 and max(red, key=lambda k: red[k]) == top
            parts.append(f"{h}: " + ", ".join(
                f"{n}: {mean(ev.s.values('conflicts', small, n, p)):.1f} → {mean(ev.s.values('conflicts', big, n, p)):.1f}"
                for n in ev.s.counts))
        base = ev.baseline_of(lambda pl: ", ".join(
            f"{n}: {mean(ev.s.values('conflicts', small, n, pl)):.1f} → {mean(ev.s.values('conflicts', big, n, pl)):.1f}"
            for n in ev.s.counts), big, top)
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       f"mean conflicts, {ffield(small)} m → {ffield(big)} m; matches if, for both heuristics, the "
                       f"larger field has no significantly more conflicts at any UAV count (95 % bootstrap interval "
                       f"of the difference), fewer at {top} UAVs, and the reduction is largest at {top} UAVs"
                       + (f"; more in the larger field: {'; '.join(more)}" if more else ""))
