"""The section *Planner comparison* of a comparison study (`uavca study --preset compare`; thesis
4.6, Fig. 4.11-4.13): survival, conflicts, deviation and planning time per planner, the paired
differences from the reference planner, and a discussion written from them."""
import math

import numpy as np

from .comparison_figures import PLAN_TAIL_Q, fig_compare_metric, fig_compare_paired, fig_plan_time
from .formatting import astar_form, conflict_distance, ffield, figure_md, fnum, md_table, with_ci
from .holt import thesis46_lines
from .planners import BASELINE, REFERENCE
from .statistics import BOOT_RESAMPLES, bootstrap_mean_ci, nearest_rank
from .tables import METRIC_DEC

COMPARE_METRICS = [
    # column, label, decimals
    ("survival_rate", "survival rate", 3),
    ("conflicts", "conflicts per run", 1),
    ("deviation_ratio_mean", "deviation ratio", 3),
]


class Comparison:
    """Per-configuration statistics of every planner and paired differences between planners on
    the scenarios both ran (bootstrap of the mean difference, seeded from the configuration)."""

    def __init__(self, study, stats):
        self.s = study
        self.stats = stats          # the tables' (metric, field, uavs, planner) -> summary
        self._diffs = {}
        self.configs = [(f, n) for f in study.fields for n in study.counts
                        if any(len(study.runs(f, n, p)) for p in study.planners)]
        self.plan_time = self._plan_time()

    def mean(self, metric, field, n, p):
        st = self.stats.get((metric, float(field), int(n), p))
        return st["mean"] if st and st["n"] else math.nan

    def ci(self, metric, field, n, p):
        st = self.stats.get((metric, float(field), int(n), p))
        return (st["mean"], st["lo"], st["hi"]) if st and st["n"] else (math.nan,) * 3

    def ran(self, field, n, p):
        return p in self.s.planners and len(self.s.runs(field, n, p)) > 0

    def diff(self, metric, field, n, pa, pb):
        """(pairs, mean of pa - pb, lo, hi) over the scenarios both planners ran."""
        key = (metric, float(field), int(n), pa, pb)
        if key not in self._diffs:
            a, b = self.s.paired(metric, field, n, pa, pb)
            if len(a) == 0:
                self._diffs[key] = (0, math.nan, math.nan, math.nan)
            else:
                d = a - b
                lo, hi = bootstrap_mean_ci(d, f"cmp|{metric}|{field}|{n}|{pa}|{pb}")
                self._diffs[key] = (len(d), float(d.mean()), lo, hi)
        return self._diffs[key]

    def _plan_time(self):
        """(field, uavs, planner) -> (runs used, runs, median p50, tail p99, max) over the runs
        with at least one planner call (a run without one records 0 ms)."""
        out = {}
        calls = self.s.col["planner_calls"]
        for (f, n, p), idx in self.s.groups.items():
            if p == BASELINE:
                continue
            p50, p99, pmax = (self.s.col[c][idx]
                              for c in ("plan_time_ms_p50", "plan_time_ms_p99", "plan_time_ms_max"))
            ok = np.isfinite(p50) & np.isfinite(p99) & (p50 > 0) & (p99 > 0) & ~(calls[idx] <= 0)
            used = int(ok.sum())
            if used == 0:
                out[(f, n, p)] = (0, len(idx), math.nan, math.nan, math.nan)
                continue
            mx = pmax[ok][np.isfinite(pmax[ok])]
            out[(f, n, p)] = (used, len(idx), float(np.median(p50[ok])), nearest_rank(p99[ok], PLAN_TAIL_Q),
                              float(mx.max()) if len(mx) else math.nan)
        return out

    def best(self, field, n):
        """(leader, ties, cheapest) among the avoidance planners (not `none`): the highest mean
        survival (the first in the study's order on equal means), the planners whose paired
        interval against it includes 0, and among those the lowest mean deviation ratio."""
        cands = [p for p in self.s.planners if p != BASELINE and self.ran(field, n, p)
                 and math.isfinite(self.mean("survival_rate", field, n, p))]
        if not cands:
            return None, [], None
        leader = max(cands, key=lambda p: self.mean("survival_rate", field, n, p))
        ties = []
        for p in cands:
            if p == leader:
                continue
            k, _, lo, hi = self.diff("survival_rate", field, n, p, leader)
            if k and lo <= 0 <= hi:
                ties.append(p)
        top = [leader] + ties
        devs = [(self.mean("deviation_ratio_mean", field, n, p), i, p) for i, p in enumerate(top)]
        devs = [d for d in devs if math.isfinite(d[0])]
        cheapest = min(devs)[2] if devs else None
        return leader, ties, cheapest


