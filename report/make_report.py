#!/usr/bin/python3
"""Figures and report of a uavca study (issue 3, items 7 and 8; thesis chapter 4).

    /usr/bin/python3 report/make_report.py DIR [--claims FILE] [--quiet]

DIR holds what `uavca study` writes: runs.csv, uavs.csv, study.json and optionally traces/*.json.
The script writes DIR/figures/*.png and *.svg, DIR/report.md and DIR/index.html (each file
written to a temporary name first, then renamed into place). A comparison study (preset
"compare", or any planner beyond none and the two thesis heuristics) also gets the section
"Planner comparison": survival, conflicts, deviation and planning time per planner, paired
differences from astar-conservative, the best planner per configuration, and the thesis's
section 4.6 statements about MILP, APF and DSAS. A study with non-cooperative UAVs (uavs.csv's
column `cooperative` is 0 for some; a uavs.csv without the column is an older study in which every
UAV cooperated) also gets the section "Cooperation": the survival of the cooperative and of the
non-cooperative UAVs per field, UAV count and planner, and its figure. When DIR/ablation/*/
holds variant studies (scripts/ablation.sh: the study again with one model choice changed, each
with its variant.json), the report gets "Ablations of the differences": every statement the
study differs from, evaluated on each variant, and whether the variant makes it match. Exit status: 0 on
success, 2 when DIR, the CSVs or study.json are missing or malformed (the message on stderr says
which and where), 1 for anything else.

--claims names the thesis's reference figures (thesis-figures.json). Without it the script
looks for $UAVCA_THESIS_FIGURES, then ../shared/reference/thesis-figures.json next to the
repository, the current directory and DIR; if none exists the report says so and skips the
comparison.

Only the standard library, numpy and matplotlib (Agg backend) are used. Everything in the
report is deterministic for a given input (bootstrap resamples use a fixed seed), except that
the input's planning times are wall-clock measurements.
"""
import argparse
import csv
import glob
import json
import math
import os
import re
import sys
import tempfile
import time
import zlib

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

# --------------------------------------------------------------------------------------------
# constants: tolerances and statistics (documented in the report)

BOOT_RESAMPLES = 2000
BOOT_SEED = 20240501          # fixed: the report is the same on every run
CI_LEVEL = 0.95
PROB_TOL = 0.05               # probabilities: within 0.05 absolute
REL_TOL = 0.15                # ratios and continuous values: within 15 % relative
COUNT_TOL = 1                 # counts of UAVs: within 1 UAV
BASELINE = "none"
THESIS_PLANNERS = (BASELINE, "astar-conservative", "astar-aggressive")   # the thesis's own study
HEURISTIC_PLANNER = {"conservative": "astar-conservative", "aggressive": "astar-aggressive"}

RUN_COLUMNS = [
    # name, kind, may be empty
    ("run_id", "str", False), ("field_m", "float", False), ("uavs", "int", False),
    ("scenario", "int", False), ("scenario_seed", "str", True), ("planner", "str", False),
    ("crash_rule", "str", True), ("crashes", "float", True), ("crashed_uavs", "float", True),
    ("conflicts", "float", True), ("survival_rate", "float", True),
    ("deviation_ratio_mean", "float", True), ("deviation_ratio_max", "float", True),
    ("min_separation_m", "float", True), ("missions_completed", "float", True),
    ("time_to_complete_s_mean", "float", True), ("duration_s", "float", True),
    ("planner_calls", "float", True), ("plan_time_ms_p50", "float", True),
    ("plan_time_ms_p99", "float", True), ("plan_time_ms_max", "float", True),
    ("nodes_expanded", "float", True), ("fallbacks", "float", True),
    ("boundary_clamps", "float", True),
]
UAV_COLUMNS = [
    ("run_id", "str", False), ("uav_index", "int", False), ("uav_id", "str", True),
    ("crashed", "bool", False), ("crash_time_s", "float", True),
    ("waypoints_reached", "float", True), ("waypoints_total", "float", True),
    ("completed", "bool", False), ("completion_time_s", "float", True),
    ("distance_flown_m", "float", True), ("straight_length_m", "float", True),
    ("deviation_ratio", "float", True), ("planner_calls", "float", True),
    ("fallbacks", "float", True),
]
# columns of uavs.csv that older studies lack: (name, kind, may be empty, value when absent)
UAV_OPTIONAL_COLUMNS = [
    ("cooperative", "bool", False, 1.0),   # 0: flies its mission, never avoids, shares no intent
]

# the per-run metrics of the tables: column, label, unit, decimals
TABLE_METRICS = [
    ("conflicts", "Conflicts per run", "pairs closer than {D} m, summed over the {S} s steps", 1),
    ("crashed_uavs", "Crashed UAVs per run", "UAVs", 2),
    ("survival_rate", "Survival rate", "fraction of the UAVs", 3),
    ("deviation_ratio_mean", "Deviation ratio (mean over the UAVs that completed)", "flown / straight", 3),
    ("plan_time_ms_p99", "Planning time, 99th percentile of a run's planner calls", "ms", 3),
]
METRIC_LABEL = {m[0]: m[1] for m in TABLE_METRICS}
METRIC_DEC = {m[0]: m[3] for m in TABLE_METRICS}

# every planner's colour comes from the registry, through study.json's planner_info; a planner
# it does not name (an older study folder) takes one of EXTRA_COLORS by its place among those
EXTRA_COLORS = ["#7b4173", "#637939", "#3182bd", "#e6550d", "#31a354", "#756bb1", "#636363"]


class InputError(Exception):
    """Missing or malformed input: exit status 2."""


def log(msg):
    if not QUIET:
        print(msg, file=sys.stderr)


QUIET = False

# --------------------------------------------------------------------------------------------
# reading the inputs


def parse_value(text, kind, nullable, where):
    text = text.strip()
    if text == "":
        if not nullable:
            raise InputError(f"{where}: empty, but this column must have a value")
        return None
    if kind == "str":
        return text
    if kind == "bool":
        low = text.lower()
        if low in ("1", "true"):
            return 1.0
        if low in ("0", "false"):
            return 0.0
        raise InputError(f"{where}: {text!r} is not 0 or 1")
    try:
        v = float(text)
    except ValueError:
        raise InputError(f"{where}: {text!r} is not a number") from None
    if kind == "int":
        if not math.isfinite(v) or v != int(v):
            raise InputError(f"{where}: {text!r} is not an integer")
        return int(v)
    if math.isnan(v):
        return None
    return v


def read_table(path, columns, optional=()):
    """Read a CSV into {column: list}; every listed column must be in the header. An `optional`
    column (name, kind, nullable, default) that the header lacks is filled with its default, and
    its name is left out of the returned set of columns present."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    name = os.path.basename(path)
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            try:
                header = next(reader)
            except StopIteration:
                raise InputError(f"{path}: empty file (no header row)") from None
            header = [h.strip() for h in header]
            pos = {h: i for i, h in enumerate(header)}
            missing = [c for c, _, _ in columns if c not in pos]
            if missing:
                raise InputError(f"{path}: header lacks column(s) {', '.join(missing)}")
            present = [o[:3] for o in optional if o[0] in pos]
            out = {c: [] for c, _, _ in list(columns) + present}
            spec = [(c, k, n, pos[c]) for c, k, n in list(columns) + present]
            width = len(header)
            for lineno, row in enumerate(reader, start=2):
                if not row or (len(row) == 1 and row[0].strip() == ""):
                    continue
                if len(row) != width:
                    raise InputError(f"{name} line {lineno}: {len(row)} fields, the header has {width}")
                for c, k, n, i in spec:
                    out[c].append(parse_value(row[i], k, n, f"{name} line {lineno}, column {c}"))
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: not UTF-8 text ({e})") from None
    except csv.Error as e:
        raise InputError(f"{path}: not valid CSV ({e})") from None
    rows = len(out[columns[0][0]])
    for c, _, _, default in optional:
        if c not in out:
            out[c] = [default] * rows
    return out, {c for c, _, _ in present}


def to_float_array(values):
    return np.array([np.nan if v is None else float(v) for v in values], dtype=float)


class Study:
    """The runs, the UAV rows and the study's settings, with groupings for the figures."""

    def __init__(self, d):
        self.dir = d
        self.warnings = []
        runs, _ = read_table(os.path.join(d, "runs.csv"), RUN_COLUMNS)
        if not runs["run_id"]:
            raise InputError(os.path.join(d, "runs.csv") + ": no runs (only a header)")
        uavs, uav_present = read_table(os.path.join(d, "uavs.csv"), UAV_COLUMNS, UAV_OPTIONAL_COLUMNS)
        # uavs.csv of a study from before non-cooperative UAVs has no `cooperative`: all cooperated
        self.has_coop_column = "cooperative" in uav_present
        self.n_runs = len(runs["run_id"])
        self.n_uav_rows = len(uavs["run_id"])

        seen = {}
        for i, r in enumerate(runs["run_id"]):
            if r in seen:
                raise InputError(f"runs.csv: run_id {r} appears twice (lines {seen[r] + 2} and {i + 2})")
            seen[r] = i
        self.run_index = seen

        self.settings = self._read_settings(d)

        self.planner_of = runs["planner"]
        self.field = to_float_array(runs["field_m"])
        self.nuav = np.array(runs["uavs"], dtype=int)
        self.scenario = np.array(runs["scenario"], dtype=int)
        self.crash_rules = sorted(set(r for r in runs["crash_rule"] if r))
        self.col = {c: to_float_array(runs[c]) for c, k, _ in RUN_COLUMNS if k == "float"}
        self.col["uavs"] = self.nuav.astype(float)
        if (self.nuav < 1).any():
            raise InputError("runs.csv: a run has fewer than 1 UAV")
        if not np.isfinite(self.field).all() or (self.field <= 0).any():
            raise InputError("runs.csv: field_m must be a positive number")

        # survivors in each run (for the worst-run claim)
        self.col["survivors"] = self.nuav - self.col["crashed_uavs"]

        self.fields = sorted(set(self.field.tolist()))
        self.counts = sorted(set(self.nuav.tolist()))
        in_data = set(self.planner_of)
        order = []
        if BASELINE in in_data:
            order.append(BASELINE)
        for p in self.settings.get("planners") or []:
            if isinstance(p, str) and p in in_data and p not in order:
                order.append(p)
        order += sorted(in_data - set(order))
        self.planners = order
        if BASELINE not in in_data:
            self.warnings.append("The runs hold no baseline (`none`) runs, so no result can be "
                                 "judged against flying straight (SPEC 6 asks for them).")

        # groups: (field, uavs, planner) -> run indices, in input order
        groups = {}
        for i in range(self.n_runs):
            groups.setdefault((self.field[i], int(self.nuav[i]), self.planner_of[i]), []).append(i)
        self.groups = {k: np.array(v, dtype=int) for k, v in groups.items()}
        dup = 0
        for k, idx in self.groups.items():
            dup += len(idx) - len(set(self.scenario[idx].tolist()))
        if dup:
            self.warnings.append(f"{dup} run(s) repeat a (field, UAVs, planner, scenario) "
                                 "configuration that another run already has; all are counted.")

        # UAV rows
        self.uav_run = [self.run_index.get(r, -1) for r in uavs["run_id"]]
        orphan = sum(1 for i in self.uav_run if i < 0)
        if orphan:
            self.warnings.append(f"{orphan} row(s) of uavs.csv name a run_id that runs.csv lacks; they are ignored.")
        self.uav_run = np.array(self.uav_run, dtype=int)
        self.uav_dev = to_float_array(uavs["deviation_ratio"])
        per_run = np.bincount(self.uav_run[self.uav_run >= 0], minlength=self.n_runs)
        bad = int((per_run != self.nuav).sum())
        if bad:
            self.warnings.append(f"{bad} run(s) have a number of rows in uavs.csv different from their `uavs` column.")
        crashed_rows = np.bincount(self.uav_run[self.uav_run >= 0],
                                   weights=to_float_array(uavs["crashed"])[self.uav_run >= 0],
                                   minlength=self.n_runs)
        self.uav_crashed = to_float_array(uavs["crashed"])
        self.uav_coop = to_float_array(uavs["cooperative"])
        ok = self.uav_run >= 0
        self.n_noncoop = int((self.uav_coop[ok] == 0).sum())
        # per run: UAVs and survivors among the cooperative and the non-cooperative UAVs
        self.coop_counts = {}
        for label, cls in (("coop", 1.0), ("noncoop", 0.0)):
            m = ok & (self.uav_coop == cls)
            self.coop_counts[label] = (
                np.bincount(self.uav_run[m], minlength=self.n_runs).astype(float),
                np.bincount(self.uav_run[m], weights=1.0 - self.uav_crashed[m], minlength=self.n_runs))
        known = np.isfinite(self.col["crashed_uavs"]) & (per_run == self.nuav)
        mism = int((crashed_rows[known] != self.col["crashed_uavs"][known]).sum())
        if mism:
            self.warnings.append(f"{mism} run(s): crashed_uavs differs from the number of crashed rows in uavs.csv.")

        # scenarios expected from the settings
        exp = self.settings.get("scenarios")
        if isinstance(exp, int):
            short = [(k, len(v)) for k, v in self.groups.items() if len(v) < exp]
            if short:
                self.warnings.append(f"{len(short)} configuration(s) have fewer runs than the study's "
                                     f"{exp} scenarios (an unfinished study?); their statistics use the runs present.")

    def _read_settings(self, d):
        path = os.path.join(d, "study.json")
        if not os.path.exists(path):
            self.warnings.append("study.json is missing: the configuration below is inferred from the runs.")
            return {}
        try:
            with open(path, encoding="utf-8") as f:
                s = json.load(f)
        except (OSError, ValueError) as e:
            raise InputError(f"{path}: not valid JSON ({e})") from None
        if not isinstance(s, dict):
            raise InputError(f"{path}: the top level must be an object")
        for key in ("planners", "uavs", "fields"):
            if key in s and not isinstance(s[key], list):
                raise InputError(f"{path}: `{key}` must be a list")
        for key in ("overrides", "params"):
            if key in s and not isinstance(s[key], dict):
                raise InputError(f"{path}: `{key}` must be an object")
        return s

    # ---- selections

    def runs(self, field, uavs, planner):
        return self.groups.get((float(field), int(uavs), planner), np.zeros(0, dtype=int))

    def values(self, metric, field, uavs, planner, drop_nan=True):
        idx = self.runs(field, uavs, planner)
        v = self.col[metric][idx]
        return v[np.isfinite(v)] if drop_nan else v

    def paired(self, metric, field, uavs, pa, pb):
        """Values of two planners on the scenarios both ran (and both have a value for)."""
        ia, ib = self.runs(field, uavs, pa), self.runs(field, uavs, pb)
        ma = {int(self.scenario[i]): self.col[metric][i] for i in ia}
        mb = {int(self.scenario[i]): self.col[metric][i] for i in ib}
        common = sorted(s for s in set(ma) & set(mb) if np.isfinite(ma[s]) and np.isfinite(mb[s]))
        return np.array([ma[s] for s in common]), np.array([mb[s] for s in common])

    def uav_deviation(self, field, uavs, planner):
        idx = set(self.runs(field, uavs, planner).tolist())
        if not idx:
            return np.zeros(0)
        mask = np.isin(self.uav_run, np.array(sorted(idx)))
        v = self.uav_dev[mask]
        return v[np.isfinite(v)]


