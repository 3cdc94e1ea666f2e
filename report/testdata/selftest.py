#!/usr/bin/python3
"""Self-test of report/make_report.py on synthetic data (no simulator needed).

    /usr/bin/python3 report/testdata/selftest.py

Builds a fake study (2 fields x 2 UAV counts x 3 planners x 5 scenarios, with a trace), runs the
report twice and checks: exit status 0, every expected figure is a real PNG and SVG, report.md
links them and has its sections, the two outputs are byte-identical, and bad input (a malformed
runs.csv, a folder without columns.json) exits 2 without writing a report. Then the same for a fake comparison study (`--preset compare`: 8
planners x 5 UAV counts x 2 fields x 3 scenarios), whose report must also have the comparison's
sections and figures, and whose index.html must show them. Both have the old uavs.csv without the
column `cooperative`: their reports must say that all UAVs cooperated and have no section
"Cooperation".

Non-cooperative UAVs: a fake comparison study of all thirteen planners with
`noncooperative_fraction` 0.5 must have the section "Cooperation" and its figure (and the new
planners in the comparison), deterministically; and a study written here by hand (4 UAVs, 2
scenarios, every second UAV non-cooperative) must give the survival shares and intervals worked
out below. The same hand study with uavs.csv's `cooperative` column removed (an old study) and with
it all 1 must report that all UAVs cooperated.

Ablations: a fake study whose 16-UAV, 500 m runs are rewritten so that three statements differ by
hand-worked amounts, with variant folders under ablation/ (one that makes a statement match, one
that moves two closer without a match and flew another seed, one whose study is malformed, one
with a malformed variant.json, one without variant.json), must get the section "Ablations of the
differences" with the verdicts, conclusions and warnings worked out in check_ablations.

Prints "selftest: ok" and exits 0, or names the failure and exits 1.
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "make_report.py")
PY = "/usr/bin/python3"
FIGS = ["cdf_conflicts_500m", "cdf_deviation_ratio_500m", "cdf_crashed_uavs_500m",
        "cdf_conflicts_1000m", "cdf_deviation_ratio_1000m", "cdf_crashed_uavs_1000m",
        "vs_uavs_conflicts", "vs_uavs_crashed_uavs", "vs_uavs_deviation_ratio",
        "survival_rate", "trajectories"]
COMPARE_FIGS = FIGS + ["compare_conflicts", "compare_deviation_ratio", "compare_plan_time", "compare_paired"]
ALL_PLANNERS = ("none,astar-conservative,astar-aggressive,astar-adaptive,milp,apf,force-field,dsas,"
                "orca,pca,mdp,sipp,cooperative")
NONCOOP_FIGS = ["cdf_conflicts_500m", "cdf_crashed_uavs_500m", "vs_uavs_crashed_uavs", "survival_rate",
                "compare_conflicts", "compare_paired", "cooperation_survival"]
NONCOOP_SECTIONS = ["## Planner comparison", "## Cooperation", "### 500 m × 500 m field",
                    "](figures/cooperation_survival.png)", "](figures/cooperation_survival.svg)",
                    "survival of cooperative [95 % CI]", "survival of non-cooperative [95 % CI]",
                    "`noncooperative_fraction` is 0.5", "nobody avoids",
                    "UAV rows are non-cooperative"] + [f"| `{p}` " for p in ALL_PLANNERS.split(",")]
ALL_COOPERATED = "All UAVs of this study cooperated"
NONCOOP_HINT = "`uavca study --preset compare --set noncooperative_fraction=0.5 --out results-noncoop`"
COMPARE_SECTIONS = ["## Planner comparison", "### Survival rate", "### Conflicts and deviation ratio",
                    "### Planning time per decision", "### Each planner against `astar-conservative`",
                    "### Discussion of the comparison", "### Against the thesis's section 4.6",
                    "| 32 |", "`force-field`", "`dsas`"]


def fail(msg):
    print(f"selftest: FAILED: {msg}", file=sys.stderr)
    sys.exit(1)


def run(d):
    return subprocess.run([PY, SCRIPT, d, "--quiet"], capture_output=True, text=True)


def check_study(tmp, label, fake_args, figs, sections, absent=()):
    """Fake study -> two reports on copies of it: the figures, the sections, byte-identical output.
    Returns the first copy's folder."""
    a = os.path.join(tmp, f"{label}-a")
    subprocess.run([PY, os.path.join(HERE, "make_fake.py"), a] + fake_args, check=True, capture_output=True)
    b = os.path.join(tmp, f"{label}-b")
    shutil.copytree(a, b)
    for d in (a, b):
        r = run(d)
        if r.returncode != 0:
            fail(f"{label}: exit {r.returncode}: {r.stderr}")
    for name in figs:
        for ext, magic in (("png", b"\x89PNG\r\n\x1a\n"), ("svg", b"<?xml")):
            path = os.path.join(a, "figures", f"{name}.{ext}")
            if not os.path.isfile(path):
                fail(f"{label}: missing {path}")
            with open(path, "rb") as f:
                if not f.read(8).startswith(magic):
                    fail(f"{label}: {path} is not a {ext.upper()}")
    with open(os.path.join(a, "report.md"), encoding="utf-8") as f:
        rep = f.read()
    for want in sections:
        if want not in rep:
            fail(f"{label}: report.md lacks {want!r}")
    for unwanted in absent:
        if unwanted in rep:
            fail(f"{label}: report.md has {unwanted!r}")
    with open(os.path.join(a, "index.html"), encoding="utf-8") as f:
        index = f.read()
    for name in figs:
        if f'src="figures/{name}.png"' not in index:
            fail(f"{label}: index.html does not show {name}")
    for name in ["report.md", "index.html"] + [f"figures/{n}.{e}" for n in figs for e in ("png", "svg")]:
        with open(os.path.join(a, name), "rb") as f1, open(os.path.join(b, name), "rb") as f2:
            x, y = f1.read(), f2.read()
        x, y = x.replace(a.encode(), b"DIR"), y.replace(b.encode(), b"DIR")
        if x != y:
            fail(f"{label}: {name} differs between two runs on the same input")
    return a


