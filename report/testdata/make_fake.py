#!/usr/bin/python3
"""Write a synthetic study directory for testing report/make_report.py.

    /usr/bin/python3 report/testdata/make_fake.py OUTDIR [--fields 500,1000] [--uavs 4,16]
        [--planners none,astar-conservative,astar-aggressive] [--scenarios 5] [--seed 7]
        [--no-trace] [--compare] [--noncooperative F]

OUTDIR gets runs.csv, uavs.csv, columns.json and study.json as the C++ study writes them, and
(unless --no-trace) traces/run-XXXX.json, a small synthetic trace in docs/trace-format.md's
format with one crash and its closest approach. The columns are those of columns.json beside this
script, a copy of what `uavca study` writes (the CTest report_real_study fails when the two
drift apart); the columns the generator draws no value for (the course, the waypoint misses)
are empty. The numbers are random but shaped like a study's: more UAVs in a smaller field give
more conflicts and crashes, the baseline `none` flies straight (deviation ratio 1), the
aggressive planner deviates less but crashes a little more. They mean nothing.

--compare writes a study shaped like `uavca study --preset compare` instead: study.json's preset
is "compare", and unless --planners or --uavs are given the eight planners of that preset fly
2, 4, 8, 16 and 32 UAVs. APF then survives well at low density and badly at high density, MILP's
planning time grows fastest with the number of UAVs, and runs without a planner call record 0 ms
(as the simulator does).

--noncooperative F writes uavs.csv with the column `cooperative` (as studies since
non-cooperative UAVs do) and study.json's params with noncooperative_fraction F; UAV i is
non-cooperative as the generator picks them (floor((i+1) F) != floor(i F): every second one for
F = 0.5), and a crash hits a non-cooperative UAV more often when the planner avoids. Without the
option uavs.csv and columns.json have no `cooperative`, as a study from before it.
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
COLUMNS = os.path.join(HERE, "columns.json")      # a copy of what `uavca study` writes

# the columns the generator draws values for, in the order of its rows (a UAV row ends with
# `cooperative` when it has one); every one must be in columns.json
RUN_COLS = ["run_id", "field_m", "uavs", "scenario", "scenario_seed", "planner", "crash_rule",
            "crashes", "crashed_uavs", "conflicts", "survival_rate", "deviation_ratio_mean",
            "deviation_ratio_max", "deviation_ratio_pooled", "min_separation_m", "missions_completed",
            "time_to_complete_s_mean", "duration_s", "planner_calls", "plan_time_ms_p50",
            "plan_time_ms_p99", "plan_time_ms_max", "nodes_expanded", "fallbacks",
            "boundary_clamps"]
UAV_COLS = ["run_id", "uav_index", "uav_id", "crashed", "crash_time_s", "waypoints_reached",
            "waypoints_total", "completed", "completion_time_s", "distance_flown_m",
            "straight_length_m", "deviation_ratio", "planner_calls", "fallbacks"]

# planner -> (conflict factor, crash factor, mean excess deviation)
PROFILE = {"none": (1.0, 1.0, 0.0),
           "astar-conservative": (0.45, 0.55, 0.30),
           "astar-aggressive": (0.55, 0.70, 0.18),
           "astar-adaptive": (0.50, 0.60, 0.22),
           "milp": (0.40, 0.60, 0.20),
           "apf": (0.60, 0.25, 0.12),
           "force-field": (0.70, 0.80, 0.15),
           "dsas": (0.50, 0.65, 0.25)}
# planner -> exponent of the crash factor's growth with density (0 for the thesis's planners)
DENSITY_CRASH = {"apf": 1.0}
# planner -> (planning time scale, exponent in the UAV count); the thesis's planners use n / 4
PLAN_TIME = {"astar-adaptive": (1.0, 1.0), "milp": (2.0, 2.0), "apf": (0.01, 1.0),
             "force-field": (0.01, 1.0), "dsas": (0.5, 1.5)}
COMPARE_PLANNERS = "none,astar-conservative,astar-aggressive,astar-adaptive,milp,apf,force-field,dsas"
COMPARE_UAVS = "2,4,8,16,32"


def fmt(v):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return ""
    if isinstance(v, float):
        return repr(round(v, 6))
    return str(v)


def write_tables(out, runs, uavs, cooperative):
    """runs.csv, uavs.csv and columns.json in OUT, from rows in RUN_COLS and UAV_COLS order (a UAV
    row has `cooperative` last when `cooperative`). The columns and their order are columns.json's;
    without `cooperative` it is left out of uavs.csv and of columns.json, as in an older study."""
    with open(COLUMNS, encoding="utf-8") as f:
        schema = json.load(f)
    if not cooperative:
        schema["uavs"] = [c for c in schema["uavs"] if c["name"] != "cooperative"]
    for table, drawn, rows in (("runs", RUN_COLS, runs),
                               ("uavs", UAV_COLS + (["cooperative"] if cooperative else []), uavs)):
        names = [c["name"] for c in schema[table]]
        unknown = [c for c in drawn if c not in names]
        if unknown:
            sys.exit(f"make_fake: {COLUMNS} has no column {', '.join(unknown)} of {table}: "
                     "the schema changed; copy the one `uavca study` writes and mend the generator")
        # a column the generator does not draw is left empty, which a key or a bool may not be
        # (an empty text is the empty string: a seeded run's course)
        for c in schema[table]:
            if c["name"] not in drawn and c["type"] != "text" and (c.get("key") or c["type"] == "bool"):
                sys.exit(f"make_fake: {table}.{c['name']} must have a value, and the generator draws none")
        with open(os.path.join(out, f"{table}.csv"), "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(names)
            for r in rows:
                cell = dict(zip(drawn, r))
                w.writerow([fmt(cell.get(c)) for c in names])
    with open(os.path.join(out, "columns.json"), "w", encoding="utf-8") as f:
        json.dump(schema, f, indent=2)
        f.write("\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--fields", default="500,1000")
    ap.add_argument("--uavs")
    ap.add_argument("--planners")
    ap.add_argument("--scenarios", type=int, default=5)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--no-trace", action="store_true")
    ap.add_argument("--compare", action="store_true", help="a study like `--preset compare`")
    ap.add_argument("--noncooperative", type=float, help="write the `cooperative` column; this share of UAVs is 0")
    a = ap.parse_args()
    a.uavs = a.uavs or (COMPARE_UAVS if a.compare else "4,16")
    a.planners = a.planners or (COMPARE_PLANNERS if a.compare
                                else "none,astar-conservative,astar-aggressive")
    fields = [float(x) for x in a.fields.split(",")]
    counts = [int(x) for x in a.uavs.split(",")]
    planners = a.planners.split(",")
    rng = np.random.default_rng(a.seed)
    os.makedirs(a.out, exist_ok=True)

    runs, uavrows = [], []
    run_id = 0
    for field in fields:
        for n in counts:
            for s in range(a.scenarios):
                # the scenario's own difficulty, shared by every planner (paired design)
                hard = rng.gamma(2.0, 0.5)
                for p in planners:
                    cf, kf, dev = PROFILE.get(p, (0.6, 0.6, 0.25))
                    run_id += 1
                    density = n * n * (500.0 / field) ** 2
                    conflicts = int(rng.poisson(max(0.1, 0.9 * density * hard * cf)))
                    if p in DENSITY_CRASH:
                        kf *= (density / 64.0) ** DENSITY_CRASH[p]
                    lam_crash = 0.004 * density * hard * kf
                    crashed = np.zeros(n, dtype=bool)
                    coop = np.ones(n, dtype=int)
                    if a.noncooperative is not None:
                        f = a.noncooperative
                        coop = np.array([int(math.floor((u + 1) * f) == math.floor(u * f)) for u in range(n)])
                    # who crashes: a UAV that does not avoid is likelier to (all alike under `none`)
                    weight = np.where(coop == 1, 1.0, 1.0 if p == "none" else 3.0)
                    pairs = 0
                    for _ in range(int(rng.poisson(lam_crash))):
                        alive = np.flatnonzero(~crashed)
                        if len(alive) < 2:
                            break
                        w = weight[alive] / weight[alive].sum()
                        i, j = rng.choice(alive, 2, replace=False, p=w)
                        crashed[i] = crashed[j] = True
                        pairs += 1
                    rows, devs, dist_tot = [], [], 0.0
                    done_flown = done_straight = 0.0     # the pooled ratio's totals
                    calls_tot = fb_tot = 0
                    ctimes = []
                    for u in range(n):
                        straight = 200.0 + rng.uniform(0, 5)
                        calls = 0 if p == "none" else int(rng.poisson(10 * hard))
                        fb = int(rng.binomial(calls, 0.03)) if calls else 0
                        calls_tot += calls
                        fb_tot += fb
                        if crashed[u]:
                            ct = float(round(rng.uniform(5, 40), 1))
                            flown = ct * 5.0
                            rows.append([run_id, u, f"u{u}", 1, ct, int(rng.integers(0, 4)), 4, 0,
                                         None, flown, straight, None, calls, fb, coop[u]])
                        else:
                            ratio = 1.0 + (rng.exponential(dev * hard) if dev else 0.0)
                            if p == "astar-aggressive" and rng.random() < 0.01:
                                ratio += rng.uniform(2, 4)        # the odd extreme case
                            flown = straight * ratio
                            ct = float(round(flown / 5.0, 1))
                            ctimes.append(ct)
                            devs.append(ratio)
                            done_flown += flown
                            done_straight += straight
                            rows.append([run_id, u, f"u{u}", 0, None, 4, 4, 1, ct, flown,
                                         straight, ratio, calls, fb, coop[u]])
                        dist_tot += flown
                    uavrows.extend(rows if a.noncooperative is not None else [r[:-1] for r in rows])
                    ncr = int(crashed.sum())
                    if p in PLAN_TIME:
                        scale, power = PLAN_TIME[p]
                        pt50 = rng.uniform(0.2, 0.6) * scale * (n / 4) ** power
                    else:
                        pt50 = 0.001 if p == "none" else rng.uniform(0.2, 0.6) * n / 4
                    if a.compare and calls_tot == 0:
                        pt50 = 0.0          # the simulator's percentile of no calls
                    runs.append([
                        run_id, field, n, s, 1000 + s, p, "distance", pairs, ncr, conflicts,
                        (n - ncr) / n,
                        float(np.mean(devs)) if devs else None,
                        float(np.max(devs)) if devs else None,
                        done_flown / done_straight if devs else None,
                        float(rng.uniform(0.5, 4.5) if ncr else rng.uniform(5, 60)),
                        len(devs), float(np.mean(ctimes)) if ctimes else None,
                        max(ctimes) if ctimes else 40.0, calls_tot, pt50, pt50 * 4,
                        pt50 * 6, calls_tot * 300, fb_tot, int(rng.poisson(1))])

    write_tables(a.out, runs, uavrows, a.noncooperative is not None)
    study = {"seed": 1, "preset": "compare" if a.compare else "thesis", "planners": planners,
             "uavs": counts,
             "fields": [int(f) if f.is_integer() else f for f in fields],
             "scenarios": a.scenarios, "overrides": {},
             "params": {"lookahead_s": "35", "conflict_distance_m": "30", "tick_s": "0.1",
                        "speed_mps": "5", "max_turn_rate_dps": "22"}}
    if a.noncooperative is not None:
        study["params"]["noncooperative_fraction"] = f"{a.noncooperative:g}"
    if not a.no_trace:
        name = write_trace(a.out, rng, fields[0])
        study["trajectory_trace"] = name
    with open(os.path.join(a.out, "study.json"), "w") as f:
        json.dump(study, f, indent=1)
    print(f"{a.out}: {len(runs)} runs, {len(uavrows)} UAV rows", file=sys.stderr)


def closest_approach(uavs, tick):
    """What uavca writes as a trace's closest_approach (docs/trace-format.md): the least distance
    between two UAVs at a tick both have a sample of, the first pair then the earliest tick on
    equal distances; by brute force over this fake trace's few samples."""
    best = None
    for i, a in enumerate(uavs):
        at = {round(t / tick): (x, y) for t, x, y in zip(a["samples"]["t"], a["samples"]["x"], a["samples"]["y"])}
        for j in range(i + 1, len(uavs)):
            b = uavs[j]["samples"]
            for t, x, y in zip(b["t"], b["x"], b["y"]):
                k = round(t / tick)
                if k in at:
                    d = math.hypot(x - at[k][0], y - at[k][1])
                    if best is None or (d, i, j, k) < best[:4]:
                        best = (d, i, j, k, ((at[k][0] + x) / 2, (at[k][1] + y) / 2))
    if best is None:
        return None
    d, i, j, k, mid = best
    return {"uav_a": uavs[i]["id"], "uav_b": uavs[j]["id"], "time_s": k * tick, "distance_m": d,
            "position_m": list(mid)}


