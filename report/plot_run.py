#!/usr/bin/python3
"""The trajectories of one run (thesis Fig. 4.10) from its trace, as `uavca plot-run` draws them.

    /usr/bin/python3 report/plot_run.py TRACE OUT.png|OUT.svg

Draws every UAV's flown path with its start, numbered waypoints, mission ends, crashes (X) and
the closest approach of the run, with the same code as the study report's trajectory figure.
Exit status 0; 2 with a message when the trace is missing or not a uavca trace, or OUT's
extension is neither .png nor .svg.
"""
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from uavca_report.trajectories import fig_trajectories, load_trace  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print("usage: plot_run.py TRACE OUT.png|OUT.svg", file=sys.stderr)
        return 2
    trace_path, out = argv[1], argv[2]
    ext = os.path.splitext(out)[1].lower().lstrip(".")
    if ext not in ("png", "svg"):
        print(f"plot-run: {out}: the picture must end in .png or .svg", file=sys.stderr)
        return 2
    try:
        trace = load_trace(trace_path)
    except (OSError, ValueError) as e:
        print(f"plot-run: {trace_path}: {e}", file=sys.stderr)
        return 2
    folder = os.path.dirname(os.path.abspath(out))
    tmp = tempfile.mkdtemp(prefix=".plot-run-", dir=folder)
    try:
        fig_trajectories(trace, tmp, os.path.basename(trace_path))
        os.replace(os.path.join(tmp, f"trajectories.{ext}"), out)  # already 0666 & ~umask
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