def write_hand_study(d, coop_column=True, all_cooperative=False):
    """4 UAVs in a 500 m field, scenarios 0 and 1, planners none, astar-conservative and
    cooperative; UAVs 1 and 3 are non-cooperative (noncooperative_fraction 0.5). Crashed UAVs:

        none               s0: u1, u3   coop 2/2, non-coop 0/2     s1: u0, u1   coop 1/2, non-coop 1/2
        astar-conservative s0: -        coop 2/2, non-coop 2/2     s1: u1, u3   coop 2/2, non-coop 0/2
        cooperative        s0: -                                   s1: -
    """
    sys.path.insert(0, HERE)
    import make_fake
    os.makedirs(d)
    crashed = {("none", 0): {1, 3}, ("none", 1): {0, 1}, ("astar-conservative", 1): {1, 3}}
    runs, uavs = [], []
    rid = 0
    for s in (0, 1):
        for p in ("none", "astar-conservative", "cooperative"):
            rid += 1
            cr = crashed.get((p, s), set())
            devs = []
            for u in range(4):
                c = u in cr
                if not c:
                    devs.append(1.0 if p == "none" else 1.1)
                row = [rid, u, f"u{u}", int(c), 10.0 if c else "", 4 - 2 * c, 4, int(not c),
                       "" if c else 41.0, 50.0 if c else 220.0, 200.0, "" if c else devs[-1],
                       0 if p == "none" else 12, 0]
                if coop_column:
                    row.append(1 if all_cooperative or u % 2 == 0 else 0)
                uavs.append(row)
            runs.append([rid, 500.0, 4, s, 1000 + s, p, "distance", len(cr) // 2, len(cr), 3 * len(cr) + 1,
                         (4 - len(cr)) / 4, sum(devs) / len(devs), max(devs),
                         sum(devs) / len(devs), 2.0 if cr else 40.0,
                         4 - len(cr), 41.0, 45.0, 0 if p == "none" else 48, 0.0 if p == "none" else 0.5,
                         0.0 if p == "none" else 2.0, 0.0 if p == "none" else 3.0, 0, 0, 0])
    make_fake.write_tables(d, runs, uavs, coop_column)
    params = {"conflict_distance_m": "30", "tick_s": "0.1"}
    if coop_column and not all_cooperative:
        params["noncooperative_fraction"] = "0.5"
    with open(os.path.join(d, "study.json"), "w") as f:
        json.dump({"seed": "1", "preset": "thesis", "planners": ["none", "astar-conservative", "cooperative"],
                   "uavs": [4], "fields": [500], "scenarios": 2, "params": params}, f, indent=1)