# --------------------------------------------------------------------------------------------
# statistics


def rng_for(key):
    return np.random.default_rng([BOOT_SEED, zlib.crc32(key.encode())])


def bootstrap_mean_ci(x, key):
    """Percentile bootstrap interval of the mean; the RNG is seeded from a fixed seed and key."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    if n == 0:
        return (math.nan, math.nan)
    if n == 1 or np.all(x == x[0]):
        return (float(x[0]), float(x[0]))
    idx = rng_for(key).integers(0, n, size=(BOOT_RESAMPLES, n))
    means = x[idx].mean(axis=1)
    a = (1 - CI_LEVEL) / 2 * 100
    lo, hi = np.percentile(means, [a, 100 - a])
    return (float(lo), float(hi))


def bootstrap_diff_ci(a, b, key):
    """Percentile bootstrap interval of mean(a) - mean(b), a and b resampled independently."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if len(a) == 0 or len(b) == 0:
        return (math.nan, math.nan)
    rng = rng_for(key)
    da = a[rng.integers(0, len(a), size=(BOOT_RESAMPLES, len(a)))].mean(axis=1)
    db = b[rng.integers(0, len(b), size=(BOOT_RESAMPLES, len(b)))].mean(axis=1)
    q = (1 - CI_LEVEL) / 2 * 100
    lo, hi = np.percentile(da - db, [q, 100 - q])
    return (float(lo), float(hi))


def share_stats(groups, key):
    """Shares of UAVs not crashed over a configuration's runs, resampled by run.

    `groups` is [(uavs, survivors), ...], one pair of per-run arrays per class of UAV. Returns, per
    class, (UAVs, share = survivors / UAVs over all the runs, lo, hi), and for the first class
    minus the second (runs, difference of the shares, lo, hi) over the runs that have UAVs of both.
    The intervals are percentile bootstraps: the runs (not the UAVs, which share a run's traffic)
    are drawn with replacement, the RNG seeded from a fixed seed and key as everywhere else."""
    out = []
    for c, s in groups:
        c, s = np.asarray(c, dtype=float), np.asarray(s, dtype=float)
        keep = c > 0
        c, s = c[keep], s[keep]
        if len(c) == 0:
            out.append((0, math.nan, math.nan, math.nan))
            continue
        share = float(s.sum() / c.sum())
        if len(c) == 1 or np.all(s * c[0] == s[0] * c):
            out.append((int(c.sum()), share, share, share))
            continue
        idx = rng_for(key + f"|{len(out)}").integers(0, len(c), size=(BOOT_RESAMPLES, len(c)))
        q = (1 - CI_LEVEL) / 2 * 100
        lo, hi = np.percentile(s[idx].sum(axis=1) / c[idx].sum(axis=1), [q, 100 - q])
        out.append((int(c.sum()), share, float(lo), float(hi)))
    (ca, sa), (cb, sb) = [(np.asarray(c, dtype=float), np.asarray(s, dtype=float)) for c, s in groups[:2]]
    both = (ca > 0) & (cb > 0)
    ca, sa, cb, sb = ca[both], sa[both], cb[both], sb[both]
    if not both.any():
        return out, (0, math.nan, math.nan, math.nan)
    d = float(sa.sum() / ca.sum() - sb.sum() / cb.sum())
    if len(ca) == 1:
        return out, (1, d, d, d)
    idx = rng_for(key + "|diff").integers(0, len(ca), size=(BOOT_RESAMPLES, len(ca)))
    dd = sa[idx].sum(axis=1) / ca[idx].sum(axis=1) - sb[idx].sum(axis=1) / cb[idx].sum(axis=1)
    q = (1 - CI_LEVEL) / 2 * 100
    lo, hi = np.percentile(dd, [q, 100 - q])
    if np.all(dd == dd[0]):
        lo = hi = d
    return out, (int(both.sum()), d, float(lo), float(hi))


def nearest_rank(x, q):
    """Nearest-rank quantile: the least value v with P(X <= v) >= q (as read off a CDF)."""
    x = np.sort(np.asarray(x, dtype=float))
    if len(x) == 0:
        return math.nan
    k = max(1, int(math.ceil(q * len(x) - 1e-9)))
    return float(x[min(k, len(x)) - 1])


def mean(x):
    return float(np.mean(x)) if len(x) else math.nan


