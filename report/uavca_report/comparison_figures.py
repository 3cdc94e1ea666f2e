"""The figures of a comparison study: a metric per planner against the UAV count, the planning
time per decision, and each planner's paired difference from the reference."""
import math

import matplotlib
import numpy as np
from matplotlib.lines import Line2D

from .formatting import ffield
from .planners import BASELINE, REFERENCE
from .plotting import planner_color, plt, save_figure

PLAN_TAIL_Q = 0.99            # the tail over runs of each run's p99 planning time


def fig_compare_metric(cmp, figdir, metric, stem, ylabel, title):
    """One metric against the UAV count with the tables' 95 % intervals, one panel per field."""
    study = cmp.s
    nf = len(study.fields)
    fig, axes = plt.subplots(1, nf, figsize=(max(6.5, 6.0 * nf), 4.8), squeeze=False, sharey=True)
    np_ = len(study.planners)
    logx = len(study.counts) > 1 and min(study.counts) > 0
    for j, field in enumerate(study.fields):
        ax = axes[0][j]
        for k, p in enumerate(study.planners):
            pts = [(n, *cmp.ci(metric, field, n, p)) for n in study.counts]
            pts = [t for t in pts if math.isfinite(t[1])]
            if not pts:
                continue
            off = (k - (np_ - 1) / 2) * 0.03
            xs = np.array([n * 2 ** off if logx else n + off * 4 for n, *_ in pts])
            ms, lo, hi = (np.array([t[i] for t in pts]) for i in (1, 2, 3))
            ax.errorbar(xs, ms, yerr=[ms - lo, hi - ms], color=planner_color(study, p), marker="o", ms=4,
                        lw=1.4, capsize=3, elinewidth=0.9, ls="--" if p == BASELINE else "-", label=p)
        if logx:
            ax.set_xscale("log", base=2)
        ax.set_xticks(study.counts)
        ax.set_xticklabels([str(n) for n in study.counts])
        ax.minorticks_off()
        if metric == "conflicts":
            ax.set_yscale("symlog", linthresh=1.0)
            ax.set_ylim(bottom=0)
        ax.set_xlabel("number of UAVs")
        if j == 0:
            ax.set_ylabel(ylabel)
        ax.set_title(f"{ffield(field)} m × {ffield(field)} m field", fontsize=10)
        ax.grid(True, alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(8, np_), fontsize=8, frameon=False)
    fig.suptitle(f"{title}\n(mean over runs; bars: 95 % bootstrap interval of the mean)", fontsize=11)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    save_figure(fig, figdir, stem)
    return stem


def fig_plan_time(cmp, figdir):
    """Median and tail planning time per decision against the UAV count, log axes."""
    study = cmp.s
    planners = [p for p in study.planners if p != BASELINE]
    nf = len(study.fields)
    fig, axes = plt.subplots(1, nf, figsize=(max(6.5, 6.0 * nf), 4.8), squeeze=False, sharey=True)
    logx = len(study.counts) > 1 and min(study.counts) > 0
    drawn = []
    for j, field in enumerate(study.fields):
        ax = axes[0][j]
        for p in planners:
            pts = [(n, cmp.plan_time.get((field, n, p))) for n in study.counts]
            pts = [(n, t[2], t[3]) for n, t in pts if t and t[0]]
            if not pts:
                continue
            c = planner_color(study, p)
            xs = [n for n, _, _ in pts]
            ax.plot(xs, [t[1] for t in pts], color=c, marker="o", ms=4, lw=1.5)
            ax.plot(xs, [t[2] for t in pts], color=c, marker="^", ms=4, mfc="none", lw=1.0, ls="--")
            if p not in drawn:
                drawn.append(p)
        if logx:
            ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xticks(study.counts)
        ax.set_xticklabels([str(n) for n in study.counts])
        ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
        ax.set_xlabel("number of UAVs")
        if j == 0:
            ax.set_ylabel("wall time per planner call (ms, log scale)")
        ax.set_title(f"{ffield(field)} m × {ffield(field)} m field", fontsize=10)
        ax.grid(True, which="both", alpha=0.25)
    handles = [Line2D([], [], color=planner_color(study, p), lw=2, label=p) for p in drawn]
    handles += [Line2D([], [], color="gray", marker="o", lw=1.5, label="median over runs of the run's p50"),
                Line2D([], [], color="gray", marker="^", mfc="none", ls="--", lw=1.0,
                       label=f"{PLAN_TAIL_Q * 100:g}th percentile over runs of the run's p99")]
    fig.legend(handles=handles, loc="lower center", ncol=min(5, len(handles)), fontsize=8, frameon=False)
    fig.suptitle("Planning time per decision (wall clock; runs with at least one planner call)", fontsize=11)
    rows = int(math.ceil(len(handles) / min(5, len(handles)))) if handles else 1
    fig.tight_layout(rect=(0, 0.045 * rows + 0.02, 1, 1))
    save_figure(fig, figdir, "compare_plan_time")
    return "compare_plan_time"


def fig_compare_paired(cmp, figdir):
    """Paired differences from the reference planner (survival, deviation ratio) with 95 % intervals."""
    study = cmp.s
    others = [p for p in study.planners if p != REFERENCE]
    metrics = [("survival_rate", "survival rate − reference's"),
               ("deviation_ratio_mean", "deviation ratio − reference's")]
    nf = len(study.fields)
    fig, axes = plt.subplots(len(metrics), nf, figsize=(max(6.5, 6.2 * nf), 3.4 * len(metrics) + 1.0),
                             squeeze=False, sharex=True)
    width = 0.8 / max(1, len(others))
    for i, (metric, ylabel) in enumerate(metrics):
        for j, field in enumerate(study.fields):
            ax = axes[i][j]
            for k, p in enumerate(others):
                xs, ms, lo, hi = [], [], [], []
                for g, n in enumerate(study.counts):
                    npairs, m, a, b = cmp.diff(metric, field, n, p, REFERENCE)
                    if not npairs:
                        continue
                    xs.append(g + (k - (len(others) - 1) / 2) * width)
                    ms.append(m)
                    lo.append(m - a)
                    hi.append(b - m)
                if xs:
                    ax.errorbar(xs, ms, yerr=[lo, hi], fmt="o", ms=3.5, color=planner_color(study, p),
                                capsize=2, elinewidth=1.0, label=p)
            ax.axhline(0.0, color="black", lw=0.8)
            ax.set_xticks(range(len(study.counts)))
            ax.set_xticklabels([str(n) for n in study.counts])
            for g in range(len(study.counts) - 1):
                ax.axvline(g + 0.5, color="#dddddd", lw=0.6)
            if i == len(metrics) - 1:
                ax.set_xlabel("number of UAVs")
            if j == 0:
                ax.set_ylabel(ylabel, fontsize=8)
            ax.set_title(f"{ffield(field)} m × {ffield(field)} m field", fontsize=10)
            ax.grid(True, axis="y", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(7, max(1, len(others))), fontsize=8, frameon=False)
    fig.suptitle(f"Each planner minus `{REFERENCE}` on the same scenarios\n"
                 "(mean paired difference; bars: 95 % bootstrap interval)", fontsize=11)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    save_figure(fig, figdir, "compare_paired")
    return "compare_paired"
