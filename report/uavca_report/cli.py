"""The command line: `report/make_report.py DIR [--claims FILE] [--quiet]`.

Exit status: 0 on success, 2 when DIR, columns.json, the CSVs or study.json are missing or
malformed (the message on stderr says which and where; nothing is written), 1 for anything else.
"""
import argparse
import os
import re
import sys
import time

from .comparison import comparison_section
from .cooperation import cooperation_section
from .data import InputError, Study
from .figures import CDF_SPECS, VS_SPECS, fig_cdf, fig_survival, fig_vs_uavs, thesis_fig
from .files import atomic_write_text
from .formatting import conflict_distance, ffield, param_text
from .planners import is_comparison
from .plotting import STYLE, plt
from .rendering import build_index, build_report
from .statements import find_claims
from .tables import tables_section
from .trajectories import choose_trace, fig_trajectories, load_trace, says_closest_approach

# the names of the figures this report draws: remove_stale_figures touches no other file
OUR_FIGURES = re.compile(
    r"^(cdf_(conflicts|deviation_ratio|crashed_uavs)_.+m|vs_uavs_.+|survival_rate|trajectories|"
    r"compare_(conflicts|deviation_ratio|plan_time|paired)|cooperation_survival)$")


def main(argv=None):
    ap = argparse.ArgumentParser(description="Figures and report.md of a uavca study directory.")
    ap.add_argument("dir", help="study directory with columns.json, runs.csv, uavs.csv and study.json")
    ap.add_argument("--claims", help="thesis-figures.json (default: looked for near the repository)")
    ap.add_argument("--quiet", action="store_true", help="print nothing but errors")
    a = ap.parse_args(argv)

    def log(msg):
        if not a.quiet:
            print(msg, file=sys.stderr)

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
    plt.rcParams.update(STYLE)

    figures = thesis_figures(study, figdir)
    trajectory, trace_info = trajectory_figure(study, figdir)
    figures += trajectory

    tables = tables_section(study)
    comparison, compare_figures = None, []
    if is_comparison(study):
        comparison, compare_figures, _ = comparison_section(study, figdir, tables[1])
    cooperation, coop_figures = None, []
    if study.n_noncoop:
        cooperation, coop_figures = cooperation_section(study, figdir)
    figures_all = figures + compare_figures + coop_figures
    remove_stale_figures(figdir, {n for _, n, _ in figures_all})

    claims_path = find_claims(a.claims, d)
    text, results, outcome = build_report(study, figures, trace_info, claims_path, tables, comparison, cooperation)
    atomic_write_text(os.path.join(d, "report.md"), text)
    build_index(d, figures_all, results, study)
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


def thesis_figures(study, figdir):
    """Draws the CDFs per field, the plots against the UAV count and the survival bars; returns
    their (title, name, caption) in the report's order."""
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
    name = fig_survival(study, figdir)
    figures.append(("Survival rate (thesis Fig. 4.11-4.13)" if is_comparison(study) else "Survival rate (thesis Fig. 4.13)", name,
                    "Mean survival rate per planner, UAV count and field, with 95 % bootstrap intervals"))
    return figures


def trajectory_figure(study, figdir):
    """Fig. 4.10 from the trace study.json names: ([(title, name, caption)] or [], the line the
    report gives about it, or "")."""
    d = study.dir
    path, note = choose_trace(study)
    if path is None:
        return [], f"Fig. 4.10 (trajectories of one run) is not drawn: {note}."
    try:
        trace = load_trace(path)
        rel = os.path.relpath(path, d)
        name = fig_trajectories(trace, figdir, rel)
    except (OSError, ValueError, KeyError, TypeError, IndexError) as e:
        return [], f"Fig. 4.10 (trajectories of one run) is not drawn: `{os.path.relpath(path, d)}` could not be read ({e})."
    m = trace.get("metrics") or {}
    says = says_closest_approach(trace)
    cap = (f"Trajectories of `{rel}` ({trace.get('planner', '?')}, {len(trace['uavs'])} UAVs): paths, "
           f"starts, waypoints, {len(m.get('crash_events') or [])} crash(es) (X)"
           + (" and the closest approach" if says else ""))
    if not says:
        note = (note + " " if note else "") + (f"`{rel}` is a trace of version {trace['version']}, which does not "
                                               "say its closest approach, so the figure does not mark it.")
    return [("Trajectories of one run (thesis Fig. 4.10)", name, cap)], f"Note on Fig. 4.10: {note}" if note else ""


def remove_stale_figures(figdir, made):
    """Removes the figures of an earlier report that this one did not draw again (e.g. of a field
    no longer in the runs)."""
    for f in sorted(os.listdir(figdir)):
        stem, ext = os.path.splitext(f)
        if ext in (".png", ".svg") and stem not in made and OUR_FIGURES.match(stem):
            os.unlink(os.path.join(figdir, f))
