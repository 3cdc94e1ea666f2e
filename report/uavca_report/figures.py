"""The figures of thesis chapter 4 from a study's runs: the CDFs per field (Fig. 4.1-4.6), the
metrics against the number of UAVs (Fig. 4.7-4.9) and the survival rate (Fig. 4.13)."""
import math

import numpy as np

from .formatting import ffield
from .planners import BASELINE, THESIS_PLANNERS
from matplotlib.ticker import MaxNLocator

from .plotting import count_colors, planner_color, plt, save_figure
from .statistics import bootstrap_mean_ci

CDF_SPECS = [
    # metric, file stem, x label, title, thesis figures (for 500 m, 1000 m)
    ("conflicts", "cdf_conflicts", "conflicts per run (pairs closer than {D} m, summed over {S} s steps)",
     "CDF of conflicts", ("4.1", "4.4")),
    ("deviation_ratio_mean", "cdf_deviation_ratio", "deviation ratio per run (flown / straight length)",
     "CDF of the deviation ratio", ("4.2", "4.5")),
    ("crashed_uavs", "cdf_crashed_uavs", "crashed UAVs per run",
     "CDF of crashed UAVs", ("4.3", "4.6")),
]


def thesis_fig(study, field, pair):
    if field == 500:
        return pair[0]
    if field == 1000:
        return pair[1]
    return None


