"""The section *Cooperation* of a study with non-cooperative UAVs: the survival of the
cooperative and of the non-cooperative UAVs per field, UAV count and planner, and its figure."""
import math

import numpy as np

from .formatting import ffield, figure_md, md_table, with_ci
from .planners import BASELINE
from matplotlib.lines import Line2D

from .plotting import planner_color, plt, save_figure
from .statistics import BOOT_RESAMPLES, share_stats

NONCOOP_COMMAND = "uavca study --preset compare --set noncooperative_fraction=0.5 --out results-noncoop"


def noncooperative_fraction_text(study):
    """The study's noncooperative_fraction as text (from its overrides or parameters), or None."""
    for src in (study.settings.get("overrides") or {}, study.settings.get("params") or {}):
        if "noncooperative_fraction" in src:
            v = src["noncooperative_fraction"]
            try:
                return f"{float(v):g}"
            except (TypeError, ValueError):
                return str(v)
    return None


def cooperation_note(study):
    """The configuration section's line on cooperation."""
    if study.n_noncoop:
        return (f"{study.n_noncoop} of the {int((study.uav_run >= 0).sum())} UAV rows are non-cooperative "
                "(they never avoid and share no intent): see the section *Cooperation*.")
    why = ("every row of uavs.csv has `cooperative` = 1" if study.has_coop_column else
           "uavs.csv has no `cooperative` column, as in studies from before non-cooperative UAVs")
    return (f"All UAVs of this study cooperated ({why}). To see how the planners fare among UAVs that "
            f"never avoid, run `{NONCOOP_COMMAND}`.")


def cooperation_stats(study):
    """(field, uavs, planner) -> (runs, cooperative, non-cooperative, difference): share_stats's
    (UAVs, share, lo, hi) per class and (runs, coop - noncoop, lo, hi)."""
    out = {}
    cc, cs = study.coop_counts["coop"]
    nc, ns = study.coop_counts["noncoop"]
    for field in study.fields:
        for n in study.counts:
            for p in study.planners:
                idx = study.runs(field, n, p)
                if len(idx) == 0:
                    continue
                (co, nonco), diff = share_stats([(cc[idx], cs[idx]), (nc[idx], ns[idx])],
                                                f"coop|{field}|{n}|{p}")
                out[(field, n, p)] = (len(idx), co, nonco, diff)
    return out


def fig_cooperation(study, figdir, cst):
    """Survival share against the UAV count, one panel per field: one colour per planner, solid
    the cooperative UAVs, dashed the non-cooperative ones, with 95 % intervals."""
    nf = len(study.fields)
    np_ = len(study.planners)
    logx = len(study.counts) > 1 and min(study.counts) > 0
    handles = [Line2D([], [], color="gray", marker="o", lw=1.6, label="cooperative UAVs"),
               Line2D([], [], color="gray", marker="s", mfc="none", ls="--", lw=1.3, label="non-cooperative UAVs")]
    handles += [Line2D([], [], color=planner_color(study, p), lw=2, label=p) for p in study.planners]
    ncol = min(8, len(handles))
    rows = int(math.ceil(len(handles) / ncol))
    fig, axes = plt.subplots(1, nf, figsize=(max(6.5, 6.0 * nf), 4.6 + 0.25 * rows), squeeze=False, sharey=True)
    for j, field in enumerate(study.fields):
        ax = axes[0][j]
        for k, p in enumerate(study.planners):
            c = planner_color(study, p)
            off = (k - (np_ - 1) / 2) * 0.025
            for cls, ls, marker, mfc in ((1, "-", "o", c), (2, "--", "s", "none")):
                pts = [(n, cst[(field, n, p)][cls]) for n in study.counts if (field, n, p) in cst]
                pts = [(n, t) for n, t in pts if t[0] and math.isfinite(t[1])]
                if not pts:
                    continue
                xs = np.array([n * 2 ** off if logx else n + off * 4 for n, _ in pts])
                ms, lo, hi = (np.array([t[i] for _, t in pts]) for i in (1, 2, 3))
                ax.errorbar(xs, ms, yerr=[ms - lo, hi - ms], color=c, marker=marker, ms=4, mfc=mfc,
                            lw=1.4 if cls == 1 else 1.1, ls=ls, capsize=2, elinewidth=0.7, alpha=0.95)
        if logx:
            ax.set_xscale("log", base=2)
        ax.set_xticks(study.counts)
        ax.set_xticklabels([str(n) for n in study.counts])
        ax.minorticks_off()
        ax.set_ylim(0, 1.05)
        ax.axhline(1.0, color="#999999", lw=0.6)
        ax.set_xlabel("number of UAVs")
        if j == 0:
            ax.set_ylabel("survival (share of the UAVs not crashed)")
        ax.set_title(f"{ffield(field)} m × {ffield(field)} m field", fontsize=10)
        ax.grid(True, alpha=0.3)
    fig.legend(handles=handles, loc="lower center", ncol=ncol, fontsize=8, frameon=False)
    fig.suptitle("Survival of cooperative (solid) and non-cooperative (dashed) UAVs\n"
                 "(share over the runs; bars: 95 % bootstrap interval, runs resampled)", fontsize=11)
    fig.tight_layout(rect=(0, 0.05 * rows + 0.02, 1, 1))
    save_figure(fig, figdir, "cooperation_survival")
    return "cooperation_survival"


