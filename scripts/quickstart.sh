#!/usr/bin/env bash
# The main job, from a fresh machine: set up and build the command (the tests and benchmarks are
# scripts/test.sh's), then the thesis study (SPEC 6: fields 500 and 1000 m, 2/4/8/16 UAVs, 100
# scenarios, both A* heuristics and the baseline none) into results/, with its figures and
# results/report.md. Run again, it resumes: finished runs are kept. The ablations of the
# statements it differs from are a command of their own (scripts/ablation.sh, 13 CPU-minutes),
# which adds the section "Ablations of the differences" to results/report.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh uavca uavca_python
build/app/uavca study --out results
echo "Report: results/report.md (figures in results/figures/, data in results/runs.csv, uavs.csv)"
echo "The ablations of the statements it differs from: bash scripts/ablation.sh"
