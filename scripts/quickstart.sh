#!/usr/bin/env bash
# The main job, from a fresh machine: set up, then the thesis study (SPEC 6: fields 500 and
# 1000 m, 2/4/8/16 UAVs, 100 scenarios, both A* heuristics and the baseline none) into results/,
# with its figures and results/report.md; then the ablations of the statements it differs from
# (scripts/ablation.sh: the study again with one model choice changed, into results/ablation/),
# which add the section "Ablations of the differences" to results/report.md. Run again, it
# resumes: finished runs are kept.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build/app/uavca study --out results
bash scripts/ablation.sh results
echo "Report: results/report.md (figures in results/figures/, data in results/runs.csv, uavs.csv; ablations in results/ablation/)"
