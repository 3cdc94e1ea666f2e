#!/usr/bin/python3
"""Figures and report of a uavca study (thesis chapter 4): the command line of the package
report/uavca_report/, which `uavca report` and `uavca study` run.

    /usr/bin/python3 report/make_report.py DIR [--claims FILE] [--quiet]

DIR holds what `uavca study` writes: columns.json, runs.csv, uavs.csv, study.json and optionally
traces/*.json. The script writes DIR/figures/*.png and *.svg, DIR/report.md and DIR/index.html.
Exit status: 0 on success, 2 when DIR, columns.json, the CSVs or study.json are missing or
malformed, 1 for anything else. report/README.md says what the report holds.
"""
import os
import sys

# the package lives beside this script, wherever it is run from
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from uavca_report.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