def report_of(d):
    r = run(d)
    if r.returncode != 0:
        fail(f"{d}: exit {r.returncode}: {r.stderr}")
    with open(os.path.join(d, "report.md"), encoding="utf-8") as f:
        return f.read()


def check_hand_studies(tmp):
    # Shares pool the UAVs of the runs; the bootstrap draws the 2 runs with replacement, so it sees
    # (s0, s0), (s1, s1) and a mixed pair (half the draws). none, cooperative: s0 1, s1 1/2, mixed 3/4
    # -> 0.750 [0.500, 1.000]; non-cooperative: 0, 1/2, 1/4 -> 0.250 [0.000, 0.500]; difference:
    # 1, 0, 1/2 -> +0.500 [+0.000, +1.000]. astar-conservative, cooperative: 1 in every run
    # -> 1.000 [1.000, 1.000]; non-cooperative 1, 0, 1/2 -> 0.500 [0.000, 1.000]; difference 0, 1,
    # 1/2 -> +0.500 [+0.000, +1.000]. Planner `cooperative` crashes nothing.
    want = ["| 4 | `none` | 2 | 4 | 0.750 [0.500, 1.000] | 4 | 0.250 [0.000, 0.500] | +0.500 [+0.000, +1.000] |",
            "| 4 | `astar-conservative` | 2 | 4 | 1.000 [1.000, 1.000] | 4 | 0.500 [0.000, 1.000] "
            "| +0.500 [+0.000, +1.000] |",
            "| 4 | `cooperative` | 2 | 4 | 1.000 [1.000, 1.000] | 4 | 1.000 [1.000, 1.000] | +0.000 [+0.000, +0.000] |",
            "12 of the 24 UAV rows are non-cooperative", "## Cooperation", "## Planner comparison",
            "| UAVs | `none` | `astar-conservative` | `cooperative` |",
            "significantly less than the cooperative ones in 0 of 2 configurations"]
    d = os.path.join(tmp, "hand")
    write_hand_study(d)
    rep = report_of(d)
    for w in want:
        if w not in rep:
            fail(f"hand study: report.md lacks {w!r}")
    if ALL_COOPERATED in rep:
        fail("hand study: report.md says all UAVs cooperated")
    if rep.index("## Planner comparison") > rep.index("## Cooperation") or rep.index("## Cooperation") > rep.index("## Tables"):
        fail("hand study: the section Cooperation is not between the planner comparison and the tables")
    for ext in ("png", "svg"):
        if not os.path.isfile(os.path.join(d, "figures", f"cooperation_survival.{ext}")):
            fail(f"hand study: no figures/cooperation_survival.{ext}")
    # the same runs as an old study (no `cooperative` column) and with every UAV cooperative; the
    # old study is written into the folder of the first, whose cooperation figure must go
    for label, kw, why in (("old", dict(coop_column=False), "no `cooperative` column"),
                           ("all-coop", dict(all_cooperative=True), "every row of uavs.csv has `cooperative` = 1")):
        e = os.path.join(tmp, f"hand-{label}")
        write_hand_study(e, **kw)
        if label == "old":
            shutil.copytree(os.path.join(d, "figures"), os.path.join(e, "figures"))
        rep = report_of(e)
        for w in (ALL_COOPERATED, why, NONCOOP_HINT, "| UAVs | `none` | `astar-conservative` | `cooperative` |"):
            if w not in rep:
                fail(f"hand study, {label}: report.md lacks {w!r}")
        for w in ("## Cooperation", "cooperation_survival"):
            if w in rep:
                fail(f"hand study, {label}: report.md has {w!r}")
        if label == "old" and os.path.exists(os.path.join(e, "figures", "cooperation_survival.png")):
            fail("hand study, old: a stale figures/cooperation_survival.png was left")


