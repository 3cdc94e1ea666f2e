"""Small study folders written by hand for the tests: columns.json is the copy of what
`uavca study` writes (report/testdata/columns.json), and every row is given as a dict of the
columns it sets (the rest are left empty)."""
import csv
import json
import os
import shutil
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURE = os.path.join(HERE, "..", "testdata", "columns.json")


def schema():
    with open(FIXTURE, encoding="utf-8") as f:
        return json.load(f)


def write_study(d, runs, uavs, settings=None, columns=None):
    """DIR with columns.json (`columns`, else the fixture), runs.csv and uavs.csv in its column
    order, and study.json when `settings` is given."""
    os.makedirs(d, exist_ok=True)
    columns = columns or schema()
    with open(os.path.join(d, "columns.json"), "w", encoding="utf-8") as f:
        json.dump(columns, f)
    for table, rows in (("runs", runs), ("uavs", uavs)):
        names = [c["name"] for c in columns[table]]
        with open(os.path.join(d, f"{table}.csv"), "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(names)
            for r in rows:
                w.writerow(["" if r.get(c) is None else r[c] for c in names])
    if settings is not None:
        with open(os.path.join(d, "study.json"), "w", encoding="utf-8") as f:
            json.dump(settings, f)


def run_row(run_id, planner, scenario, field=500, uavs=2, **metrics):
    """A run that every UAV survived, with `metrics` set on top."""
    row = dict(run_id=run_id, field_m=field, uavs=uavs, scenario=scenario, scenario_seed=scenario,
               planner=planner, crash_rule="distance", crashes=0, crashed_uavs=0, conflicts=0,
               survival_rate=1.0, deviation_ratio_mean=1.0, deviation_ratio_max=1.0,
               deviation_ratio_pooled=1.0,
               missions_completed=uavs, duration_s=100.0, planner_calls=0, plan_time_ms_p50=0.0,
               plan_time_ms_p99=0.0, plan_time_ms_max=0.0, fallbacks=0, boundary_clamps=0)
    row.update(metrics)
    return row


def uav_rows(run_id, n=2, crashed=(), deviation=1.0):
    return [dict(run_id=run_id, uav_index=i, uav_id=f"u{i}", crashed=int(i in crashed),
                 completed=int(i not in crashed), deviation_ratio=None if i in crashed else deviation,
                 cooperative=1, waypoints_reached=0 if i in crashed else 1, waypoints_total=1,
                 distance_flown_m=400.0 * deviation, straight_length_m=400.0, planner_calls=0,
                 fallbacks=0) for i in range(n)]


class FolderTest(unittest.TestCase):
    """A test with a temporary folder, self.tmp, removed afterwards."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="uavca-report-unit-")
        self.addCleanup(shutil.rmtree, self.tmp, True)