def pivot(cmp, metric, dec, bold=None):
    """A table per field: one row per UAV count, one column per planner, mean [95 % CI]."""
    study = cmp.s
    L = []
    for field in study.fields:
        rows = []
        for n in study.counts:
            if (field, n) not in cmp.configs:
                continue
            top = set(bold(field, n)) if bold else set()
            cells = []
            for p in study.planners:
                m, lo, hi = cmp.ci(metric, field, n, p)
                cell = with_ci(m, lo, hi, dec)
                if p in top and math.isfinite(m):
                    cell = f"**{fnum(m, dec)}** [{fnum(lo, dec)}, {fnum(hi, dec)}]"
                cells.append(cell)
            rows.append([n] + cells)
        L += [f"{ffield(field)} m field:", "",
              md_table(["UAVs"] + [f"`{p}`" for p in study.planners], rows), ""]
    return L


def comparison_section(study, figdir, stats):
    """The section of a comparison study, its figures (title, name, caption), and its Comparison."""
    cmp = Comparison(study, stats)
    figs = []
    L = ["## Planner comparison", "",
         f"This study flies {len(study.planners)} planners ("
         + ", ".join(f"`{p}`" for p in study.planners) + ") on the same scenarios, as the thesis's "
         "section 4.6 compares its conservative A\\* with the MILP, APF and DSAS results of Holt [17] "
         "(Fig. 4.11-4.13). Intervals are 95 % percentile-bootstrap intervals of the mean "
         f"({BOOT_RESAMPLES} resamples, fixed seed). Two planners are **tied** in a configuration when the "
         "paired bootstrap interval of their difference on the scenarios both ran includes 0."]
    form = astar_form(study)
    if form:
        L += ["", f"The A\\* searches flew in the form: {form}."]
    L += [""]

    def best_set(field, n):
        leader, ties, _ = cmp.best(field, n)
        return ([leader] if leader else []) + ties

    L += ["### Survival rate", "",
          "The figure [survival_rate](figures/survival_rate.png) (in *Figures* above) draws these as "
          "grouped bars. Bold: the highest mean survival rate of the configuration and the planners "
          "tied with it.", ""]
    L += pivot(cmp, "survival_rate", 3, best_set)

    L += ["### Conflicts and deviation ratio", "",
          f"Conflicts per run (pairs closer than {conflict_distance(study)} m, summed over the steps) and the "
          "deviation ratio of a run (flown / straight length, the mean over its UAVs that completed; runs in "
          "which none completed have no value).", ""]
    for metric, stem, ylabel, title in (
            ("conflicts", "compare_conflicts", "conflicts per run (symmetric log scale)", "Conflicts per planner"),
            ("deviation_ratio_mean", "compare_deviation_ratio", "deviation ratio (flown / straight)",
             "Deviation ratio per planner")):
        name = fig_compare_metric(cmp, figdir, metric, stem, ylabel, title)
        cap = f"{title} against the number of UAVs: mean per run with 95 % bootstrap intervals, one panel per field"
        figs.append((title, name, cap))
        L += figure_md(title, name, cap)
        L += pivot(cmp, metric, METRIC_DEC[metric])

    L += planning_time_lines(cmp, figdir, figs)
    L += paired_lines(cmp, figdir, figs)
    L += comparison_discussion(cmp)
    return L, figs, cmp