def write_trace(out, rng, field):
    """Five UAVs on straight legs, two of which meet head-on and crash."""
    tick, speed = 0.1, 5.0
    uavs, events = [], []
    starts = [(60, 60), (field - 60, 60), (60, field / 2), (field / 2, field - 80),
              (field / 2 - 100, field / 2)]
    for k, st in enumerate(starts):
        pts = [np.array(st, float)]
        for _ in range(4):
            ang = rng.uniform(0, 2 * math.pi)
            nxt = np.clip(pts[-1] + 50 * np.array([math.cos(ang), math.sin(ang)]), 5, field - 5)
            pts.append(nxt)
        if k in (2, 4):     # u4 flies east from x=150, u2 west from x=260: they meet
            x0, dx = (260.0, -50.0) if k == 2 else (150.0, 50.0)
            pts = [np.array([x0 + dx * i, field / 2]) for i in range(5)]
        t, x, y, hd, ph = [0.0], [pts[0][0]], [pts[0][1]], [0.0], ["cruise"]
        pos = pts[0].copy()
        for w in pts[1:]:
            while np.linalg.norm(w - pos) > speed * tick:
                d = (w - pos) / np.linalg.norm(w - pos)
                pos = pos + d * speed * tick
                t.append(round(t[-1] + tick, 1))
                x.append(round(pos[0], 3))
                y.append(round(pos[1], 3))
                hd.append(round(math.degrees(math.atan2(d[0], d[1])) % 360, 3))
                ph.append("cruise")
        ph[-1] = "done"
        uavs.append({"id": f"u{k}", "start": [round(pts[0][0], 3), round(pts[0][1], 3)],
                     "waypoints": [[round(p[0], 3), round(p[1], 3)] for p in pts[1:]],
                     "speed_mps": speed, "max_turn_rate_dps": 22,
                     "samples": {"t": t, "x": x, "y": y, "heading_deg": hd, "phase": ph}})
    # cut u2 and u4 where they first come within 4 m of each other
    a, b = uavs[2]["samples"], uavs[4]["samples"]
    m = min(len(a["t"]), len(b["t"]))
    d = np.hypot(np.array(a["x"][:m]) - np.array(b["x"][:m]), np.array(a["y"][:m]) - np.array(b["y"][:m]))
    hit = int(np.flatnonzero(d < 4.0)[0]) if (d < 4.0).any() else int(np.argmin(d))
    for s in (a, b):
        for key in s:
            del s[key][hit + 1:]
        s["phase"][-1] = "crashed"
    events.append({"time_s": a["t"][hit], "uav_a": "u2", "uav_b": "u4", "distance_m": float(d[hit]),
                   "position_m": [(a["x"][hit] + b["x"][hit]) / 2, (a["y"][hit] + b["y"][hit]) / 2]})
    trace = {"format": "uavca-trace", "version": 2, "planner": "astar-conservative",
             "preset": "thesis", "tick_s": tick, "field": {"size_m": field, "cell_m": 5},
             "params": {}, "uavs": uavs, "plans": [], "closest_approach": closest_approach(uavs, tick),
             "metrics": {"crash_events": events, "crashes": 1, "crashed_uavs": 2,
                         "min_separation_m": float(d[hit]), "uavs_total": len(uavs)}}
    os.makedirs(os.path.join(out, "traces"), exist_ok=True)
    name = "run-0001.json"
    with open(os.path.join(out, "traces", name), "w") as f:
        json.dump(trace, f)
    return name


if __name__ == "__main__":
    main()
