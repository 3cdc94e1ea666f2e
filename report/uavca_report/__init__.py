"""The figures and the report of a uavca study (thesis chapter 4), as a package.

    /usr/bin/python3 report/make_report.py DIR [--claims FILE] [--quiet]

Modules, one concept each:
- data: the study folder (columns.json, runs.csv, uavs.csv, study.json) as a Study;
- statistics: bootstrap intervals, shares, nearest-rank quantiles;
- planners: the planners the report gives a role (baseline, heuristics, reference, Holt's);
- formatting, files, plotting: text of numbers and settings, atomic files, matplotlib;
- figures, trajectories: the thesis's figures, and the trajectories of one run from its trace;
- claims: the thesis's statements as a registry of rules, and the Evaluator that asks them;
- tables, statements, comparison (with comparison_figures and holt), cooperation, ablation:
  the sections of report.md;
- rendering: report.md and index.html; cli: the command line.

Only the standard library, numpy and matplotlib (Agg backend).
"""