def rewrite_csv(path, change):
    """Rewrite a CSV in place: change(row) edits each row (a dict of strings)."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        cols, rows = reader.fieldnames, list(reader)
    for r in rows:
        change(r)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, cols, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def dense(r, planner=None):
    return r["field_m"] in ("500", "500.0") and r["uavs"] == "16" and r["planner"] != "none" and (
        planner is None or r["planner"] == planner)


def flatten_dense(d):
    """The 16-UAV, 500 m runs of both heuristics: nobody crashes, every UAV completes with a
    deviation ratio of 1.2, and the conservative heuristic has no conflict. Returns the run ids of
    the aggressive heuristic's runs by scenario."""
    ids = {}

    def run(r):
        if dense(r):
            r.update(crashes="0", crashed_uavs="0", survival_rate="1", deviation_ratio_mean="1.2",
                     deviation_ratio_max="1.2", missions_completed="16")
            if r["planner"] == "astar-conservative":
                r["conflicts"] = "0"
            else:
                ids[int(r["scenario"])] = r["run_id"]
    dense_ids = set()

    def collect(r):
        if dense(r):
            dense_ids.add(r["run_id"])
    rewrite_csv(os.path.join(d, "runs.csv"), lambda r: (collect(r), run(r)))

    def uav(r):
        if r["run_id"] in dense_ids:
            r.update(crashed="0", crash_time_s="", waypoints_reached="4", completed="1",
                     completion_time_s="50", deviation_ratio="1.2")
    rewrite_csv(os.path.join(d, "uavs.csv"), uav)
    return ids


def make_variant(main, d, sets, conflicts=None, crash_run=None, seed=None, deviation=None, params=None):
    """A copy of the main study as ablation variant `d`: the conservative heuristic's 16-UAV,
    500 m runs get conflicts[scenario] conflicts; in run `crash_run` UAVs u0-u9 crash;
    deviation {planner: ratio} sets the runs' deviation ratio (runs.csv only) in 500 m, 16 UAVs;
    params are parameters it ran with besides its --set."""
    shutil.copytree(main, d, ignore=shutil.ignore_patterns("ablation", "figures", "report.md", "index.html"))
    if conflicts is not None:
        def run(r):
            if dense(r, "astar-conservative"):
                r["conflicts"] = str(conflicts[int(r["scenario"])])
        rewrite_csv(os.path.join(d, "runs.csv"), run)
    if deviation is not None:
        def run(r):
            if dense(r) and r["planner"] in deviation:
                r["deviation_ratio_mean"] = r["deviation_ratio_max"] = str(deviation[r["planner"]])
        rewrite_csv(os.path.join(d, "runs.csv"), run)
    if crash_run is not None:
        def run(r):
            if r["run_id"] == crash_run:
                r.update(crashes="5", crashed_uavs="10", survival_rate="0.375", missions_completed="6")
        rewrite_csv(os.path.join(d, "runs.csv"), run)

        def uav(r):
            if r["run_id"] == crash_run and int(r["uav_index"]) < 10:
                r.update(crashed="1", crash_time_s="20", completed="0", completion_time_s="",
                         deviation_ratio="")
        rewrite_csv(os.path.join(d, "uavs.csv"), uav)
    with open(os.path.join(d, "study.json")) as f:
        st = json.load(f)
    if seed is not None:
        st["seed"] = seed
    st["params"].update(x.split("=", 1) for x in sets)      # its own --set, as a study writes them
    st["params"].update(params or {})
    with open(os.path.join(d, "study.json"), "w") as f:
        json.dump(st, f, indent=1)
    with open(os.path.join(d, "variant.json"), "w") as f:
        json.dump({"name": os.path.basename(d), "hypothesis": f"hypothesis of {os.path.basename(d)}",
                   "sets": sets}, f)