def planning_time_lines(cmp, figdir, figs):
    study = cmp.s
    name = fig_plan_time(cmp, figdir)
    cap = ("Planning time per decision against the number of UAVs, log axes: median over runs of each run's "
           f"median (solid) and {PLAN_TAIL_Q * 100:g}th percentile over runs of each run's 99th percentile (dashed)")
    figs.append(("Planning time per decision", name, cap))
    L = ["### Planning time per decision", "",
         "A decision is one planner call: one UAV's re-plan (path planners) or velocity command (velocity "
         "policies), timed on the wall clock. Each run records the median (`plan_time_ms_p50`) and the 99th "
         "percentile (`plan_time_ms_p99`) of its calls. Per configuration this section gives the **median over "
         "runs of the runs' p50** (a typical decision in a typical run) and the **nearest-rank "
         f"{PLAN_TAIL_Q * 100:g}th percentile over runs of the runs' p99** (the slow tail: with 100 runs it is the "
         "second-slowest run's p99, so a single run disturbed by the machine does not set it alone), and the "
         "largest single call. Runs without a planner call (they record 0 ms) are left out, and so is `none`, "
         "which plans nothing. These are the only numbers of the report that change between two identical "
         "studies.", ""]
    L += figure_md("Planning time per decision", name, cap)
    planners = [p for p in study.planners if p != BASELINE]
    for field in study.fields:
        rows = []
        for n in study.counts:
            cells = []
            for p in planners:
                t = cmp.plan_time.get((field, n, p))
                if not t:
                    cells.append("—")
                elif not t[0]:
                    cells.append(f"no timed call in {t[1]} runs")
                else:
                    cell = f"{t[2]:.3g} / {t[3]:.3g} / {t[4]:.3g}"
                    if t[0] < t[1]:
                        cell += f" ({t[0]} of {t[1]} runs)"
                    cells.append(cell)
            if any(c != "—" for c in cells):
                rows.append([n] + cells)
        L += [f"{ffield(field)} m field, ms (median p50 / {PLAN_TAIL_Q * 100:g}th-percentile p99 / largest call):", "",
              md_table(["UAVs"] + [f"`{p}`" for p in planners], rows), ""]
    return L


def paired_lines(cmp, figdir, figs):
    study = cmp.s
    L = [f"### Each planner against `{REFERENCE}`", ""]
    if REFERENCE not in study.planners:
        return L + [f"The study has no `{REFERENCE}` runs: nothing to pair with.", ""]
    name = fig_compare_paired(cmp, figdir)
    cap = (f"Mean paired difference of each planner from `{REFERENCE}` on the same scenarios, survival rate "
           "and deviation ratio, with 95 % bootstrap intervals")
    figs.append((f"Paired against {REFERENCE}", name, cap))
    L += [f"Paired by scenario: the mean of (planner − `{REFERENCE}`) over the scenarios both ran, with its 95 % "
          "bootstrap interval. The verdict reads the survival difference: **better** or **worse** when the "
          "interval excludes 0, otherwise tied. A positive conflict or deviation difference means more "
          "conflicts or a longer path than the reference.", ""]
    L += figure_md(f"Paired against {REFERENCE}", name, cap)
    rows = []
    for field, n in cmp.configs:
        for p in study.planners:
            if p == REFERENCE:
                continue
            k, m, lo, hi = cmp.diff("survival_rate", field, n, p, REFERENCE)
            if not k:
                continue
            verdict = "**better**" if lo > 0 else ("**worse**" if hi < 0 else "tied")
            cells = []
            for metric, _, dec in COMPARE_METRICS:
                kk, mm, a, b = cmp.diff(metric, field, n, p, REFERENCE)
                cells.append(with_ci(mm, a, b, dec, sign=True) + (f" ({kk})" if kk != k else ""))
            rows.append([ffield(field), n, f"`{p}`", k] + cells + [verdict])
    L += [md_table(["field (m)", "UAVs", "planner", "scenarios", "survival difference [95 % CI]",
                    "conflicts difference [95 % CI]", "deviation difference [95 % CI]", "survival"], rows),
          "", "A number in parentheses after a difference is the number of scenarios it rests on when it is "
          "fewer (the deviation ratio needs a UAV that completed in both runs).", ""]
    return L


