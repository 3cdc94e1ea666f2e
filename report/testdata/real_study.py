#!/usr/bin/python3
"""The report on a small real study, and the fixture against the real schema (CTest
report_real_study).

    /usr/bin/python3 report/testdata/real_study.py build/app/uavca

Flies a small study with the built binary (2 planners x 2 UAV counts x 2 scenarios in 500 m) and
checks: its columns.json is byte for byte report/testdata/columns.json, the copy make_fake.py and
the unit tests write their studies from (so the fixture cannot drift from the C++ schema
unnoticed); `uavca report DIR` (which runs report/make_report.py) exits 0 with report.md, the
figures and the trajectory figure; the trace it draws says its closest approach, which
`uavca check` (the independent checker) recomputes from the samples and agrees with.

Prints "real_study: ok" and exits 0, or names the failure and exits 1.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURE = os.path.join(HERE, "columns.json")


def fail(msg):
    print(f"real_study: FAILED: {msg}", file=sys.stderr)
    sys.exit(1)


def main(argv):
    if len(argv) != 2:
        print("usage: real_study.py UAVCA_BINARY", file=sys.stderr)
        return 2
    uavca = argv[1]
    tmp = tempfile.mkdtemp(prefix="uavca-real-study-")
    try:
        d = os.path.join(tmp, "s")
        r = subprocess.run([uavca, "study", "--planners", "none,astar-conservative", "--uavs", "2,4",
                            "--fields", "500", "--scenarios", "2", "--jobs", "2", "--out", d],
                           capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"uavca study: exit {r.returncode}: {r.stderr}")
        with open(os.path.join(d, "columns.json"), "rb") as f, open(FIXTURE, "rb") as g:
            if f.read() != g.read():
                fail(f"{FIXTURE} is not what `uavca study` writes: the metric schema changed. Copy "
                     f"the new one (cp DIR/columns.json {FIXTURE}) and mend make_fake.py's columns if "
                     "it names one that changed")
        r = subprocess.run([uavca, "report", d], capture_output=True, text=True, cwd=tmp)
        if r.returncode != 0:
            fail(f"uavca report: exit {r.returncode}: {r.stderr}")
        with open(os.path.join(d, "report.md"), encoding="utf-8") as f:
            rep = f.read()
        for want in ("## Configuration", "## Tables", "](figures/trajectories.png)", "and the closest approach"):
            if want not in rep:
                fail(f"report.md lacks {want!r}")
        for ext in ("png", "svg"):
            if not os.path.isfile(os.path.join(d, "figures", f"trajectories.{ext}")):
                fail(f"no figures/trajectories.{ext}")
        with open(os.path.join(d, "study.json"), encoding="utf-8") as f:
            trace_path = os.path.join(d, json.load(f)["trajectory_trace"])
        with open(trace_path, encoding="utf-8") as f:
            trace = json.load(f)
        if trace.get("version", 0) < 2 or not isinstance(trace.get("closest_approach"), dict):
            fail(f"{trace_path}: no closest_approach (version {trace.get('version')})")
        r = subprocess.run([uavca, "check", trace_path], capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"uavca check {trace_path}: exit {r.returncode}: {r.stdout}{r.stderr}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("real_study: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