def fnum(v, dec=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    return f"{v:.{dec}f}"


def ffield(f):
    return f"{int(f)}" if float(f).is_integer() else f"{f:g}"


# --------------------------------------------------------------------------------------------
# output helpers (atomic writes)


def _publish(tmp, path):
    """Renames a finished temporary file into place with the permissions a new file gets."""
    mask = os.umask(0)
    os.umask(mask)
    os.chmod(tmp, 0o666 & ~mask)
    os.replace(tmp, path)


def atomic_write_text(path, text):
    d = os.path.dirname(path) or "."
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp", dir=d)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        _publish(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def save_figure(fig, figdir, name):
    for ext in ("png", "svg"):
        path = os.path.join(figdir, f"{name}.{ext}")
        fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=f".{ext}.tmp", dir=figdir)
        os.close(fd)
        try:
            if ext == "png":
                fig.savefig(tmp, format="png", dpi=110, metadata={"Software": None})
            else:
                fig.savefig(tmp, format="svg", metadata={"Date": None, "Creator": None})
            _publish(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
    plt.close(fig)


# --------------------------------------------------------------------------------------------
# figures


def planner_color(study, p):
    info = study.settings.get("planner_info")
    colour = info.get(p, {}).get("colour") if isinstance(info, dict) else None
    if isinstance(colour, str) and colour:
        return colour
    unnamed = [q for q in study.planners if not (isinstance(info, dict) and q in info)]
    return EXTRA_COLORS[unnamed.index(p) % len(EXTRA_COLORS)] if p in unnamed else EXTRA_COLORS[0]


def count_colors(counts):
    cmap = plt.get_cmap("viridis")
    if len(counts) == 1:
        return {counts[0]: cmap(0.3)}
    return {n: cmap(0.05 + 0.8 * i / (len(counts) - 1)) for i, n in enumerate(counts)}


CDF_SPECS = [
    # metric, file stem, x label, title, thesis figures (for 500 m, 1000 m)
    ("conflicts", "cdf_conflicts", "conflicts per run (pairs closer than {D} m, summed over {S} s steps)",
     "CDF of conflicts", ("4.1", "4.4")),
    ("deviation_ratio_mean", "cdf_deviation_ratio", "deviation ratio per run (flown / straight length)",
     "CDF of the deviation ratio", ("4.2", "4.5")),
    ("crashed_uavs", "cdf_crashed_uavs", "crashed UAVs per run",
     "CDF of crashed UAVs", ("4.3", "4.6")),
]


def conflict_distance(study):
    """The distance under which a pair counts as a conflict, as the study ran it (text)."""
    return param_text(study, "conflict_distance_m", "30")


def param_text(study, name, default):
    v = (study.settings.get("params") or {}).get(name, default)
    try:
        return f"{float(v):g}"
    except (TypeError, ValueError):
        return str(v)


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


# ---- trajectories (Fig. 4.10)


def choose_trace(study):
    """(path or None, note)."""
    d = study.dir
    tdir = os.path.join(d, "traces")
    found = sorted(glob.glob(os.path.join(tdir, "*.json")))
    want = study.settings.get("trajectory_trace")
    note = ""
    if isinstance(want, str) and want:
        for cand in (want, os.path.join(d, want), os.path.join(tdir, want)):
            if os.path.isfile(cand):
                return cand, ""
        note = f"study.json names the trace `{want}`, which does not exist; "
    if found:
        return found[0], note + ("using the first trace found instead." if note else "")
    return None, note + f"no trace JSON in `{os.path.relpath(tdir, d)}/`"


def load_trace(path):
    with open(path, encoding="utf-8") as f:
        t = json.load(f)
    if not isinstance(t, dict) or t.get("format") != "uavca-trace":
        raise ValueError("not a uavca trace (key `format` is not `uavca-trace`)")
    if not isinstance(t.get("version"), int) or t["version"] < 1:
        raise ValueError("unknown trace version")
    if not isinstance(t.get("uavs"), list) or not t["uavs"]:
        raise ValueError("the trace has no UAVs")
    return t


def closest_approach(trace):
    """(distance, time, id_a, id_b, point) over the sampled positions of airborne pairs."""
    tick = float(trace.get("tick_s") or 0.1)
    tracks = []
    kmax = 0
    for u in trace["uavs"]:
        s = u["samples"]
        k = np.rint(np.asarray(s["t"], dtype=float) / tick).astype(int)
        tracks.append((k, np.asarray(s["x"], dtype=float), np.asarray(s["y"], dtype=float)))
        if len(k):
            kmax = max(kmax, int(k.max()) + 1)
    n = len(tracks)
    if n < 2 or kmax == 0:
        return None
    X = np.full((n, kmax), np.nan)
    Y = np.full((n, kmax), np.nan)
    for i, (k, x, y) in enumerate(tracks):
        X[i, k] = x
        Y[i, k] = y
    best = None
    for i in range(n - 1):
        d = np.hypot(X[i + 1:] - X[i], Y[i + 1:] - Y[i])
        if not np.isfinite(d).any():
            continue
        flat = int(np.nanargmin(d))
        jj, kk = divmod(flat, kmax)
        dist = float(d[jj, kk])
        if best is None or dist < best[0]:
            j = i + 1 + jj
            pt = ((X[i, kk] + X[j, kk]) / 2, (Y[i, kk] + Y[j, kk]) / 2)
            best = (dist, kk * tick, trace["uavs"][i]["id"], trace["uavs"][j]["id"], pt)
    return best


def fig_trajectories(trace, figdir, source_name):
    size = float(trace.get("field", {}).get("size_m") or 0)
    uavs = trace["uavs"]
    n = len(uavs)
    cmap = plt.get_cmap("tab20" if n > 10 else "tab10")
    fig, ax = plt.subplots(figsize=(8.8, 7.0))
    if size > 0:
        ax.plot([0, size, size, 0, 0], [0, 0, size, size, 0], color="black", lw=1)
    for i, u in enumerate(uavs):
        c = cmap(i % cmap.N)
        s = u["samples"]
        x, y = np.asarray(s["x"], float), np.asarray(s["y"], float)
        ax.plot(x, y, color=c, lw=1.3, label=str(u["id"]))
        st = u.get("start") or ([x[0], y[0]] if len(x) else None)
        if st is not None:
            ax.plot(st[0], st[1], marker="o", ms=7, color=c, mec="black", mew=0.6, ls="none")
        wps = np.asarray(u.get("waypoints") or [], float).reshape(-1, 2)
        if len(wps):
            ax.plot(wps[:, 0], wps[:, 1], marker="s", ms=5, mfc="none", mec=c, mew=1.2, ls="none")
            for w, (wx, wy) in enumerate(wps, start=1):
                ax.annotate(str(w), (wx, wy), xytext=(3, 3), textcoords="offset points",
                            fontsize=6, color=c)
        ph = s.get("phase") or []
        if ph and ph[-1] == "done" and len(x):
            ax.plot(x[-1], y[-1], marker="^", ms=6, color=c, mec="black", mew=0.5, ls="none")
    m = trace.get("metrics") or {}
    events = m.get("crash_events") or []
    ca = closest_approach(trace)
    box = dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.8)
    ca_at_crash = False
    for e in events:
        p = e.get("position_m")
        if not p:
            continue
        label = f"crash {e.get('uav_a', '?')}–{e.get('uav_b', '?')}, t = {float(e.get('time_s', math.nan)):.1f} s"
        if ca is not None and {ca[2], ca[3]} == {e.get("uav_a"), e.get("uav_b")} \
                and abs(ca[1] - float(e.get("time_s", math.inf))) <= 1.0:
            label += f"\n= closest approach ({ca[0]:.1f} m)"
            ca_at_crash = True
        ax.plot(p[0], p[1], marker="X", ms=15, color="red", mec="black", mew=1.0, ls="none", zorder=5)
        ax.annotate(label, (p[0], p[1]), xytext=(9, -16), textcoords="offset points", fontsize=7,
                    color="darkred", zorder=6, bbox=box)
    if ca is not None:
        dist, t, a, b, pt = ca
        ax.plot(pt[0], pt[1], marker="o", ms=18, mfc="none", mec="magenta", mew=2.0, ls="none", zorder=4)
        if not ca_at_crash:
            ax.annotate(f"closest approach {a}–{b}\n{dist:.1f} m at t = {t:.1f} s", pt,
                        xytext=(10, 10), textcoords="offset points", fontsize=7, color="purple",
                        zorder=6, bbox=box)
    ax.set_aspect("equal")
    if size > 0:
        pad = 0.02 * size
        ax.set_xlim(-pad, size + pad)
        ax.set_ylim(-pad, size + pad)
    ax.set_xlabel("x (m, east)")
    ax.set_ylabel("y (m, north)")
    ax.grid(True, alpha=0.25)
    planner = trace.get("planner", "?")
    ncr = m.get("crashed_uavs", len(events) * 2 if events else 0)
    ax.set_title(f"Trajectories of one run: {planner}, {n} UAVs, {ffield(size) if size else '?'} m field, "
                 f"{len(events)} crash(es), {ncr} UAV(s) lost\n({source_name})", fontsize=10)
    handles, labels = ax.get_legend_handles_labels()
    keys = [Line2D([], [], marker="o", color="gray", mec="black", ls="none", label="start"),
            Line2D([], [], marker="s", mfc="none", mec="gray", ls="none", label="waypoint (order)"),
            Line2D([], [], marker="^", color="gray", mec="black", ls="none", label="mission done"),
            Line2D([], [], marker="X", color="red", mec="black", ls="none", ms=10, label="crash"),
            Line2D([], [], marker="o", mfc="none", mec="magenta", mew=2, ls="none", ms=10,
                   label="closest approach")]
    if isinstance(m.get("min_separation_m"), (int, float)):
        keys.append(Line2D([], [], ls="none", label=f"min separation {m['min_separation_m']:.2f} m"))
    ax.legend(handles=handles + keys, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0),
              ncol=1 if n <= 20 else 2, title="UAV", title_fontsize=8)
    fig.tight_layout()
    save_figure(fig, figdir, "trajectories")
    return "trajectories", ca


# --------------------------------------------------------------------------------------------
# thesis statements


class Verdict:
    def __init__(self, status, ours, thesis, baseline="", note="", diff=""):
        self.status, self.ours, self.thesis, self.baseline, self.note = status, ours, thesis, baseline, note
        self.diff = diff          # "+0.59", "-61%": how far this study is from the thesis's value
        self.nums = None          # (kind, thesis value, ours, baseline, column) for value claims
        # (kind, signed distance from the thesis) in the rule's units ("prob" absolute, "rel"
        # relative, "count" UAVs; "cdf" one CDF minus another, which matches once below 0), so
        # that two studies of one claim compare; None for the rules with several parts that no
        # one number orders
        self.gap = None


def not_eval(reason, thesis=""):
    return Verdict("not evaluated", "—", thesis, "", reason)


def as_list(x):
    if x is None:
        return None
    return list(x) if isinstance(x, (list, tuple)) else [x]


def claim_thesis_text(c):
    if "value" in c:
        v = c["value"]
        return f"{c.get('metric', '')} = {v}" + (f" {c['unit']}" if c.get("unit") else "")
    return f"{c.get('metric', '')}: {c.get('relation', '')}"


def metric_column(text):
    t = text.lower()
    if "conflict" in t:
        return "conflicts"
    if "deviation" in t:
        return "deviation_ratio_mean"
    if "surviv" in t:
        return "survival_rate"
    if "crash" in t:
        return "crashed_uavs"
    return None