def check_ablations(tmp):
    # The main study (written below): in 500 m with 16 UAVs, the conservative heuristic's 5 runs
    # have 0 conflicts, so P(conflicts <= 100) = 1.00 against the thesis's 0.01 (+0.99); no UAV of
    # either heuristic crashes, so the worst run keeps 16 against 3 (+13 UAVs); the aggressive
    # 99th percentiles of the deviation ratio are 1.2, over runs and over UAVs: aggressive against
    # 3.5 (-66 %), conservative against 4.1 (-71 %).
    # Variant `match`: 150 conflicts in every run -> P = 0.00, within 0.05 of 0.01: matches. The
    # aggressive runs' deviation ratio 1.3: off by -63 %, a move of 3 % against a tolerance of 15 %.
    # Variant `closer`: 0, 0, 150, 150, 150 conflicts -> P = 0.40, off by +0.39 instead of +0.99; ten
    # UAVs of the aggressive run of scenario 0 crash -> 6 survivors, off by +3 UAVs instead of +13;
    # the conservative runs' deviation ratio 6.0: off by +46 %, past 4.1; it flew seed 2 and
    # lookahead_s 40 (a stale variant), besides its own min_start_separation_m 0. Neither
    # variant moves the aggressive ratio over UAVs (`over-uavs`).
    main = os.path.join(tmp, "abl")
    subprocess.run([PY, os.path.join(HERE, "make_fake.py"), main, "--scenarios", "5", "--no-trace"],
                   check=True, capture_output=True)
    agg = flatten_dense(main)
    rep = report_of(main)
    if "Ablations of the differences" in rep:
        fail("ablations: a study without ablation/ has the section")
    root = os.path.join(main, "ablation")
    make_variant(main, os.path.join(root, "match"), ["crash_rule=cell"], conflicts=[150] * 5,
                 deviation={"astar-aggressive": 1.3})
    make_variant(main, os.path.join(root, "closer"), ["min_start_separation_m=0"], conflicts=[0, 0, 150, 150, 150],
                 crash_run=agg[0], seed=2, deviation={"astar-conservative": 6.0}, params={"lookahead_s": "40"})
    os.makedirs(os.path.join(root, "broken"))
    with open(os.path.join(root, "broken", "variant.json"), "w") as f:
        json.dump({"name": "broken", "hypothesis": "h", "sets": ["hold_s=0"]}, f)
    with open(os.path.join(root, "broken", "runs.csv"), "w") as f:
        f.write("run_id,planner\n1,none\n")
    shutil.copy(os.path.join(main, "columns.json"), os.path.join(root, "broken"))
    os.makedirs(os.path.join(root, "badjson"))
    with open(os.path.join(root, "badjson", "variant.json"), "w") as f:
        f.write("{")
    os.makedirs(os.path.join(root, "stray"))
    rep = report_of(main)
    first = rep
    want = [
        "| `conf-500-cons-16` | P(conflicts <= 100) = 0.01 | 1.00 (difference +0.99) | hypothesis of match "
        "| `match`: `--set crash_rule=cell` | 0.00 (difference -0.01) | **matches** |",
        "| `conf-500-cons-16` | P(conflicts <= 100) = 0.01 | 1.00 (difference +0.99) | hypothesis of closer "
        "| `closer`: `--set min_start_separation_m=0` | 0.40 (difference +0.39) "
        "| still differs, closer (off by +0.99 → +0.39) |",
        "| `crash-500-16-worst` | survivors in the worst run = 3 | 16 (conservative 16, aggressive 16) "
        "(difference +13 UAVs) | hypothesis of closer | `closer`: `--set min_start_separation_m=0` "
        "| 6 (conservative 16, aggressive 6) (difference +3 UAVs) | still differs, closer (off by +13 UAVs → +3 UAVs) |",
        "| `match`: `--set crash_rule=cell` | 16 (conservative 16, aggressive 16) (difference +13 UAVs) "
        "| still differs, no change (off by +13 UAVs) |",
        "| `dev-500-agg-16-p99` | deviation ratio, 99th percentile = 3.5 | 1.20 (difference -66%) | hypothesis of match "
        "| `match`: `--set crash_rule=cell` | 1.30 (difference -63%) | still differs, about the same (off by -66% → -63%) |",
        "| `closer`: `--set min_start_separation_m=0` | 1.20 (difference -66%) | still differs, no change (off by -66%) |",
        "| `over-uavs`: analytic: uavs.csv's ratio of each UAV that completed | 1.20 (difference -66%) "
        "| still differs, no change (off by -66%) |",
        "| `dev-500-cons-16-p99` | deviation ratio, 99th percentile = 4.1 | 1.20 (difference -71%) | hypothesis of closer "
        "| `closer`: `--set min_start_separation_m=0` | 6.00 (difference +46%) "
        "| still differs, on the other side (off by -71% → +46%) |",
        "- `conf-500-cons-16`: explained by `match`.",
        "- `crash-500-16-worst`: partly: moves closer with `closer` (off by +13 UAVs → +3 UAVs); no "
        "variant tried makes it match.",
        "- `dev-500-cons-16-p99`: partly: goes past the thesis's value with `closer` (off by -71% → +46%), "
        "so a weaker form of it may match; no variant tried makes it match.",
        "- `dev-500-agg-16-p99`: unexplained: no variant tried moves it to match or closer by more than the "
        "tolerance.",
        "- `match` (`ablation/match/`, 60 runs; `--set crash_rule=cell`): makes `conf-500-cons-16`",
        "- `closer` flew another grid than the main study (seed 2 vs 1); its verdicts are given all the same.",
        "- `closer` ran with other parameters than the main study and its --set (`lookahead_s` 40 vs 35): ",
        "- `broken` (`ablation/broken/`): its study could not be read (runs.csv: header lacks column(s) field_m, ",
        "- `ablation/badjson/variant.json` could not be read (",
        "- `ablation/stray/` has no variant.json: left out.",
    ]
    for w in want:
        if w not in rep:
            fail(f"ablations: report.md lacks {w!r}")
    for unwanted in ("`broken`: ", "| `broken`", "| `stray`", "`closer`: the runs", "`min_start_separation_m` 0",
                     "`match` ran with other"):
        if unwanted in rep:
            fail(f"ablations: report.md has {unwanted!r}")
    closer = [x for x in rep.splitlines() if x.startswith("- `closer` (`ablation/closer/`")]
    if len(closer) != 1 or "`conf-500-cons-16`" in closer[0].split("; no longer")[0].split("; every")[0]:
        fail(f"ablations: the line of variant `closer` should not say it makes conf-500-cons-16 match: {closer}")
    if not rep.index("### Discussion") < rep.index("### Ablations of the differences"):
        fail("ablations: the section is not after the thesis statements' discussion")
    if report_of(main) != first:
        fail("ablations: report.md differs between two runs on the same input")


