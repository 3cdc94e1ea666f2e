#!/usr/bin/python3
"""Fly the AU_UAV_ROS test bed's courses with no avoidance and compare with its score sheets.

    /usr/bin/python3 scripts/testbed_scores.py COURSES SCORES [--uavca PATH] [--strict]

COURSES is a folder of the test bed's course files (its `courses/final_*.course`); SCORES a
folder of the score sheets its evaluator wrote when it flew them with no avoidance (its
`scores/NoAvoidance/`): the sheet of `NAME.course` is `NAME_test.score` (the test bed's
automator names it so) or `NAME.score`. Each course is flown by
`uavca simulate COURSE --preset auburn --planner none --score --json`, and the sheet's totals
(waypoints reached, conflicts, collisions, dead planes) are set beside ours: a table per
configuration (planes x field) in Markdown, then every course that differs. A course without a
sheet is skipped and named. Exit status 0; with --strict, 1 when any course differs; 2 on bad
input (no course, a sheet that cannot be read).
"""
import argparse
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_UAVCA = os.path.join(HERE, "..", "build", "app", "uavca")

SHEET_FIELDS = {
    "waypoints": r"^Waypoints reached:\s*(\d+)",
    "conflicts": r"^Number of conflicts:\s*(\d+)",
    "collisions": r"^Number of collisions:\s*(\d+)",
    "dead": r"^Dead plane count:\s*(\d+)",
}


def fail(message):
    print(f"testbed_scores: {message}", file=sys.stderr)
    sys.exit(2)


def read_sheet(path):
    text = open(path, encoding="utf-8", errors="replace").read()
    totals = {}
    for key, pattern in SHEET_FIELDS.items():
        m = re.search(pattern, text, re.MULTILINE)
        if not m:
            fail(f"{path}: no line matching '{pattern[1:]}' (not a test bed score sheet?)")
        totals[key] = int(m.group(1))
    return totals


def configuration(course_path):
    """(planes, field size in metres) from the course's header, else from its name."""
    text = open(course_path, encoding="utf-8", errors="replace").read()
    planes = re.search(r"Number of planes:\s*(\d+)", text)
    field = re.search(r"Field size:\s*(\d+)", text)
    if planes and field:
        return int(planes.group(1)), int(field.group(1))
    m = re.search(r"_(\d+)_(\d+)m_", os.path.basename(course_path))
    return (int(m.group(1)), int(m.group(2))) if m else (0, 0)


def fly(uavca, course_path):
    run = subprocess.run(
        [uavca, "simulate", course_path, "--preset", "auburn", "--planner", "none", "--score",
         "--json"], capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"{course_path}: uavca exited {run.returncode}: {run.stderr.strip()}")
    result = json.loads(run.stdout)
    score = result["score"]
    return {"waypoints": score["waypoints_achieved"], "conflicts": score["conflicts"],
            "collisions": score["collisions"], "dead": result["crashed_uavs"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    parser.add_argument("courses")
    parser.add_argument("scores")
    parser.add_argument("--uavca", default=DEFAULT_UAVCA)
    parser.add_argument("--strict", action="store_true")
    args = parser.parse_args()
    for folder in (args.courses, args.scores):
        if not os.path.isdir(folder):
            fail(f"'{folder}' is not a folder")
    courses = sorted(f for f in os.listdir(args.courses) if f.endswith(".course"))
    if not courses:
        fail(f"'{args.courses}' holds no .course file")

    rows, skipped = [], []
    for name in courses:
        stem = name[: -len(".course")]
        sheet = next((os.path.join(args.scores, s) for s in (stem + "_test.score", stem + ".score")
                      if os.path.isfile(os.path.join(args.scores, s))), None)
        if sheet is None:
            skipped.append(name)
            continue
        path = os.path.join(args.courses, name)
        rows.append((stem, configuration(path), fly(args.uavca, path), read_sheet(sheet)))
    if not rows:
        fail(f"no course of '{args.courses}' has a sheet in '{args.scores}'")

    keys = ("conflicts", "collisions", "dead", "waypoints")
    print("| planes x field | courses | conflicts | collisions | dead planes | waypoints reached |")
    print("|---|---|---|---|---|---|")
    for config in sorted({r[1] for r in rows}):
        group = [r for r in rows if r[1] == config]
        cells = []
        for k in keys:
            ours = sum(r[2][k] for r in group)
            theirs = sum(r[3][k] for r in group)
            cells.append(f"{ours} / {theirs}")
        print(f"| {config[0]} x {config[1]} m | {len(group)} | " + " | ".join(cells) + " |")
    total = [f"{sum(r[2][k] for r in rows)} / {sum(r[3][k] for r in rows)}" for k in keys]
    print(f"| all | {len(rows)} | " + " | ".join(total) + " |")
    print()
    print("(ours / the test bed's score sheets)")

    differing = [r for r in rows if r[2] != r[3]]
    exact_collisions = sum(r[2]["collisions"] == r[3]["collisions"] and r[2]["dead"] == r[3]["dead"]
                           for r in rows)
    print(f"{len(rows) - len(differing)} of {len(rows)} courses exact in every total; "
          f"{exact_collisions} exact in collisions and dead planes.")
    for stem, _, ours, theirs in differing:
        diffs = ", ".join(f"{k} {ours[k]} / {theirs[k]}" for k in keys if ours[k] != theirs[k])
        print(f"  {stem}: {diffs}")
    for name in skipped:
        print(f"  {name}: no score sheet, skipped")
    return 1 if args.strict and differing else 0


if __name__ == "__main__":
    sys.exit(main())