class Evaluator:
    def __init__(self, study):
        self.s = study

    # -- helpers
    def need(self, field, uavs, planner):
        if float(field) not in self.s.fields:
            return f"the study has no {ffield(field)} m runs"
        if planner not in self.s.planners:
            return f"the study did not run planner `{planner}`"
        if int(uavs) not in self.s.counts:
            return f"the study has no runs with {uavs} UAVs"
        if len(self.s.runs(field, uavs, planner)) == 0:
            return f"no runs of `{planner}` with {uavs} UAVs in the {ffield(field)} m field"
        return None

    def planner(self, heuristic):
        return HEURISTIC_PLANNER.get(heuristic, f"astar-{heuristic}")

    def heuristics(self, c):
        if c.get("heuristic"):
            return [c["heuristic"]]
        return ["conservative", "aggressive"]

    def check_all(self, c, counts=None, fields=None):
        fields = fields or [c.get("field_m")]
        counts = counts or as_list(c.get("uavs")) or self.s.counts
        for f in fields:
            for h in self.heuristics(c):
                for n in counts:
                    r = self.need(f, n, self.planner(h))
                    if r:
                        return r
        return None

    def baseline_of(self, fn, field, n):
        if BASELINE in self.s.planners and len(self.s.runs(field, n, BASELINE)):
            return fn(BASELINE)
        return ""

    # -- dispatch
    def evaluate(self, c):
        thesis = claim_thesis_text(c)
        cid = c.get("id", "")
        special = {
            "conf-500-16-order": self.order_at_threshold,
            "dev-500-ratio-4-8": self.ratio_of_means,
            "dev-500-8-max": self.ratio_of_max,
            "crash-500-small": self.crash_small,
            "crash-500-order": self.crash_order,
            "conf-1000-better": self.conflicts_field_better,
            "crash-1000-order": self.crash_1000_order,
            "surv-1000": self.survival_above,
            "surv-500-16-vs-milp": self.vs_milp,
            "density-limit": self.density,
        }
        try:
            if self.s.settings.get("courses"):
                v = not_eval("the study flew course files, not the thesis's generated scenarios")
            elif cid in special:
                v = special[cid](c)
            elif "value" in c:
                v = self.value_claim(c)
            else:
                v = not_eval("no mechanical rule for this relation")
        except Exception as e:  # a rule that cannot run must not stop the report
            v = not_eval(f"evaluation failed: {e}")
        v.thesis = v.thesis or thesis
        return v

    # -- generic value claims
    def base_num(self, stat, field, n):
        """stat(planner) for the baseline, or NaN when the study has no baseline runs there."""
        if BASELINE in self.s.planners and len(self.s.runs(field, n, BASELINE)):
            return float(stat(BASELINE))
        return math.nan

    def value_claim(self, c):
        metric = c.get("metric", "")
        field, h, n, val = c.get("field_m"), c.get("heuristic"), c.get("uavs"), c["value"]
        m = re.match(r"P\((.+?)\s*<=\s*([\d.]+)\)", metric)
        q = re.match(r"(.+?),\s*(\d+(?:\.\d+)?)(?:st|nd|rd|th) percentile", metric)
        if "survivors in the worst run" in metric:
            return self.worst_survivors(c)
        if field is None or h is None or n is None or isinstance(n, list):
            return not_eval("the claim does not name one field, heuristic and UAV count")
        p = self.planner(h)
        r = self.need(field, n, p)
        if r:
            return not_eval(r)
        if m:
            col = metric_column(m.group(1))
            thr = float(m.group(2))
            stat = lambda pl: float(np.mean(self.s.values(col, field, n, pl) <= thr))  # noqa: E731
            note = f"fraction of the {len(self.s.values(col, field, n, p))} runs; tolerance ±{PROB_TOL}"
            return self.num_verdict("prob", stat(p), val, self.base_num(stat, field, n), note, col=col)
        if q:
            col = metric_column(q.group(1))
            qq = float(q.group(2)) / 100
            stat = lambda pl: nearest_rank(self.s.values(col, field, n, pl), qq)  # noqa: E731
            note = f"nearest-rank quantile over {len(self.s.values(col, field, n, p))} runs; tolerance ±{REL_TOL:.0%} relative"
            if col == "deviation_ratio_mean":
                uv = self.s.uav_deviation(field, n, p)
                note += f"; over the {len(uv)} UAVs instead of the runs: {fnum(nearest_rank(uv, qq), 2)}"
            return self.num_verdict("rel", stat(p), val, self.base_num(stat, field, n), note, col=col)
        if metric.lower().startswith("max "):
            col = metric_column(metric)
            stat = lambda pl: (float(self.s.values(col, field, n, pl).max())  # noqa: E731
                               if len(self.s.values(col, field, n, pl)) else math.nan)
            note = f"largest per-run value of {len(self.s.values(col, field, n, p))} runs; tolerance ±{REL_TOL:.0%} relative"
            if col == "deviation_ratio_mean":
                dm = self.s.values("deviation_ratio_max", field, n, p)
                if len(dm):
                    note += f"; largest single UAV's ratio: {fnum(float(dm.max()), 2)}"
            return self.num_verdict("rel", stat(p), val, self.base_num(stat, field, n), note, col=col)
        return not_eval("no mechanical rule for this metric")

    @staticmethod
    def within(kind, x, val):
        if kind == "prob":
            return abs(x - val) <= PROB_TOL
        if kind == "count":
            return abs(x - val) <= COUNT_TOL
        return val != 0 and abs(x - val) / abs(val) <= REL_TOL

    @staticmethod
    def diff_text(kind, x, val):
        if kind == "prob":
            return f"{x - val:+.2f}"
        if kind == "count":
            return f"{x - val:+.0f} UAVs"
        return f"{(x - val) / val:+.0%}" if val else "n/a"

    def num_verdict(self, kind, ours, val, bnum, note, ours_text=None, col=None):
        if not math.isfinite(ours):
            return not_eval("no value in the data")
        ok = self.within(kind, ours, val)
        d = self.diff_text(kind, ours, val)
        dec = 0 if kind == "count" else 2
        v = Verdict("MATCHES" if ok else "DIFFERS", ours_text or fnum(ours, dec), "",
                    fnum(bnum, dec) if math.isfinite(bnum) else "", f"difference {d}; " + note, d)
        v.nums = (kind, val, ours, bnum, col)
        v.gap = (kind, (ours - val) / abs(val) if kind == "rel" and val else ours - val)
        return v

    def worst_survivors(self, c):
        field, n, val = c["field_m"], c["uavs"], c["value"]
        r = self.check_all(c, [n])
        if r:
            return not_eval(r)
        parts, worst = [], math.inf
        stat = lambda pl: float(self.s.values("survivors", field, n, pl).min())  # noqa: E731
        for h in self.heuristics(c):
            w = stat(self.planner(h))
            worst = min(worst, w)
            parts.append(f"{h} {int(w)}")
        return self.num_verdict("count", worst, val, self.base_num(stat, field, n),
                                f"fewest survivors in any run of either heuristic; tolerance ±{COUNT_TOL} UAV",
                                f"{int(worst)} ({', '.join(parts)})", col="survivors")

    # -- relation claims
    def order_at_threshold(self, c):
        field, n = c["field_m"], c["uavs"]
        r = self.check_all(c, [n])
        if r:
            return not_eval(r)
        thr = float(re.search(r"at (\d+(?:\.\d+)?)", c.get("relation", "at 200")).group(1))
        pa = self.planner("aggressive")
        pc = self.planner("conservative")
        cdf = lambda pl: float(np.mean(self.s.values("conflicts", field, n, pl) <= thr))  # noqa: E731
        a, k = cdf(pa), cdf(pc)
        ma, mc = mean(self.s.values("conflicts", field, n, pa)), mean(self.s.values("conflicts", field, n, pc))
        ok = a < k
        base = self.baseline_of(lambda pl: f"P(≤{thr:g}) {cdf(pl):.2f}, mean {mean(self.s.values('conflicts', field, n, pl)):.1f}", field, n)
        v = Verdict("MATCHES" if ok else "DIFFERS",
                    f"P(≤{thr:g}): aggressive {a:.2f}, conservative {k:.2f}; means {ma:.1f} vs {mc:.1f}",
                    "", base, "matches if the aggressive CDF at the threshold is below the conservative one "
                    "(more runs above it)" + self.paired_note("conflicts", field, n, pa, pc))
        v.gap = ("cdf", a - k)      # matches once negative
        return v

    def paired_note(self, metric, field, n, pa, pb):
        a, b = self.s.paired(metric, field, n, pa, pb)
        if len(a) < 2:
            return ""
        lo, hi = bootstrap_mean_ci(a - b, f"pair|{metric}|{field}|{n}|{pa}|{pb}")
        sig = "excludes 0" if lo > 0 or hi < 0 else "includes 0"
        return f"; paired mean difference {mean(a - b):+.2f} [{lo:+.2f}, {hi:+.2f}] ({sig})"

    def ratio_of_means(self, c):
        field = c["field_m"]
        counts = as_list(c["uavs"])
        r = self.check_all(c, counts)
        if r:
            return not_eval(r)
        want = float(re.search(r"about ([\d.]+)", c["relation"]).group(1))
        parts, ok, notes, gap = [], True, [], 0.0
        for n in counts:
            mc = mean(self.s.values("deviation_ratio_mean", field, n, self.planner("conservative")))
            ma = mean(self.s.values("deviation_ratio_mean", field, n, self.planner("aggressive")))
            ratio = mc / ma
            ok &= abs(ratio - want) / want <= REL_TOL
            if abs(ratio - want) >= abs(gap) * want:
                gap = (ratio - want) / want
            parts.append(f"{n} UAVs: {mc:.3f} / {ma:.3f} = {ratio:.2f}")
            ex = (mc - 1) / (ma - 1) if ma > 1 else math.nan
            notes.append(f"{n} UAVs {fnum(ex, 2)}")
        base = self.baseline_of(lambda pl: "; ".join(
            f"{n}: {mean(self.s.values('deviation_ratio_mean', field, n, pl)):.3f}" for n in counts), field, counts[0])
        v = Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                    f"ratio of the mean per-run deviation ratios (conservative / aggressive) at each UAV count, "
                    f"tolerance ±{REL_TOL:.0%} relative of {want:g}; ratio of the excess deviations (ratio − 1): "
                    + ", ".join(notes))
        v.gap = ("rel", gap)         # the UAV count farthest from the thesis's ratio
        return v

    def ratio_of_max(self, c):
        field, n = c["field_m"], c["uavs"]
        r = self.check_all(c, [n])
        if r:
            return not_eval(r)
        want = float(re.search(r"about ([\d.]+)", c["relation"]).group(1))
        ma = float(self.s.values("deviation_ratio_mean", field, n, self.planner("aggressive")).max())
        mc = float(self.s.values("deviation_ratio_mean", field, n, self.planner("conservative")).max())
        ratio = ma / mc
        ok = abs(ratio - want) / want <= REL_TOL
        base = self.baseline_of(lambda pl: fnum(float(self.s.values("deviation_ratio_mean", field, n, pl).max()), 2), field, n)
        v = Verdict("MATCHES" if ok else "DIFFERS", f"{ma:.2f} / {mc:.2f} = {ratio:.2f}", "", base,
                    f"largest per-run deviation ratio, aggressive / conservative; tolerance ±{REL_TOL:.0%} relative of {want:g}")
        v.gap = ("rel", (ratio - want) / want)
        return v

    def crash_small(self, c):
        field = c["field_m"]
        counts = as_list(c["uavs"])
        r = self.check_all(c, counts)
        if r:
            return not_eval(r)
        lim = float(re.search(r"below (\d+)", c["relation"]).group(1))
        ok, parts = True, []
        for h in self.heuristics(c):
            for n in counts:
                v = self.s.values("crashed_uavs", field, n, self.planner(h))
                mx, zero = float(v.max()), float(np.mean(v == 0))
                ok &= mx < lim and zero > 0.5
                parts.append(f"{h} {n}: max {int(mx)}, P(0) {zero:.2f}")
        base = self.baseline_of(lambda pl: "; ".join(
            f"{n}: max {int(self.s.values('crashed_uavs', field, n, pl).max())}, "
            f"P(0) {np.mean(self.s.values('crashed_uavs', field, n, pl) == 0):.2f}" for n in counts), field, counts[0])
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       f"matches if, for both heuristics and each of {counts} UAVs, every run loses fewer than "
                       f"{lim:g} UAVs and more than half the runs lose none")

    def similar(self, field, n, pa, pb, metric):
        a, b = self.s.paired(metric, field, n, pa, pb)
        ma, mb = mean(self.s.values(metric, field, n, pa)), mean(self.s.values(metric, field, n, pb))
        rel = abs(ma - mb) / max(abs(ma), abs(mb)) if max(abs(ma), abs(mb)) > 0 else 0.0
        inc0 = True
        if len(a) >= 2:
            lo, hi = bootstrap_mean_ci(a - b, f"pair|{metric}|{field}|{n}|{pa}|{pb}")
            inc0 = lo <= 0 <= hi
        return rel <= REL_TOL or inc0, ma, mb

    def crash_order(self, c):
        field = c["field_m"]
        pa, pc = self.planner("aggressive"), self.planner("conservative")
        r = self.check_all(c, self.s.counts)
        if r:
            return not_eval(r)
        above = [n for n in self.s.counts if n > 8]
        below = [n for n in self.s.counts if n < 8]
        if not above:
            return not_eval("the study has no UAV count above 8")
        ok, parts = True, []
        for n in above:
            ma = mean(self.s.values("crashed_uavs", field, n, pa))
            mc = mean(self.s.values("crashed_uavs", field, n, pc))
            ok &= ma > mc
            parts.append(f"{n} UAVs: aggressive {ma:.2f} vs conservative {mc:.2f}")
        for n in below:
            sim, ma, mc = self.similar(field, n, pa, pc, "crashed_uavs")
            ok &= sim
            parts.append(f"{n} UAVs: {ma:.2f} vs {mc:.2f} ({'similar' if sim else 'not similar'})")
        base = self.baseline_of(lambda pl: "; ".join(
            f"{n}: {mean(self.s.values('crashed_uavs', field, n, pl)):.2f}" for n in self.s.counts), field, self.s.counts[0])
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       "mean crashed UAVs per run; '>' compares the means; 'similar' means within "
                       f"{REL_TOL:.0%} relative or a paired 95 % bootstrap interval of the difference that includes 0"
                       + self.paired_note("crashed_uavs", field, above[-1], pa, pc))

    def conflicts_field_better(self, c):
        big = c["field_m"]
        small = [f for f in self.s.fields if f < big]
        if not small:
            return not_eval(f"the study has no field smaller than {ffield(big)} m to compare with")
        small = 500.0 if 500.0 in small else small[-1]
        r = self.check_all(c, self.s.counts, [big, small])
        if r:
            return not_eval(r)
        ok, parts, more = True, [], []
        top = max(self.s.counts)
        for h in self.heuristics(c):
            p = self.planner(h)
            red = {}
            for n in self.s.counts:
                vb = self.s.values("conflicts", big, n, p)
                vs = self.s.values("conflicts", small, n, p)
                mb, ms = mean(vb), mean(vs)
                red[n] = ms - mb
                if mb > ms:
                    lo, _ = bootstrap_diff_ci(vb, vs, f"fields|conflicts|{big}|{small}|{n}|{p}")
                    if lo > 0:          # significantly more in the larger field
                        ok = False
                    more.append(f"{h} {n} UAVs: {mb:.2f} vs {ms:.2f}" + (" (significant)" if lo > 0 else " (within noise)"))
            ok &= red[top] > 0 and max(red, key=lambda k: red[k]) == top
            parts.append(f"{h}: " + ", ".join(
                f"{n}: {mean(self.s.values('conflicts', small, n, p)):.1f} → {mean(self.s.values('conflicts', big, n, p)):.1f}"
                for n in self.s.counts))
        base = self.baseline_of(lambda pl: ", ".join(
            f"{n}: {mean(self.s.values('conflicts', small, n, pl)):.1f} → {mean(self.s.values('conflicts', big, n, pl)):.1f}"
            for n in self.s.counts), big, top)
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       f"mean conflicts, {ffield(small)} m → {ffield(big)} m; matches if, for both heuristics, the "
                       f"larger field has no significantly more conflicts at any UAV count (95 % bootstrap interval "
                       f"of the difference), fewer at {top} UAVs, and the reduction is largest at {top} UAVs"
                       + (f"; more in the larger field: {'; '.join(more)}" if more else ""))

    def crash_1000_order(self, c):
        big = c["field_m"]
        small = 500.0
        if 16 not in self.s.counts:
            return not_eval("the study has no runs with 16 UAVs")
        r = self.check_all(c, self.s.counts, [big, small])
        if r:
            return not_eval(r)
        ok, parts = True, []
        for h in self.heuristics(c):
            p = self.planner(h)
            mb, ms = mean(self.s.values("crashed_uavs", big, 16, p)), mean(self.s.values("crashed_uavs", small, 16, p))
            ok &= mb <= 0.5 * ms and ms > 0
            parts.append(f"{h} 16 UAVs: {ms:.2f} (500 m) → {mb:.2f}")
        pa, pc = self.planner("aggressive"), self.planner("conservative")
        tot = lambda pl: float(np.concatenate([self.s.values("crashed_uavs", big, n, pl) for n in self.s.counts]).mean())  # noqa: E731
        ta, tc = tot(pa), tot(pc)
        ok &= ta > tc
        parts.append(f"{ffield(big)} m, all UAV counts: aggressive {ta:.3f} vs conservative {tc:.3f}")
        base = self.baseline_of(lambda pl: f"16 UAVs: {mean(self.s.values('crashed_uavs', small, 16, pl)):.2f} → "
                                f"{mean(self.s.values('crashed_uavs', big, 16, pl)):.2f}; all: {tot(pl):.3f}", big, 16)
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       "mean crashed UAVs per run; 'far fewer' means at most half the 500 m mean at 16 UAVs; "
                       "'slightly more' is checked as aggressive > conservative over all the field's runs")

    def survival_above(self, c):
        field = c["field_m"]
        thr = float(re.search(r"above ([\d.]+)", c["relation"]).group(1))
        r = self.check_all(c, self.s.counts)
        if r:
            return not_eval(r)
        ok, parts = True, []
        for h in self.heuristics(c):
            vals = [mean(self.s.values("survival_rate", field, n, self.planner(h))) for n in self.s.counts]
            ok &= all(v > thr for v in vals)
            parts.append(f"{h}: " + ", ".join(f"{n}: {v:.3f}" for n, v in zip(self.s.counts, vals)))
        base = self.baseline_of(lambda pl: ", ".join(
            f"{n}: {mean(self.s.values('survival_rate', field, n, pl)):.3f}" for n in self.s.counts), field, self.s.counts[0])
        return Verdict("MATCHES" if ok else "DIFFERS", "; ".join(parts), "", base,
                       f"mean survival rate per UAV count; matches if every one is above {thr:g}")

    def vs_milp(self, c):
        field, n = c["field_m"], c["uavs"]
        p = self.planner(c.get("heuristic", "conservative"))
        found = {k: [q for q in self.s.planners if k in q.lower()] for k in ("milp", "apf", "dsas")}
        r = self.need(field, n, p)
        ours = fnum(mean(self.s.values("survival_rate", field, n, p)), 3) if not r else "—"
        if not found["milp"]:
            v = not_eval("needs the MILP planner's survival rate (thesis Fig. 4.11, from [17]); this study ran no MILP planner")
            v.ours = f"conservative {ours}"
            v.baseline = self.baseline_of(lambda pl: fnum(mean(self.s.values("survival_rate", field, n, pl)), 3), field, n)
            return v
        if r:
            return not_eval(r)
        sv = {q: mean(self.s.values("survival_rate", field, n, q)) for k in found for q in found[k]}
        milp = max(found["milp"], key=lambda q: sv[q])
        mine = mean(self.s.values("survival_rate", field, n, p))
        others = [q for q in sv]
        best_is_milp = max(others, key=lambda q: sv[q]) == milp
        ok = mine > sv[milp] and best_is_milp
        return Verdict("MATCHES" if ok else "DIFFERS",
                       f"{p} {mine:.3f}; " + ", ".join(f"{q} {sv[q]:.3f}" for q in others), "", "",
                       "matches if the conservative planner survives more than MILP and MILP is the best of MILP, APF and DSAS")

    def density(self, c):
        rows = []
        pc = self.planner("conservative")
        if pc not in self.s.planners:
            return not_eval(f"the study did not run `{pc}`")
        for f in self.s.fields:
            for n in self.s.counts:
                v = self.s.values("survival_rate", f, n, pc)
                if len(v):
                    rows.append((n / (f / 1000.0) ** 2, v.mean(), n, f))
        rows.sort()
        desc = ", ".join(f"{d:g}/km² ({n} in {ffield(f)} m): {m:.3f}" for d, m, n, f in rows)
        v = not_eval("the thesis gives no criterion for “reliable”; the conservative planner's mean survival "
                     "rate by density is listed instead")
        v.ours = desc
        return v


