"""Rules of the thesis's statements on survival (Fig. 4.11-4.13) and the reliable density."""
import re

from ..formatting import ffield, fnum
from ..statistics import mean
from .base import Rule, Verdict, not_eval, rule


@rule
class SurvivalAbove(Rule):
    """surv-1000: above 0.90 for both heuristics at every UAV count."""

    id = "surv-1000"

    def evaluate(self, ev, c):
        field = c["field_m"]
        thr = float(re.search(r"above ([\d.]+)", c["relation"]).group(1))
        r = ev.check_all(c, ev.s.counts)
        if r:
            return not_eval(r)
        ok, parts = True, []
        for h in ev.heuristics(c):
            vals = [mean(ev.s.values("survival_rate", field, n, ev.planner(h))) for n in ev.s.counts]
            ok &= all(v > thr for v in vals)
            parts.append(f"{h}: " + ", ".join(f"{n}: {v:.3f}" for n, v in zip(ev.s.counts, vals)))
        base = ev.baseline_of(lambda pl: ", ".join(
            f"{n}: {mean(ev.s.values('survival_rate', field, n, pl)):.3f}" for n in ev.s.counts), field, ev.s.counts[0])
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       f"mean survival rate per UAV count; matches if every one is above {thr:g}")


@rule
class AgainstMilp(Rule):
    """surv-500-16-vs-milp: slightly above MILP, the best of Holt's MILP, APF and DSAS."""

    id = "surv-500-16-vs-milp"

    def evaluate(self, ev, c):
        field, n = c["field_m"], c["uavs"]
        p = ev.planner(c.get("heuristic", "conservative"))
        found = {k: [q for q in ev.s.planners if k in q.lower()] for k in ("milp", "apf", "dsas")}
        r = ev.need(field, n, p)
        ours = fnum(mean(ev.s.values("survival_rate", field, n, p)), 3) if not r else "—"
        if not found["milp"]:
            v = not_eval("needs the MILP planner's survival rate (thesis Fig. 4.11, from [17]); this study ran no MILP planner")
            v.ours = f"conservative {ours}"
            v.baseline = ev.baseline_of(lambda pl: fnum(mean(ev.s.values("survival_rate", field, n, pl)), 3), field, n)
            return v
        if r:
            return not_eval(r)
        sv = {q: mean(ev.s.values("survival_rate", field, n, q)) for k in found for q in found[k]}
        milp = max(found["milp"], key=lambda q: sv[q])
        mine = mean(ev.s.values("survival_rate", field, n, p))
        others = [q for q in sv]
        best_is_milp = max(others, key=lambda q: sv[q]) == milp
        ok = mine > sv[milp] and best_is_milp
        return Verdict("MATCHES" if ok else "DIFFERS",
                       f"{p} {mine:.3f}; " + ", ".join(f"{q} {sv[q]:.3f}" for q in others), "", "",
                       "matches if the conservative planner survives more than MILP and MILP is the best of MILP, APF and DSAS")


@rule
class ReliableDensity(Rule):
    """density-limit: the thesis gives no criterion; the survival by density is listed."""

    id = "density-limit"

    def evaluate(self, ev, c):
        rows = []
        pc = ev.planner("conservative")
        if pc not in ev.s.planners:
            return not_eval(f"the study did not run `{pc}`")
        for f in ev.s.fields:
            for n in ev.s.counts:
                v = ev.s.values("survival_rate", f, n, pc)
                if len(v):
                    rows.append((n / (f / 1000.0) ** 2, v.mean(), n, f))
        rows.sort()
        desc = ", ".join(f"{d:g}/km² ({n} in {ffield(f)} m): {m:.3f}" for d, m, n, f in rows)
        v = not_eval("the thesis gives no criterion for “reliable”; the conservative planner's mean survival "
                     "rate by density is listed instead")
        v.ours = desc
        return v