def fig_cdf(study, figdir, metric, stem, xlabel, title, field):
    planners = study.planners
    ncol = min(len(planners), 3)
    nrow = int(math.ceil(len(planners) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.6 * ncol, 3.7 * nrow + 0.5),
                             sharex=True, sharey=True, squeeze=False)
    colors = count_colors(study.counts)
    allv = study.col[metric][study.field == field]
    allv = allv[np.isfinite(allv)]
    if len(allv):
        lo, hi = float(allv.min()), float(allv.max())
    else:
        lo, hi = 0.0, 1.0
    if metric == "deviation_ratio_mean":
        lo = min(lo, 1.0)
    span = hi - lo if hi > lo else 1.0
    xmin, xmax = lo - 0.03 * span, hi + 0.03 * span
    for k, p in enumerate(planners):
        ax = axes[k // ncol][k % ncol]
        for n in study.counts:
            v = np.sort(study.values(metric, field, n, p))
            nall = len(study.runs(field, n, p))
            if nall == 0:
                continue
            if len(v) == 0:
                ax.plot([], [], color=colors[n], label=f"{n} UAVs (no value in {nall} runs)")
                continue
            y = np.arange(1, len(v) + 1) / len(v)
            xs = np.concatenate([[xmin], v, [xmax]])
            ys = np.concatenate([[0.0], y, [1.0]])
            lab = f"{n} UAVs"
            if len(v) < nall:
                lab += f" ({len(v)} of {nall} runs)"
            ax.plot(xs, ys, drawstyle="steps-post", color=colors[n], lw=1.8, label=lab)
        ax.set_title(p + ("  (baseline: straight flight)" if p == BASELINE else ""), fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlim(xmin, xmax)
        if metric in ("conflicts", "crashed_uavs"):
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        if k % ncol == 0:
            ax.set_ylabel("P(value ≤ x)")
        if k // ncol == nrow - 1 or k + ncol >= len(planners):
            ax.set_xlabel(xlabel, fontsize=9)
            ax.tick_params(labelbottom=True)
        ax.legend(fontsize=8, loc="lower right")
    for k in range(len(planners), nrow * ncol):
        axes[k // ncol][k % ncol].set_visible(False)
    fig.suptitle(f"{title} per run, {ffield(field)} m × {ffield(field)} m field", fontsize=12)
    fig.tight_layout()
    name = f"{stem}_{ffield(field)}m"
    save_figure(fig, figdir, name)
    return name


VS_SPECS = [
    ("conflicts", "vs_uavs_conflicts", "conflicts per run", "Conflicts by number of UAVs", "4.7"),
    ("crashed_uavs", "vs_uavs_crashed_uavs", "crashed UAVs per run", "Crashed UAVs by number of UAVs", "4.8"),
    ("deviation_ratio_mean", "vs_uavs_deviation_ratio", "deviation ratio per run (flown / straight)",
     "Deviation ratio by number of UAVs", "4.9"),
]


def fig_vs_uavs(study, figdir, metric, stem, ylabel, title):
    nf = len(study.fields)
    fig, axes = plt.subplots(1, nf, figsize=(max(6.5, 5.4 * nf), 4.3), squeeze=False, sharey=True)
    np_ = len(study.planners)
    logx = len(study.counts) > 1 and min(study.counts) > 0
    for j, field in enumerate(study.fields):
        ax = axes[0][j]
        for k, p in enumerate(study.planners):
            xs, ms, los, his = [], [], [], []
            for n in study.counts:
                v = study.values(metric, field, n, p)
                if len(v) == 0:
                    continue
                off = (k - (np_ - 1) / 2) * 0.045
                xs.append(n * 2 ** off if logx else n + off * 4)
                ms.append(v.mean())
                los.append(v.min())
                his.append(v.max())
            if not xs:
                continue
            xs, ms, los, his = map(np.array, (xs, ms, los, his))
            c = planner_color(study, p)
            ax.errorbar(xs, ms, yerr=[ms - los, his - ms], color=c, marker="o", ms=5, lw=1.6,
                        capsize=4, elinewidth=1.0, alpha=0.95,
                        ls="--" if p == BASELINE else "-", label=p)
        if logx:
            ax.set_xscale("log", base=2)
        ax.set_xticks(study.counts)
        ax.set_xticklabels([str(n) for n in study.counts])
        ax.minorticks_off()
        if metric in ("conflicts", "crashed_uavs"):
            ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlabel("number of UAVs")
        if j == 0:
            ax.set_ylabel(ylabel)
        ax.set_title(f"{ffield(field)} m × {ffield(field)} m field", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    fig.suptitle(f"{title}\n(mean over runs; bars from the least to the largest run)", fontsize=11)
    fig.tight_layout()
    save_figure(fig, figdir, stem)
    return stem


def fig_survival(study, figdir):
    """Grouped bars: UAV counts on the x axis, one bar per planner. With more planners than the
    thesis's three (a comparison study) the fields are stacked so that each panel is wide enough
    for its bars and the legend goes in one row."""
    nf = len(study.fields)
    np_ = len(study.planners)
    many = np_ > len(THESIS_PLANNERS)
    if many:
        width_in = max(9.0, 0.28 * len(study.counts) * np_ + 2.5)
        fig, axes = plt.subplots(nf, 1, figsize=(width_in, 3.7 * nf + 0.9), squeeze=False, sharey=True)
        axes = [list(row) for row in zip(*axes)]     # axes[0][j] is field j either way
    else:
        width_in = max(6.5 if nf == 1 else 5.0, 0.45 * len(study.counts) * np_ + 1.5)
        fig, axes = plt.subplots(1, nf, figsize=(width_in * nf, 4.4), squeeze=False, sharey=True)
    width = 0.8 / np_
    for j, field in enumerate(study.fields):
        ax = axes[0][j]
        for k, p in enumerate(study.planners):
            xs, ms, lo, hi = [], [], [], []
            for g, n in enumerate(study.counts):
                v = study.values("survival_rate", field, n, p)
                if len(v) == 0:
                    continue
                m = v.mean()
                a, b = bootstrap_mean_ci(v, f"survival|{field}|{n}|{p}")
                xs.append(g + (k - (np_ - 1) / 2) * width)
                ms.append(m)
                lo.append(m - a)
                hi.append(b - m)
            if not xs:
                continue
            c = planner_color(study, p)
            ax.bar(xs, ms, width=width * 0.92, color=c, alpha=0.85, label=p,
                   hatch="//" if p == BASELINE else None, edgecolor="white" if p != BASELINE else "#222222",
                   lw=0.5)
            ax.errorbar(xs, ms, yerr=[lo, hi], fmt="none", ecolor="black", elinewidth=0.8, capsize=2)
            for x, m in zip(xs, ms):
                ax.text(x, 0.02, f"{m:.3f}", rotation=90, ha="center", va="bottom",
                        fontsize=6 if many else 7, color="white" if m > 0.25 else "black")
        ax.set_xticks(range(len(study.counts)))
        ax.set_xticklabels([str(n) for n in study.counts])
        ax.set_xlabel("number of UAVs")
        if j == 0 or many:
            ax.set_ylabel("mean survival rate (surviving / launched UAVs)")
        ax.set_ylim(0, 1.05)
        ax.axhline(1.0, color="#999999", lw=0.6)
        ax.set_title(f"{ffield(field)} m × {ffield(field)} m field", fontsize=10)
        ax.grid(True, axis="y", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    if many:
        fig.legend(handles, labels, loc="lower center", ncol=min(8, np_), fontsize=8, frameon=False)
        fig.suptitle("Survival rate per planner\n(mean over runs; black bars: 95 % bootstrap interval of the mean)",
                     fontsize=11)
        fig.tight_layout(rect=(0, 0.4 / (3.7 * nf + 0.9), 1, 1))
    else:
        fig.legend(handles, labels, loc="lower center", ncol=min(6, np_), fontsize=8, frameon=False)
        fig.suptitle("Survival rate per planner\n(mean over runs; black bars: 95 % bootstrap interval of the mean)",
                     fontsize=11)
        fig.tight_layout(rect=(0, 0.07, 1, 1))
    save_figure(fig, figdir, "survival_rate")
    return "survival_rate"