def cooperation_section(study, figdir):
    """The section *Cooperation* of a study with non-cooperative UAVs and its figure."""
    cst = cooperation_stats(study)
    frac = noncooperative_fraction_text(study)
    L = ["## Cooperation", "",
         "A non-cooperative UAV flies its mission straight through its waypoints: it never avoids and "
         "shares no intent, so the other UAVs' planners see it only as traffic"
         + (f" (this study's `noncooperative_fraction` is {frac}" + (": every second UAV of each scenario)"
                                                                     if frac == "0.5" else ")") if frac else "")
         + ". Under the baseline `none` nobody avoids, cooperative or not, so its two columns differ "
         "only by chance: the gap that avoidance opens shows beside it. Survival is the share of the UAVs "
         "not crashed, over all the configuration's runs; intervals are 95 % percentile-bootstrap "
         f"intervals with the runs resampled ({BOOT_RESAMPLES} resamples, fixed seed), and the last column "
         "is the cooperative minus the non-cooperative share on the runs with UAVs of both (**bold** where "
         "its interval excludes 0).", ""]
    name = fig_cooperation(study, figdir, cst)
    cap = ("Survival of the cooperative (solid) and the non-cooperative (dashed) UAVs against the number of "
           "UAVs, one colour per planner, with 95 % bootstrap intervals, one panel per field")
    figs = [("Survival with and without cooperation", name, cap)]
    L += figure_md("Survival with and without cooperation", name, cap)
    below, above, total = [], [], 0
    for field in study.fields:
        rows = []
        for n in study.counts:
            for p in study.planners:
                if (field, n, p) not in cst:
                    continue
                k, co, nonco, diff = cst[(field, n, p)]
                dtxt = with_ci(diff[1], diff[2], diff[3], 3, sign=True) if diff[0] else "n/a"
                if diff[0] and (diff[2] > 0 or diff[3] < 0):
                    dtxt = f"**{diff[1]:+.3f}** [{diff[2]:+.3f}, {diff[3]:+.3f}]"
                if diff[0] and p != BASELINE:
                    total += 1
                    if diff[2] > 0:
                        below.append((field, n, p))
                    elif diff[3] < 0:
                        above.append((field, n, p))
                rows.append([n, f"`{p}`", k, co[0], with_ci(co[1], co[2], co[3], 3),
                             nonco[0], with_ci(nonco[1], nonco[2], nonco[3], 3), dtxt])
        L += [f"### {ffield(field)} m × {ffield(field)} m field", "",
              md_table(["UAVs", "planner", "runs", "cooperative UAVs", "survival of cooperative [95 % CI]",
                        "non-cooperative UAVs", "survival of non-cooperative [95 % CI]",
                        "cooperative − non-cooperative [95 % CI]"], rows), ""]
    if total:
        line = (f"Among the avoidance planners (not `none`), the non-cooperative UAVs survive significantly "
                f"less than the cooperative ones in {len(below)} of {total} configurations")
        line += (f" and significantly more in {len(above)}: " + "; ".join(
            f"`{p}` with {n} UAVs in {ffield(f)} m" for f, n, p in above) if above else "") + "."
        L += [line, ""]
    return L, figs