# --------------------------------------------------------------------------------------------
# the report


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for r in rows:
        out.append("| " + " | ".join(str(x).replace("|", "\\|") for x in r) + " |")
    return "\n".join(out)


def find_claims(arg, d):
    if arg:
        return arg
    here = os.path.dirname(os.path.abspath(__file__))
    cands = [os.environ.get("UAVCA_THESIS_FIGURES", ""),
             os.path.join(here, "..", "..", "shared", "reference", "thesis-figures.json"),
             os.path.join(here, "..", "reference", "thesis-figures.json"),
             os.path.join(os.getcwd(), "..", "shared", "reference", "thesis-figures.json"),
             os.path.join(d, "thesis-figures.json")]
    for c in cands:
        if c and os.path.isfile(c):
            return os.path.normpath(c)
    return None


def setting_text(v):
    """A study.json value as table text: dicts as `key=value` lists, empty ones as "none"."""
    if isinstance(v, dict):
        if not v:
            return "none"
        return "; ".join(f"{k}: {setting_text(x)}" if isinstance(x, dict) else f"`{k}={x}`"
                         for k, x in sorted(v.items()))
    if isinstance(v, list):
        return ", ".join(str(x) for x in v)
    return str(v)


def astar_form(study):
    """Which form the A* searches flew (issue 17), from the planner parameters as run; None when
    the study has no A* planner."""
    planners = study.settings.get("planners") or study.planners
    if not any(str(p).startswith("astar") for p in planners):
        return None
    pp = study.settings.get("planner_params") or {}
    motion, danger = pp.get("motion", "grid"), pp.get("danger_model", "cell")
    if motion == "flyable" and danger == "swept":
        text = "swept, flyable: moves at the turn rate from the UAV's own pose, dangerous grids swept over each move"
    elif motion == "grid" and danger == "cell":
        text = "the thesis's as printed: 8 headings a cell, dangerous grids at the arrival cell and step"
    else:
        text = "mixed"
    return f"{text} (`motion={motion}`, `danger_model={danger}`)"



def courses_origin(s):
    """Where a course study's scenarios came from: the folder, and the courses' north-west corners."""
    names = s.get("courses") or []
    folder = s.get("courses_folder")
    corners = sorted({tuple(v) for v in (s.get("course_origins") or {}).values()})
    text = f"{len(names)} course files" + (f" from `{folder}`" if folder else "")
    if len(corners) == 1:
        text += f"; north-west corner ({corners[0][0]:.6f}, {corners[0][1]:.6f})"
    elif corners:
        text += f"; {len(corners)} north-west corners, e.g. ({corners[0][0]:.6f}, {corners[0][1]:.6f})"
    return text + ": " + ", ".join(f"`{n}`" for n in names)

def config_section(study):
    s = study.settings
    L = ["## Configuration", ""]
    expected = None
    try:
        expected = len(s["fields"]) * len(s["uavs"]) * len(s["planners"]) * int(s["scenarios"])
    except (KeyError, TypeError, ValueError):
        pass
    rows = [
        ("seed", s.get("seed", "n/a")),
        ("preset", s.get("preset", "n/a")),
        ("planners", ", ".join(f"`{p}`" for p in (s.get("planners") or study.planners))),
        ("UAV counts", ", ".join(str(n) for n in (s.get("uavs") or study.counts))),
        ("fields (m)", ", ".join(ffield(f) for f in (s.get("fields") or study.fields))),
        ("scenarios per configuration", s.get("scenarios", "n/a") if not s.get("courses") else
         f"the course files of its field and plane count ({len(s['courses'])} courses in all)"),
        *([("courses", courses_origin(s))] if s.get("courses") else []),
        ("form of the A* searches", astar_form(study) or "no A* planner"),
        ("overrides (`--set`)", ", ".join(f"`{k}={v}`" for k, v in (s.get("overrides") or {}).items()) or "none"),
        ("crash rule (from the runs)", ", ".join(study.crash_rules) or "n/a"),
        ("runs in runs.csv", f"{study.n_runs}" + (f" (the grid has {expected})" if expected else "")),
        ("UAV rows in uavs.csv", study.n_uav_rows),
    ]
    for k in sorted(s):
        if k not in ("seed", "preset", "planners", "uavs", "fields", "scenarios", "overrides", "params",
                     "courses", "courses_folder", "course_origins"):
            rows.append((k, setting_text(s[k])))
    L.append(md_table(["setting", "value"], rows))
    L += ["", cooperation_note(study)]
    params = s.get("params") or {}
    if params:
        L += ["", "<details><summary>Every parameter as run (" + str(len(params)) + ")</summary>", "",
              md_table(["parameter", "value"], [(f"`{k}`", v) for k, v in sorted(params.items())]),
              "", "</details>"]
    if study.warnings:
        L += ["", "**Warnings about the input:**", ""] + [f"- {w}" for w in study.warnings]
    return L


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


