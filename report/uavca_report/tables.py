"""The sections *Tables* (per field, metric, UAV count and planner) and *Planners against the
baseline* (each planner's paired difference from `none`)."""
import math

import numpy as np

from .formatting import conflict_distance, ffield, fnum, md_table, param_text
from .planners import BASELINE
from .statistics import BOOT_RESAMPLES, BOOT_SEED, CI_LEVEL, bootstrap_mean_ci, mean

# the per-run metrics of the tables: column, label, unit, decimals
TABLE_METRICS = [
    ("conflicts", "Conflicts per run", "pairs closer than {D} m, summed over the {S} s steps", 1),
    ("crashed_uavs", "Crashed UAVs per run", "UAVs", 2),
    ("survival_rate", "Survival rate", "fraction of the UAVs", 3),
    ("deviation_ratio_mean", "Deviation ratio (mean over the UAVs that completed)", "flown / straight", 3),
    ("deviation_ratio_pooled", "Deviation ratio (pooled: total flown / total straight length of the UAVs "
     "that completed)", "flown / straight", 3),
    ("plan_time_ms_p99", "Planning time, 99th percentile of a run's planner calls", "ms", 3),
]
METRIC_DEC = {m[0]: m[3] for m in TABLE_METRICS}


def tables_section(study):
    L = ["## Tables", "",
         f"Per field, UAV count and planner: the number of runs with a value, mean, median, the "
         f"{CI_LEVEL:.0%} percentile-bootstrap interval of the mean ({BOOT_RESAMPLES} resamples, "
         f"fixed seed {BOOT_SEED}), min and max. Deviation ratios count only runs in which some UAV "
         "completed its mission. Planning times are wall-clock measurements and are the only "
         "numbers here that change from one identical study to the next.", ""]
    stats = {}
    for field in study.fields:
        L += [f"### {ffield(field)} m × {ffield(field)} m field", ""]
        for metric, label, unit, dec in TABLE_METRICS:
            rows = []
            for n in study.counts:
                for p in study.planners:
                    nall = len(study.runs(field, n, p))
                    if nall == 0:
                        continue
                    v = study.values(metric, field, n, p)
                    lo, hi = bootstrap_mean_ci(v, f"{metric}|{field}|{n}|{p}")
                    st = dict(n=len(v), mean=mean(v), median=float(np.median(v)) if len(v) else math.nan,
                              lo=lo, hi=hi, min=float(v.min()) if len(v) else math.nan,
                              max=float(v.max()) if len(v) else math.nan)
                    stats[(metric, field, n, p)] = st
                    rows.append((n, f"`{p}`", f"{st['n']}" + (f" of {nall}" if st['n'] < nall else ""),
                                 fnum(st["mean"], dec), fnum(st["median"], dec),
                                 f"[{fnum(lo, dec)}, {fnum(hi, dec)}]", fnum(st["min"], dec), fnum(st["max"], dec)))
            L += [f"#### {label} ({unit.format(D=conflict_distance(study), S=param_text(study, 'step_s', '1'))})", "",
                  md_table(["UAVs", "planner", "runs", "mean", "median", "95 % CI of the mean", "min", "max"], rows), ""]
    return L, stats


def baseline_section(study):
    """Each planner against `none` on the same scenarios (paired differences)."""
    L = ["## Planners against the baseline", ""]
    if BASELINE not in study.planners:
        return L + ["No `none` runs: nothing to compare with.", ""], [], []
    L += ["Paired by scenario: the mean of (planner − `none`) over the scenarios both ran, with "
          f"its {CI_LEVEL:.0%} bootstrap interval. A planner is marked **worse** when the interval "
          "of its survival-rate difference lies wholly below 0, **better** when wholly above.", ""]
    rows, worse, better = [], [], []
    for field in study.fields:
        for n in study.counts:
            for p in study.planners:
                if p == BASELINE:
                    continue
                a, b = study.paired("survival_rate", field, n, p, BASELINE)
                if len(a) == 0:
                    continue
                d = a - b
                lo, hi = bootstrap_mean_ci(d, f"base|surv|{field}|{n}|{p}")
                ca, cb = study.paired("conflicts", field, n, p, BASELINE)
                cd = ca - cb
                clo, chi = bootstrap_mean_ci(cd, f"base|conf|{field}|{n}|{p}")
                verdict = "**worse**" if hi < 0 else ("**better**" if lo > 0 else "no clear difference")
                if hi < 0:
                    worse.append((field, n, p, float(a.mean()), float(b.mean())))
                elif lo > 0:
                    better.append((field, n, p, float(a.mean()), float(b.mean())))
                rel = f" ({cd.mean() / cb.mean():+.0%})" if len(cb) and cb.mean() > 0 else ""
                rows.append((ffield(field), n, f"`{p}`", len(d), fnum(float(a.mean()), 3), fnum(float(b.mean()), 3),
                             f"{d.mean():+.3f} [{lo:+.3f}, {hi:+.3f}]", verdict,
                             f"{cd.mean():+.1f}{rel} [{clo:+.1f}, {chi:+.1f}]" if len(cd) else "n/a"))
    L += [md_table(["field (m)", "UAVs", "planner", "scenarios", "survival", "survival of `none`",
                    "difference [95 % CI]", "survival vs `none`", "conflicts difference [95 % CI]"], rows), ""]
    return L, worse, better