def comparison_discussion(cmp):
    study = cmp.s
    L = ["### Discussion of the comparison", "",
         "Written from the numbers above. The best planner of a configuration is the avoidance planner "
         "with the highest mean survival rate; the planners tied with it (paired interval includes 0) are "
         "named with it, and among all of these the one with the lowest mean deviation ratio flies the "
         "shortest detours. The last column compares straight flight (`none`) with the best planner the "
         "same way: where it ties, avoidance buys no measurable survival there.", ""]
    rows, alone, top_count, cheap_count, base_ties = [], {}, {}, {}, []
    for field, n in cmp.configs:
        leader, ties, cheapest = cmp.best(field, n)
        if leader is None:
            continue
        sv = lambda p: fnum(cmp.mean("survival_rate", field, n, p), 3)  # noqa: E731
        for p in [leader] + ties:
            top_count[p] = top_count.get(p, 0) + 1
        if not ties:
            alone[leader] = alone.get(leader, 0) + 1
        if cheapest:
            cheap_count[cheapest] = cheap_count.get(cheapest, 0) + 1
        others = sum(1 for p in study.planners if p not in (BASELINE, leader) and cmp.ran(field, n, p))
        if not ties:
            tied = "none (alone)"
        elif len(ties) == others and others > 1:
            tied = f"all {others} others"
        else:
            tied = ", ".join(f"`{p}` {sv(p)}" for p in ties)
        cheap = (f"`{cheapest}` {fnum(cmp.mean('deviation_ratio_mean', field, n, cheapest), 3)}"
                 if cheapest else "n/a")
        base = "—"
        if cmp.ran(field, n, BASELINE):
            k, m, lo, hi = cmp.diff("survival_rate", field, n, BASELINE, leader)
            if k:
                rel = "tied" if lo <= 0 <= hi else ("below" if hi < 0 else "above")
                base = f"{sv(BASELINE)} ({rel})"
                if rel != "below":
                    base_ties.append((field, n))
        rows.append([ffield(field), n, f"`{leader}` {sv(leader)}", tied, cheap, base])
    L += [md_table(["field (m)", "UAVs", "highest survival", "tied with it", "lowest deviation among these",
                    "`none` against it"], rows), ""]
    if rows:
        order = sorted(top_count, key=lambda p: (-top_count[p], study.planners.index(p)))
        L.append(f"- Best or tied for best survival, of the {len(rows)} configurations: " + "; ".join(
            f"`{p}` {top_count[p]}" + (f" ({alone[p]} alone)" if alone.get(p) else "") for p in order) + ".")
        never = [p for p in study.planners if p != BASELINE and p not in top_count]
        if never:
            L.append("- Never best or tied: " + ", ".join(f"`{p}`" for p in never) + ".")
        order = sorted(cheap_count, key=lambda p: (-cheap_count[p], study.planners.index(p)))
        if order:
            L.append("- Lowest deviation among the best-surviving: " + "; ".join(
                f"`{p}` in {cheap_count[p]}" for p in order) + ".")
        if base_ties:
            L.append("- Straight flight is not significantly below the best planner in "
                     + ", ".join(f"{n} UAVs/{ffield(f)} m" for f, n in base_ties) + ".")
        top_n = max(n for _, n in cmp.configs)
        for field in study.fields:
            times = [(cmp.plan_time[(field, top_n, p)][3], p) for p in study.planners
                     if (field, top_n, p) in cmp.plan_time and cmp.plan_time[(field, top_n, p)][0]]
            if len(times) >= 2:
                lo, hi = min(times), max(times)
                L.append(f"- Planning time with {top_n} UAVs in the {ffield(field)} m field ({PLAN_TAIL_Q * 100:g}th "
                         f"percentile over runs of p99): fastest `{lo[1]}` {lo[0]:.3g} ms, slowest `{hi[1]}` "
                         f"{hi[0]:.3g} ms.")
        L.append("")
    L += thesis46_lines(cmp)
    return L