def claims_section(study, claims_path):
    L = ["## Thesis statements", ""]
    if not claims_path:
        return L + ["The thesis's reference figures (`thesis-figures.json`) were not found "
                    "(give them with `--claims FILE`), so no statement is compared.", ""], []
    try:
        with open(claims_path, encoding="utf-8") as f:
            ref = json.load(f)
        claims = ref["claims"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        return L + [f"The reference file `{claims_path}` could not be read ({e}); no statement is compared.", ""], []
    L += [f"Each statement of `{os.path.basename(claims_path)}` (the values the thesis's text states; "
          "its figures are plots) beside what this study measured. Heuristic names map to planners: "
          + ", ".join(f"{h} → `{p}`" for h, p in HEURISTIC_PLANNER.items()) + ". "
          "\"Crashes\" are crashed UAVs per run (the thesis removes every UAV of a crash); the "
          "deviation ratio of a run is the mean over its UAVs that completed.", "",
          "Rules: probabilities (fraction of runs with value ≤ x) match within "
          f"±{PROB_TOL} absolute; quantiles, maxima and ratios within ±{REL_TOL:.0%} relative; "
          f"counts of UAVs within ±{COUNT_TOL}. Quantiles are nearest-rank (the least value v with "
          "P(X ≤ v) ≥ q, as read off a CDF). An order (A > B) compares means; \"similar\" is "
          f"within {REL_TOL:.0%} relative or a paired bootstrap interval of the difference that includes 0. "
          "A statement with no heuristic is checked for both. The column `none` gives the same "
          "statistic for straight flight.", ""]
    ev = Evaluator(study)
    rows, results = [], []
    for c in claims:
        v = ev.evaluate(c)
        conf = []
        if c.get("field_m") is not None:
            conf.append(f"{ffield(c['field_m'])} m")
        if c.get("heuristic"):
            conf.append(c["heuristic"])
        if c.get("uavs") is not None:
            conf.append(f"{', '.join(str(x) for x in as_list(c['uavs']))} UAVs")
        fig = c.get("figure") or (f"sec. {c['section']}" if c.get("section") else "")
        status = {"MATCHES": "**MATCHES**", "DIFFERS": "**DIFFERS**"}.get(v.status, v.status)
        rows.append((f"`{c.get('id', '?')}`", fig, ", ".join(conf) or "—", v.thesis, v.ours,
                     v.baseline or "—", status, v.note))
        results.append((c, v))
    L += [md_table(["id", "fig.", "configuration", "thesis", "this study", "`none`", "verdict", "rule / note"], rows), ""]
    return L, results


def discussion(study, results, worse, better, stats):
    L = ["### Discussion", ""]
    if results:
        nm = sum(1 for _, v in results if v.status == "MATCHES")
        nd = sum(1 for _, v in results if v.status == "DIFFERS")
        nn = len(results) - nm - nd
        L.append(f"Of the thesis's {len(results)} statements, {nm} match this study, {nd} differ and "
                 f"{nn} could not be evaluated mechanically.")
        diffs = [(c, v) for c, v in results if v.status == "DIFFERS"]
        if diffs:
            L.append("")
            L.append("Where they differ:")
            L.append("")
            for c, v in diffs:
                line = (f"- `{c['id']}` (Fig. {c.get('figure', '?')}): the thesis states {v.thesis}; "
                        f"this study measures {v.ours}" + (f" (difference {v.diff})" if v.diff else "") + ".")
                if v.nums and math.isfinite(v.nums[3]) and v.nums[4] in ("conflicts", "crashed_uavs", "survivors"):
                    # conflicts and crashes of straight flight measure how dense the scenarios are
                    kind, val, ours, b, _ = v.nums
                    bt = fnum(b, 0 if kind == "count" else 2)
                    if not Evaluator.within(kind, b, val) and (b - val) * (ours - val) > 0:
                        line += (f" Even straight flight (`none`) gives {bt} here, also beyond the tolerance on "
                                 "the same side: the difference comes at least partly from the scenarios or the "
                                 "metric, not from the planner.")
                    else:
                        line += f" Straight flight (`none`) gives {bt}."
                L.append(line)
        ne = [(c, v) for c, v in results if v.status == "not evaluated"]
        if ne:
            L.append("")
            L.append("Not evaluated: " + "; ".join(f"`{c['id']}` ({v.note})" for c, v in ne) + ".")
        L.append("")
    # baseline
    if BASELINE in study.planners:
        if worse:
            L.append("Against straight flight, these planners keep significantly fewer UAVs alive than `none` "
                     "(paired interval wholly below 0): " + "; ".join(
                         f"`{p}` with {n} UAVs in {ffield(f)} m ({a:.3f} vs {b:.3f})" for f, n, p, a, b in worse)
                     + ". Avoidance that does worse than no avoidance is a result, not noise, at this sample size.")
        else:
            L.append("No planner keeps significantly fewer UAVs alive than straight flight (`none`) in any "
                     "configuration of this study.")
        if better:
            L.append(f"In {len(better)} configuration(s) a planner keeps significantly more alive: "
                     + "; ".join(f"`{p}` with {n} UAVs in {ffield(f)} m ({a:.3f} vs {b:.3f})"
                                 for f, n, p, a, b in better) + ".")
        top_f, top_n = min(study.fields), max(study.counts)
        base = stats.get(("survival_rate", top_f, top_n, BASELINE))
        if base:
            L.append(f"The baseline's own survival rate at the densest configuration ({top_n} UAVs, "
                     f"{ffield(top_f)} m) is {base['mean']:.3f}, which is the level any avoidance method must beat there.")
        L.append("")
    n_per = sorted(set(len(v) for v in study.groups.values()))
    L.append("Caveats: the thesis's numbers are read from its text about plots of 100 runs per configuration; "
             f"this study has {' to '.join(map(str, sorted({n_per[0], n_per[-1]})))} run(s) per configuration, so a probability "
             f"carries a sampling error of up to about ±{1.96 * 0.5 / math.sqrt(max(1, min(n_per))):.2f} and "
             "maxima and 99th percentiles depend on one or two extreme runs. The simulator is not the thesis's: "
             "kinematics, tick, crash rule and the conflict count follow SPEC and may shift absolute levels "
             "even where the orderings agree.")
    return L


# --------------------------------------------------------------------------------------------
# ablations of the differences (issue 17): the study flown again with one model choice changed

ABLATION_DIR = "ablation"     # DIR/ablation/<name>/: one variant study and its variant.json (scripts/ablation.sh)
GRID_KEYS = ("seed", "preset", "planners", "uavs", "fields", "scenarios")   # what a variant shares with the main study


class OverUavs(Study):
    """The main study with the deviation ratio taken over its UAVs: `values` of
    `deviation_ratio_mean` gives uavs.csv's ratio of every UAV that completed, not each run's mean."""

    def __init__(self, base):
        self.__dict__.update(base.__dict__)

    def values(self, metric, field, uavs, planner, drop_nan=True):
        if metric == "deviation_ratio_mean":
            return self.uav_deviation(field, uavs, planner)
        return super().values(metric, field, uavs, planner, drop_nan)


# variants computed from the main study itself: (name, hypothesis, what stands in the --set column, view)
ANALYTIC_VARIANTS = [
    ("over-uavs",
     "The deviation-ratio CDFs (Fig. 4.2, 4.5), their 99th percentiles and the maxima of Fig. 4.9 are "
     "over every UAV of the 100 runs (4.1 a defines the ratio for one UAV's path), not over each run's mean.",
     "analytic: uavs.csv's ratio of each UAV that completed", OverUavs),
]


GAP_TOL = {"prob": PROB_TOL, "rel": REL_TOL, "count": COUNT_TOL, "cdf": PROB_TOL}   # a move smaller is noise


def gap_num(gap):
    kind, g = gap
    if kind == "rel":
        return f"{g:+.0%}"
    if kind == "count":
        return f"{g:+.0f} UAV" + ("" if abs(round(g)) == 1 else "s")
    return f"{g:+.2f}"


def gap_text(a, b=None):
    """How far a verdict is from the thesis ("off by 65%"), or how a variant moved it ("off by 65% → 56%")."""
    label = "aggressive − conservative CDF" if a[0] == "cdf" else "off by"
    return f"{label} {gap_num(a)}" + (f" → {gap_num(b)}" if b is not None else "")


def measured(v):
    return v.ours + (f" (difference {v.diff})" if v.diff else "")


def read_variants(study):
    """The variant studies of DIR/ablation/*/ (in folder order), then the analytic variants.

    Returns (variants, problems), or (None, []) when DIR/ablation holds no variant.json at all.
    Each variant is a dict: name, hypothesis, sets (the --set text), folder, study. `problems` are
    the lines for folders left out (no or a malformed variant.json, a study that cannot be read)
    and for variants that can be read but are unfinished or flew another grid."""
    root = os.path.join(study.dir, ABLATION_DIR)
    folders = sorted(n for n in os.listdir(root) if os.path.isdir(os.path.join(root, n))) if os.path.isdir(root) else []
    if not any(os.path.exists(os.path.join(root, n, "variant.json")) for n in folders):
        return None, []
    variants, problems = [], []
    for name in folders:
        vd, rel = os.path.join(root, name), f"{ABLATION_DIR}/{name}"
        path = os.path.join(vd, "variant.json")
        if not os.path.exists(path):
            problems.append(f"`{rel}/` has no variant.json: left out.")
            continue
        try:
            with open(path, encoding="utf-8") as f:
                spec = json.load(f)
            if not isinstance(spec, dict):
                raise ValueError("the top level must be an object")
            sets = spec.get("sets", [])
            if not isinstance(sets, list) or not all(isinstance(x, str) for x in sets):
                raise ValueError("`sets` must be a list of strings")
            hyp = spec.get("hypothesis", "")
            if not isinstance(hyp, str):
                raise ValueError("`hypothesis` must be a string")
        except (OSError, ValueError) as e:
            problems.append(f"`{rel}/variant.json` could not be read ({str(e).replace(vd + os.sep, '')}): left out.")
            continue
        vname = str(spec.get("name") or name)
        try:
            vs = Study(vd)
        except Exception as e:  # noqa: BLE001 -- a broken variant must not stop the main report
            why = str(e).replace(vd + os.sep, "")
            problems.append(f"`{vname}` (`{rel}/`): its study could not be read ({why}): left out; "
                            f"`scripts/ablation.sh DIR {name}` flies it (again).")
            continue
        problems += [f"`{vname}`: {w}" for w in vs.warnings]
        ms = study.settings
        other = [k for k in GRID_KEYS if k in ms and vs.settings.get(k) != ms[k]]
        if other:
            problems.append(f"`{vname}` flew another grid than the main study ("
                            + "; ".join(f"{k} {setting_text(vs.settings.get(k))} vs {setting_text(ms[k])}" for k in other)
                            + "); its verdicts are given all the same.")
        # every parameter but those of its --set as the main study ran it (else it is stale)
        if "params" in ms and "params" in vs.settings:
            mp = {**(ms.get("params") or {}), **(ms.get("planner_params") or {})}
            vp = {**(vs.settings.get("params") or {}), **(vs.settings.get("planner_params") or {})}
            own = {x.split("=", 1)[0] for x in sets}
            stale = [k for k in sorted(set(mp) | set(vp)) if k not in own and str(mp.get(k)) != str(vp.get(k))]
            if stale:
                problems.append(f"`{vname}` ran with other parameters than the main study and its --set ("
                                + "; ".join(f"`{k}` {vp.get(k, 'unset')} vs {mp.get(k, 'unset')}" for k in stale)
                                + "): a variant flown before the main study changed? Its verdicts are given all the same.")
        variants.append(dict(name=vname, hypothesis=hyp or "(variant.json gives none)",
                             sets=" ".join(f"`--set {x}`" for x in sets) or "(no --set)",
                             folder=f"`{rel}/`, {vs.n_runs} runs", study=vs))
    for name, hyp, sets, view in ANALYTIC_VARIANTS:
        variants.append(dict(name=name, hypothesis=hyp, sets=sets, folder="the main study's runs",
                             study=view(study)))
    return variants, problems


def ablation_result(main, var):
    """(kind, text) of a statement that differs in the main study, under a variant. kind is
    matches; crosses (the variant is off on the other side of the thesis's value); closer or
    farther (by more than the rule's tolerance); about (moved less than that); same (no change
    at the precision shown); differs (no distance to compare); or none (not evaluated)."""
    if var.status == "MATCHES":
        return "matches", "**matches**"
    if var.status != "DIFFERS":
        return "none", f"cannot say: {var.note}"
    if main.gap is None or var.gap is None or main.gap[0] != var.gap[0]:
        return "differs", "still differs"
    kind, m, x = main.gap[0], main.gap[1], var.gap[1]
    if gap_num(main.gap) == gap_num(var.gap):
        return "same", f"still differs, no change ({gap_text(main.gap)})"
    if kind != "cdf" and m * x < 0:
        return "crosses", f"still differs, on the other side ({gap_text(main.gap, var.gap)})"
    moved = abs(m) - abs(x)
    if abs(moved) <= GAP_TOL[kind]:
        return "about", f"still differs, about the same ({gap_text(main.gap, var.gap)})"
    kind = "closer" if moved > 0 else "farther"
    return kind, f"still differs, {kind} ({gap_text(main.gap, var.gap)})"


def ablation_section(study, results):
    """The section "Ablations of the differences", or [] when DIR/ablation holds no variant.
    Every statement that differs in the main study is evaluated, by the same Evaluator, on each
    variant's study; returns (lines, {claim id: conclusion kind}) for the log."""
    variants, problems = read_variants(study)
    if variants is None:
        return [], {}
    L = ["### Ablations of the differences", "",
         "Each variant flies the main study's grid (the same seed, scenarios, fields, UAV counts and "
         "planners) with one model choice changed (`scripts/ablation.sh`; `over-uavs` is computed "
         "from the main study's own UAV rows). Every statement that differs above is evaluated on "
         "each variant by the same rules. Result: **matches** when the variant's verdict matches. "
         "Else it still differs, and its distance from the thesis (\"off by\": probabilities "
         "absolute, quantiles, maxima and ratios relative, the worst run in UAVs; for the order at "
         "200 conflicts, the aggressive CDF minus the conservative one, which matches once below 0) "
         "is compared with the main study's: **closer** or **farther** when it moved by more than "
         "the statement's tolerance, **about the same** when by less, **no change** when not at "
         "the precision shown, and **on the other side** when the variant went past the thesis's "
         "value. A variant that makes a "
         "statement match explains it only if the model choice is what the thesis did, and a 99th "
         "percentile or maximum of 100 runs rests on one or two of them, so a variant can move it "
         "within the tolerance by chance; what each variant does to the statements that matched is "
         "listed after the conclusions.", ""]
    if not variants:
        L += ["No variant could be read:", ""] + [f"- {p}" for p in problems] + [""]
        return L, {}
    ev_main = {c.get("id"): v for c, v in results}
    for var in variants:
        ev = Evaluator(var["study"])
        var["verdicts"] = {c.get("id"): ev.evaluate(c) for c, _ in results}
    diffs = [(c, v) for c, v in results if v.status == "DIFFERS"]
    rows, outcome, conclusions = [], {}, []
    for c, mv in diffs:
        cid = c.get("id", "?")
        found = {}
        for var in variants:
            vv = var["verdicts"][cid]
            kind, text = ablation_result(mv, vv)
            found.setdefault(kind, []).append((var["name"], vv))
            rows.append((f"`{cid}`", mv.thesis, measured(mv), var["hypothesis"],
                         f"`{var['name']}`: {var['sets']}", measured(vv), text))
        moves = lambda k: ", ".join(f"`{n}` ({gap_text(mv.gap, vv.gap)})" for n, vv in found[k])  # noqa: E731
        if found.get("matches"):
            outcome[cid] = "explained"
            line = "explained by " + ", ".join(f"`{n}`" for n, _ in found["matches"]) + "."
        elif found.get("closer") or found.get("crosses"):
            outcome[cid] = "partly"
            parts = ([f"moves closer with {moves('closer')}"] if found.get("closer") else []) + (
                [f"goes past the thesis's value with {moves('crosses')}, so a weaker form of it may match"]
                if found.get("crosses") else [])
            line = "partly: " + "; ".join(parts) + "; no variant tried makes it match."
        else:
            outcome[cid] = "unexplained"
            line = "unexplained: no variant tried moves it to match"
            line += (" or closer by more than the tolerance." if any(found.get(k) for k in ("about", "farther", "same"))
                     else ".")
        if mv.gap and mv.gap[0] != "cdf" and abs(mv.gap[1]) <= 2 * GAP_TOL[mv.gap[0]]:
            tol = gap_num((mv.gap[0], GAP_TOL[mv.gap[0]])).lstrip("+")
            line += (f" The main study is off by {gap_num(mv.gap)} against a tolerance of ±{tol}, "
                     "so a small move, noise included, takes it across.")
        conclusions.append(f"- `{cid}`: {line}")
    if diffs:
        L += [md_table(["statement", "thesis", "this study", "hypothesis", "variant", "the variant measures", "result"],
                       rows), "", "Per statement:", ""] + conclusions + [""]
    else:
        L += ["The main study differs from no statement of the thesis, so there is nothing to explain.", ""]
    L += ["Variants, and the statements that match in the main study but not under the variant:", ""]
    for var in variants:
        broken = [cid for cid, mv in ev_main.items()
                  if mv.status == "MATCHES" and var["verdicts"][cid].status != "MATCHES"]
        fixed = [cid for cid, mv in ev_main.items()
                 if mv.status == "DIFFERS" and var["verdicts"][cid].status == "MATCHES"]
        L.append(f"- `{var['name']}` ({var['folder']}; {var['sets']}): makes "
                 + (", ".join(f"`{x}`" for x in fixed) or "no differing statement") + " match; "
                 + ("no longer matches: " + ", ".join(f"`{x}`" for x in broken) if broken
                    else "every statement that matched still matches") + ".")
    L.append("")
    if problems:
        L += ["Variants missing, unreadable or incomplete:", ""] + [f"- {p}" for p in problems] + [""]
    return L, outcome


# --------------------------------------------------------------------------------------------
# the planner comparison (`uavca study --preset compare`; thesis 4.6, Fig. 4.11-4.13)

REFERENCE = "astar-conservative"   # the paired reference: the planner the thesis sets against [17]
HOLT = {"MILP": "milp", "APF": "apf", "DSAS": "dsas"}   # the algorithms of Holt [17] -> planner name
LOW_DENSITY_FIELD = 1000.0    # thesis 4.6's "field with lower density" (Fig. 4.12)
HIGH_DENSITY_FIELD = 500.0    # Fig. 4.11
THESIS_DENSE_UAVS = 16        # "16 UAVs" and "larger than 16" in thesis 4.6
HIGH_SURVIVAL = 0.90          # thesis 4.6: "larger than 90 %"
GREAT_DROP = 0.10             # our reading of "drops greatly": 0.10 of survival rate or more
PLAN_TAIL_Q = 0.99            # the tail over runs of each run's p99 planning time
COMPARE_METRICS = [
    # column, label, decimals
    ("survival_rate", "survival rate", 3),
    ("conflicts", "conflicts per run", 1),
    ("deviation_ratio_mean", "deviation ratio", 3),
]


def is_comparison(study):
    """A comparison study: the compare preset, or any planner beyond the thesis's three."""
    return (study.settings.get("preset") == "compare"
            or any(p not in THESIS_PLANNERS for p in study.planners))


def with_ci(m, lo, hi, dec, sign=False):
    """`mean [lo, hi]`, with a sign on each number for differences."""
    if not math.isfinite(m):
        return "n/a"

    def f(v):
        if not math.isfinite(v):
            return "n/a"
        return f"{v:+.{dec}f}" if sign else f"{v:.{dec}f}"
    return f"{f(m)} [{f(lo)}, {f(hi)}]"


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


# ---- figures of the comparison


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


# ---- sections of the comparison


def figure_md(title, name, caption):
    return [f"#### {title}", "", f"![{caption}](figures/{name}.png)", "",
            f"*{caption}.* [SVG](figures/{name}.svg)", ""]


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


# ---- thesis 4.6's statements about MILP, APF and DSAS


def holt_planner(study, name):
    """The planner of this study standing for one of Holt's algorithms: the exact name, else the
    first planner whose name contains it."""
    key = HOLT[name]
    if key in study.planners:
        return key
    return next((p for p in study.planners if key in p.lower()), None)


def above(cmp, field, n, pa, pb, strict=True):
    """Whether pa's survival is above pb's: agrees when the means are in that order, differs when
    the paired interval lies wholly on the other side, otherwise "cannot say"."""
    k, m, lo, hi = cmp.diff("survival_rate", field, n, pa, pb)
    if not k:
        return "cannot say", "no common scenarios"
    txt = f"{m:+.3f} [{lo:+.3f}, {hi:+.3f}]"
    if m > 0 or (m == 0 and not strict):
        return "agrees", txt + (" (significant)" if lo > 0 else " (within the interval)")
    if hi < 0:
        return "differs", txt
    return "cannot say", txt + " (within the interval)"


def combine(verdicts):
    if any(v == "differs" for v in verdicts):
        return "differs"
    if verdicts and all(v == "agrees" for v in verdicts):
        return "agrees"
    return "cannot say"


def thesis46_lines(cmp):
    L = ["### Against the thesis's section 4.6", "",
         "Section 4.6 of the thesis compares its conservative A\\* with Holt's MILP, APF and DSAS (\"A\\*\" in "
         "Fig. 4.11 and 4.12), whose numbers come from Holt's own simulator. Each statement is checked on this "
         "study's planners of those names. Rules: an order (A above B) **agrees** when the mean survival rates "
         "are in that order, **differs** when the paired 95 % interval of A − B lies wholly below 0, and is "
         "*cannot say* when A is below B within the interval; a level (above 90 %) agrees when every mean is "
         "above it and differs when an interval lies wholly below it; \"drops greatly\" is read as a loss of "
         f"at least {GREAT_DROP:g} survival rate. A statement agrees when all its parts agree and differs when "
         "any part differs.", ""]
    rows = []
    for fn in (s46_milp, s46_apf_low, s46_apf_drop, s46_dsas):
        thesis, ours, verdict, rule = fn(cmp)
        rows.append((thesis, ours, {"agrees": "**agrees**", "differs": "**differs**"}.get(verdict, verdict), rule))
    L += [md_table(["thesis (sec. 4.6)", "this study", "verdict", "rule / note"], rows), ""]
    na = sum(1 for r in rows if r[2] == "**agrees**")
    nd = sum(1 for r in rows if r[2] == "**differs**")
    nc = len(rows) - na - nd
    L += [f"Of these {len(rows)} statements, {na} {'agrees' if na == 1 else 'agree'} with this study, {nd} "
          f"{'differs' if nd == 1 else 'differ'} and {nc} cannot be decided from it. A difference says how "
          "this project's implementations behave on its scenarios, not that Holt's figures are wrong: the planners, the simulator and the crash rule are "
          "not his.", ""]
    return L


def s46_milp(cmp):
    study = cmp.s
    field, n = HIGH_DENSITY_FIELD, THESIS_DENSE_UAVS
    thesis = (f"With {n} UAVs in the {ffield(field)} m field MILP has the best survival of Holt's results "
              "(Fig. 4.11), and the conservative A\\* is slightly above it")
    milp = holt_planner(study, "MILP")
    missing = [x for x, ok in (("a MILP planner", milp), (f"`{REFERENCE}`", REFERENCE in study.planners),
                               (f"{n} UAVs in the {ffield(field)} m field", (field, n) in cmp.configs)) if not ok]
    if missing or not cmp.ran(field, n, milp) or not cmp.ran(field, n, REFERENCE):
        return thesis, "—", "cannot say", "the study lacks " + (", ".join(missing) or "those runs")
    rivals = [p for p in (holt_planner(study, "APF"), holt_planner(study, "DSAS")) if p and cmp.ran(field, n, p)]
    sv = lambda p: fnum(cmp.mean("survival_rate", field, n, p), 3)  # noqa: E731
    parts, notes = [], []
    for r in rivals:
        v, txt = above(cmp, field, n, milp, r, strict=False)
        parts.append(v)
        notes.append(f"`{milp}` − `{r}` {txt}: {v}")
    v, txt = above(cmp, field, n, REFERENCE, milp)
    parts.append(v)
    notes.append(f"`{REFERENCE}` − `{milp}` {txt}: {v}")
    ours = ", ".join(f"`{p}` {sv(p)}" for p in [REFERENCE, milp] + rivals)
    others = [p for p in study.planners if p not in [REFERENCE, milp] + rivals and cmp.ran(field, n, p)]
    best = cmp.best(field, n)[0]
    note = "; ".join(notes) + (f"; the best of all this study's planners there is `{best}`" if others else "")
    return thesis, ours, combine(parts), note


def s46_apf_low(cmp):
    study = cmp.s
    field = LOW_DENSITY_FIELD
    thesis = ("APF has the highest survival rate in the field with lower density "
              f"(the {ffield(field)} m field, Fig. 4.12)")
    apf = holt_planner(study, "APF")
    counts = [n for f, n in cmp.configs if f == field]
    if not apf or not counts:
        why = "an APF planner" if not apf else f"the {ffield(field)} m field"
        return thesis, "—", "cannot say", "the study lacks " + why
    rivals = [p for p in (holt_planner(study, "MILP"), holt_planner(study, "DSAS"), REFERENCE) if p and p != apf]
    parts, ours, notes = [], [], []
    for n in counts:
        if not cmp.ran(field, n, apf):
            continue
        vs = []
        for r in rivals:
            if cmp.ran(field, n, r):
                v, txt = above(cmp, field, n, apf, r, strict=False)
                vs.append(v)
                if v != "agrees":
                    notes.append(f"{n} UAVs: `{apf}` − `{r}` {txt}")
        parts += vs
        ours.append(f"{n}: {fnum(cmp.mean('survival_rate', field, n, apf), 3)} ({combine(vs)})")
        leader = cmp.best(field, n)[0]
        if leader not in [apf] + rivals:
            k, m, lo, hi = cmp.diff("survival_rate", field, n, leader, apf)
            if k and lo > 0:
                notes.append(f"{n} UAVs: `{leader}`, not one of the thesis's planners, is significantly above APF")
    rule = (f"APF against {', '.join(f'`{r}`' for r in rivals)} (the planners of Fig. 4.12) at each UAV count; "
            + ("; ".join(notes) if notes else "APF's mean is the highest at every count"))
    return thesis, f"`{apf}` by UAV count: " + "; ".join(ours), combine(parts), rule


def s46_apf_drop(cmp):
    study = cmp.s
    field, n0 = HIGH_DENSITY_FIELD, THESIS_DENSE_UAVS
    thesis = f"APF's survival rate drops greatly in the {ffield(field)} m field with more than {n0} UAVs"
    apf = holt_planner(study, "APF")
    big = [n for f, n in cmp.configs if f == field and n > n0]
    if not apf or not big or not cmp.ran(field, n0, apf):
        why = ("an APF planner" if not apf else f"runs with more than {n0} UAVs in the {ffield(field)} m field"
               if not big else f"APF runs with {n0} UAVs in the {ffield(field)} m field")
        return thesis, "—", "cannot say", "the study lacks " + why
    parts, ours, notes = [], [], []
    base = study.values("survival_rate", field, n0, apf)
    for n in big:
        v = study.values("survival_rate", field, n, apf)
        if not len(v):
            continue
        drop = mean(base) - mean(v)
        lo, hi = bootstrap_diff_ci(base, v, f"s46|drop|{field}|{n0}|{n}|{apf}")
        verdict = ("agrees" if drop >= GREAT_DROP and lo > 0 else "differs" if hi < GREAT_DROP else "cannot say")
        parts.append(verdict)
        ours.append(f"{n0} → {n} UAVs: {mean(base):.3f} → {mean(v):.3f}, drop {drop:+.3f} [{lo:+.3f}, {hi:+.3f}]")
        if REFERENCE in study.planners and cmp.ran(field, n, REFERENCE) and cmp.ran(field, n0, REFERENCE):
            rd = cmp.mean("survival_rate", field, n0, REFERENCE) - cmp.mean("survival_rate", field, n, REFERENCE)
            notes.append(f"`{REFERENCE}` drops {rd:+.3f} over the same step")
    rule = (f"agrees when the mean drop is at least {GREAT_DROP:g} and its 95 % bootstrap interval (runs of the "
            f"two UAV counts resampled independently) excludes 0; differs when the whole interval is below "
            f"{GREAT_DROP:g}" + ("; " + "; ".join(notes) if notes else ""))
    return thesis, f"`{apf}`: " + "; ".join(ours), combine(parts), rule


def s46_dsas(cmp):
    study = cmp.s
    field = LOW_DENSITY_FIELD
    thesis = (f"DSAS (\"A\\*\" in Fig. 4.12) survives above {HIGH_SURVIVAL:.0%} in the {ffield(field)} m field, "
              "similar to the thesis's heuristics")
    dsas = holt_planner(study, "DSAS")
    counts = [n for f, n in cmp.configs if f == field and dsas and cmp.ran(field, n, dsas)]
    if not dsas or not counts:
        why = "a DSAS planner" if not dsas else f"DSAS runs in the {ffield(field)} m field"
        return thesis, "—", "cannot say", "the study lacks " + why
    parts, ours, notes = [], [], []
    heur = [p for p in HEURISTIC_PLANNER.values() if p in study.planners]
    for n in counts:
        m, lo, hi = cmp.ci("survival_rate", field, n, dsas)
        parts.append("agrees" if m > HIGH_SURVIVAL else "differs" if hi < HIGH_SURVIVAL else "cannot say")
        ours.append(f"{n}: {with_ci(m, lo, hi, 3)}")
        for h in heur:
            if not cmp.ran(field, n, h):
                continue
            k, d, a, b = cmp.diff("survival_rate", field, n, dsas, h)
            similar = k and (abs(d) <= PROB_TOL or a <= 0 <= b)
            parts.append("agrees" if similar else "differs")
            if not similar:
                notes.append(f"{n} UAVs: `{dsas}` − `{h}` {d:+.3f} [{a:+.3f}, {b:+.3f}], not similar")
    if not heur:
        notes.append("the study ran neither thesis heuristic, so the similarity is not checked")
    elif not notes:
        notes.append("similar to " + " and ".join(f"`{h}`" for h in heur) + " at every UAV count")
    rule = (f"every mean above {HIGH_SURVIVAL:g}; similar to a heuristic means a paired difference within "
            f"±{PROB_TOL} or an interval that includes 0" + ("; " + "; ".join(notes) if notes else ""))
    return thesis, f"`{dsas}` by UAV count: " + "; ".join(ours), combine(parts), rule


# --------------------------------------------------------------------------------------------
# cooperation: survival of the cooperative and the non-cooperative UAVs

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


def build_report(study, figures, trace_info, claims_path, tables, comparison=None, cooperation=None):
    """report.md's text and the thesis statements' verdicts. `tables` is tables_section's result;
    `comparison` the lines of comparison_section for a comparison study (else None), `cooperation`
    those of cooperation_section for a study with non-cooperative UAVs (else None)."""
    L = ["# uavca study report", "",
         f"Generated by `report/make_report.py` from `{study.dir}`. The figures "
         "redraw the thesis's chapter 4 (Fig. 4.1-4.10, 4.13) from this study's runs; every "
         "figure shows the baseline `none` (straight flight, no avoidance) beside the planners."
         + (" The section *Planner comparison* compares the planners as the thesis's section 4.6 "
            "does (Fig. 4.11-4.13)." if comparison else "")
         + (" The section *Cooperation* compares the survival of the cooperative and the non-cooperative "
            "UAVs." if cooperation else ""), ""]
    L += config_section(study) + [""]
    L += ["## Figures", ""]
    for title, name, caption in figures:
        L += [f"### {title}", "", f"![{caption}](figures/{name}.png)", "",
              f"*{caption}.* [SVG](figures/{name}.svg)", ""]
    if trace_info:
        L += [trace_info, ""]
    if comparison:
        L += comparison
    if cooperation:
        L += cooperation
    tl, stats = tables
    bl, worse, better = baseline_section(study)
    cl, results = claims_section(study, claims_path)
    al, outcome = ablation_section(study, results)
    L += tl + bl + cl + discussion(study, results, worse, better, stats) + [""] + al
    return "\n".join(L), results, outcome


def build_index(d, figures, results):
    """DIR/index.html: the figures, and links to replays of each configuration's worst runs
    (DIR/replays.json, written by `uavca study`). Plain HTML, relative links, no script."""
    import html as H
    replays = []
    path = os.path.join(d, "replays.json")
    if os.path.isfile(path):
        try:
            with open(path, encoding="utf-8") as f:
                replays = json.load(f)
        except (OSError, ValueError):
            replays = []
    nm = sum(1 for _, v in results if v.status == "MATCHES")
    nd = sum(1 for _, v in results if v.status == "DIFFERS")
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           "<title>uavca study</title>",
           "<style>body{font-family:system-ui,sans-serif;margin:24px;color:#1c2430;background:#f7f8fa}"
           "h1{font-size:22px}h2{font-size:17px;margin-top:28px}table{border-collapse:collapse}"
           "td,th{border:1px solid #dbe1e8;padding:4px 10px;font-size:13px;text-align:left}"
           "th{background:#eef1f5}figure{margin:16px 0}img{max-width:100%;border:1px solid #dbe1e8;"
           "background:white}figcaption{font-size:13px;color:#66707f}</style></head><body>",
           "<h1>uavca study</h1>",
           f'<p><a href="report.md">report.md</a>: the tables and the thesis\'s statements '
           f"({nm} match, {nd} differ). Data: <a href=\"runs.csv\">runs.csv</a>, "
           f'<a href="uavs.csv">uavs.csv</a>.</p>']
    out.append("<h2>Replays of the worst runs</h2>")
    if replays:
        out.append('<table id="replays"><tr><th>field</th><th>UAVs</th><th>planner</th>'
                   "<th>scenario</th><th>why</th><th>replay</th></tr>")
        for r in replays:
            out.append("<tr><td>{} m</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                       '<td><a class="replay" href="{}">{}</a></td></tr>'.format(
                           H.escape(ffield(r.get("field_m", 0))), H.escape(str(r.get("uavs", ""))),
                           H.escape(str(r.get("planner", ""))), H.escape(str(r.get("scenario", ""))),
                           H.escape(str(r.get("why", ""))), H.escape(str(r.get("file", ""))),
                           H.escape(str(r.get("run_id", "")))))
        out.append("</table>")
    else:
        out.append("<p>No replays: this folder has no replays.json (a merged store has none; "
                   "<code>uavca simulate ... --html</code> writes one for any run).</p>")
    out.append("<h2>Figures</h2>")
    for title, name, caption in figures:
        out.append(f'<figure><img src="figures/{H.escape(name)}.png" alt="{H.escape(title)}">'
                   f"<figcaption>{H.escape(title)}: {H.escape(caption)}</figcaption></figure>")
    out.append("</body></html>")
    atomic_write_text(os.path.join(d, "index.html"), "\n".join(out) + "\n")