def main():
    tmp = tempfile.mkdtemp(prefix="uavca-report-test-")
    try:
        a = check_study(tmp, "thesis", [], FIGS,
                        ["## Configuration", "## Tables", "## Thesis statements", "### Discussion",
                         "](figures/survival_rate.png)", "](figures/trajectories.png)", "`none`"]
                        + [ALL_COOPERATED, NONCOOP_HINT],
                        absent=["## Planner comparison", "compare_", "## Cooperation", "cooperation_survival",
                                "### Ablations of the differences"])
        check_study(tmp, "compare", ["--compare", "--scenarios", "3"], COMPARE_FIGS,
                    ["## Configuration", "## Tables", "## Thesis statements", "### Discussion"]
                    + [f"](figures/{n}.png)" for n in COMPARE_FIGS if n.startswith("compare_")]
                    + COMPARE_SECTIONS + [ALL_COOPERATED],
                    absent=["## Cooperation"])
        check_study(tmp, "noncoop", ["--compare", "--noncooperative", "0.5", "--planners", ALL_PLANNERS,
                                     "--uavs", "4,16", "--fields", "500", "--scenarios", "3", "--no-trace"],
                    NONCOOP_FIGS, NONCOOP_SECTIONS, absent=[ALL_COOPERATED])
        check_hand_studies(tmp)
        check_ablations(tmp)
        # bad input: exit 2, no report written
        bad = os.path.join(tmp, "bad")
        os.makedirs(bad)
        with open(os.path.join(bad, "runs.csv"), "w") as f:
            f.write("run_id,planner\n1,none\n")
        shutil.copy(os.path.join(a, "uavs.csv"), bad)
        shutil.copy(os.path.join(a, "columns.json"), bad)
        r = run(bad)
        if r.returncode != 2 or "runs.csv: header lacks column(s) field_m" not in r.stderr:
            fail(f"malformed runs.csv: exit {r.returncode}, stderr {r.stderr!r}")
        if os.path.exists(os.path.join(bad, "report.md")):
            fail("a report was written for bad input")
        # a study folder without its schema (older than columns.json) is refused, naming the file
        os.unlink(os.path.join(bad, "columns.json"))
        shutil.copy(os.path.join(a, "runs.csv"), bad)
        r = run(bad)
        if r.returncode != 2 or "columns.json: no such file" not in r.stderr:
            fail(f"no columns.json: exit {r.returncode}, stderr {r.stderr!r}")
        if os.path.exists(os.path.join(bad, "report.md")):
            fail("a report was written without columns.json")
        r = run(os.path.join(tmp, "missing"))
        if r.returncode != 2:
            fail(f"missing directory: exit {r.returncode}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("selftest: ok")


if __name__ == "__main__":
    main()
