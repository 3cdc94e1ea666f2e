#!/usr/bin/python3
"""Build a small *real* study directory with `uavca generate` and `uavca simulate`.

    /usr/bin/python3 report/testdata/from_simulate.py OUTDIR [--uavca build/app/uavca]
        [--fields 500,1000] [--uavs 2,4,8,16] [--scenarios 5] [--seed 1]
        [--planners none,astar-conservative,astar-aggressive]

A stand-in for `uavca study` while it is being written, to try report/make_report.py on the
simulator's own numbers: it writes runs.csv, uavs.csv, columns.json and study.json in the study's
schema and traces/ with the trace of the run with the most crashed UAVs. `uavca study` itself
picks that run (ResultsStore::worst_run) and is what the report's tests use now. The scenario of (field, UAVs,
scenario k) is `uavca generate --seed SEED+k`, so it is the same for every planner (the N-UAV
scenario is the first N UAVs of the larger one). Its scenario seeds are not the study's.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_fake import RUN_COLS, write_tables  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--uavca", default=os.path.join(os.path.dirname(__file__), "..", "..", "build", "app", "uavca"))
    ap.add_argument("--fields", default="500,1000")
    ap.add_argument("--uavs", default="2,4,8,16")
    ap.add_argument("--planners", default="none,astar-conservative,astar-aggressive")
    ap.add_argument("--scenarios", type=int, default=5)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    planners = a.planners.split(",")
    os.makedirs(os.path.join(a.out, "traces"), exist_ok=True)
    runs, uavrows, run_id, worst = [], [], 0, None
    with tempfile.TemporaryDirectory() as tmp:
        for field in [float(f) for f in a.fields.split(",")]:
            for n in [int(x) for x in a.uavs.split(",")]:
                for k in range(a.scenarios):
                    sc = os.path.join(tmp, "sc.json")
                    subprocess.run([a.uavca, "generate", "--uavs", str(n), "--field", f"{field:g}",
                                    "--seed", str(a.seed + k), "-o", sc], check=True,
                                   stdout=subprocess.DEVNULL)
                    for p in planners:
                        tr = os.path.join(tmp, "tr.json")
                        res = subprocess.run([a.uavca, "simulate", sc, "--planner", p, "--json", "--trace", tr],
                                             check=True, capture_output=True, text=True)
                        m = json.loads(res.stdout)
                        per_uav = m["uavs"]
                        run_id += 1
                        m.update(run_id=run_id, field_m=field, uavs=n, scenario=k,
                                 scenario_seed=a.seed + k, planner=p)
                        runs.append([m.get(c) for c in RUN_COLS])
                        for i, u in enumerate(per_uav):
                            uavrows.append([run_id, i, u["id"], int(u["crashed"]), u["crash_time_s"],
                                            u["waypoints_reached"], u["waypoints_total"], int(u["completed"]),
                                            u["completion_time_s"], u["distance_flown_m"],
                                            u["straight_length_m"], u["deviation_ratio"],
                                            u["planner_calls"], u["fallbacks"], int(u.get("cooperative", True))])
                        if p != "none" and (worst is None or m["crashed_uavs"] > worst[0]):
                            worst = (m["crashed_uavs"], run_id)
                            os.replace(tr, os.path.join(a.out, "traces", "worst.json"))
    write_tables(a.out, runs, uavrows, cooperative=True)
    params = json.loads(subprocess.run([a.uavca, "params", "--json"], capture_output=True, text=True).stdout or "{}")
    if isinstance(params, dict) and isinstance(params.get("params"), list):
        params = params["params"]
    if isinstance(params, list):
        params = {q.get("name", str(i)): q.get("value", q.get("default")) for i, q in enumerate(params)}
    study = {"seed": a.seed, "preset": "thesis", "planners": planners,
             "uavs": [int(x) for x in a.uavs.split(",")], "fields": [int(float(f)) for f in a.fields.split(",")],
             "scenarios": a.scenarios, "overrides": {},
             "params": {k: str(v) for k, v in params.items()} if isinstance(params, dict) else {},
             "trajectory_trace": "worst.json"}
    with open(os.path.join(a.out, "study.json"), "w") as f:
        json.dump(study, f, indent=1)
    print(f"{a.out}: {len(runs)} runs, {len(uavrows)} UAV rows; trace of run {worst[1] if worst else '-'}",
          file=sys.stderr)


if __name__ == "__main__":
    main()