def main(argv=None):
    global QUIET
    ap = argparse.ArgumentParser(description="Figures and report.md of a uavca study directory.")
    ap.add_argument("dir", help="study directory with runs.csv, uavs.csv and study.json")
    ap.add_argument("--claims", help="thesis-figures.json (default: looked for near the repository)")
    ap.add_argument("--quiet", action="store_true", help="print nothing but errors")
    a = ap.parse_args(argv)
    QUIET = a.quiet
    t0 = time.monotonic()
    d = a.dir
    try:
        if not os.path.isdir(d):
            raise InputError(f"{d}: no such directory")
        study = Study(d)
        if a.claims and not os.path.isfile(a.claims):
            raise InputError(f"{a.claims}: no such file (--claims)")
    except InputError as e:
        print(f"make_report: {e}", file=sys.stderr)
        return 2

    figdir = os.path.join(d, "figures")
    os.makedirs(figdir, exist_ok=True)
    plt.rcParams.update({"svg.hashsalt": "uavca", "font.size": 9, "axes.titlesize": 10})

    figures = []
    for field in study.fields:
        for metric, stem, xlabel, title, pair in CDF_SPECS:
            name = fig_cdf(study, figdir, metric, stem, xlabel.format(D=conflict_distance(study), S=param_text(study, 'step_s', '1')), title, field)
            tf = thesis_fig(study, field, pair)
            figures.append((f"{title}, {ffield(field)} m field" + (f" (thesis Fig. {tf})" if tf else ""), name,
                            f"{title} per run, one curve per UAV count, one panel per planner, "
                            f"{ffield(field)} m field"))
    for metric, stem, ylabel, title, tf in VS_SPECS:
        name = fig_vs_uavs(study, figdir, metric, stem, ylabel, title)
        figures.append((f"{title} (thesis Fig. {tf})", name,
                        f"{title}: mean per run with min-max bars, every planner, each field"))
    comparing = is_comparison(study)
    name = fig_survival(study, figdir)
    figures.append(("Survival rate (thesis Fig. 4.11-4.13)" if comparing else "Survival rate (thesis Fig. 4.13)", name,
                    "Mean survival rate per planner, UAV count and field, with 95 % bootstrap intervals"))

    trace_info = ""
    path, note = choose_trace(study)
    if path is None:
        trace_info = f"Fig. 4.10 (trajectories of one run) is not drawn: {note}."
    else:
        try:
            trace = load_trace(path)
            rel = os.path.relpath(path, d)
            name, ca = fig_trajectories(trace, figdir, rel)
            m = trace.get("metrics") or {}
            cap = (f"Trajectories of `{rel}` ({trace.get('planner', '?')}, {len(trace['uavs'])} UAVs): paths, "
                   f"starts, waypoints, {len(m.get('crash_events') or [])} crash(es) (X) and the closest approach")
            figures.append(("Trajectories of one run (thesis Fig. 4.10)", name, cap))
            if note:
                trace_info = f"Note on Fig. 4.10: {note}"
        except (OSError, ValueError, KeyError, TypeError, IndexError) as e:
            trace_info = f"Fig. 4.10 (trajectories of one run) is not drawn: `{os.path.relpath(path, d)}` could not be read ({e})."

    tables = tables_section(study)
    comparison, compare_figures = None, []
    if comparing:
        comparison, compare_figures, _ = comparison_section(study, figdir, tables[1])
        figures_all = figures + compare_figures
    else:
        figures_all = figures
    cooperation = None
    if study.n_noncoop:
        cooperation, coop_figures = cooperation_section(study, figdir)
        figures_all = figures_all + coop_figures

    # figures of an earlier report that this one did not draw again (e.g. a field no longer in the runs)
    made = {n for _, n, _ in figures_all}
    for f in sorted(os.listdir(figdir)):
        stem, ext = os.path.splitext(f)
        if ext in (".png", ".svg") and stem not in made and re.match(
                r"^(cdf_(conflicts|deviation_ratio|crashed_uavs)_.+m|vs_uavs_.+|survival_rate|trajectories|"
                r"compare_(conflicts|deviation_ratio|plan_time|paired)|cooperation_survival)$", stem):
            os.unlink(os.path.join(figdir, f))

    claims_path = find_claims(a.claims, d)
    text, results, outcome = build_report(study, figures, trace_info, claims_path, tables, comparison, cooperation)
    atomic_write_text(os.path.join(d, "report.md"), text)
    build_index(d, figures_all, results)
    nm = sum(1 for _, v in results if v.status == "MATCHES")
    nd = sum(1 for _, v in results if v.status == "DIFFERS")
    log(f"make_report: {len(figures_all)} figures (PNG and SVG) in {figdir}, report in "
        f"{os.path.join(d, 'report.md')}; thesis statements: {nm} match, {nd} differ, "
        f"{len(results) - nm - nd} not evaluated"
        + (f"; ablations: {sum(1 for k in outcome.values() if k == 'explained')} of {len(outcome)} differences "
           f"explained, {sum(1 for k in outcome.values() if k == 'partly')} partly" if outcome else "")
        + f"; {time.monotonic() - t0:.1f} s")
    for w in study.warnings:
        log(f"make_report: warning: {w}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
