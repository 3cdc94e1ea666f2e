#!/usr/bin/python3
"""The scale benchmark: a 10-minute flight of N UAVs in a large airspace, for each planner.

Each run is its own `uavca simulate` process, so its peak resident memory is its own (the
kernel's maximum RSS of the child, from wait4). The scenarios are `uavca generate --preset
airspace` (the thesis's UAVs and world, legs of 500 m to 2 km) at a fixed traffic density,
so the field grows with N and the traffic each UAV meets stays the same: a planner whose cost
per UAV is constant then costs linear time in N.

Writes OUT/scale.csv, OUT/scale.md (the README's table) and OUT/scale.png (time per
simulated second against N, log-log, with N and N log N guides).

  /usr/bin/python3 bench/scale.py --uavca build/app/uavca --out results/scale
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time


def run(argv):
    proc = subprocess.run(argv, capture_output=True)
    if proc.returncode != 0:
        sys.exit(f"scale: {' '.join(argv)} failed ({proc.returncode}):\n{proc.stderr.decode()}")


def simulate_measured(argv):
    """Runs argv; returns (stdout, wall seconds, the child's own peak RSS in MiB, from wait4)."""
    started = time.monotonic()
    out_r, out_w = os.pipe()
    err_path = f"/tmp/uavca-scale-{os.getpid()}.err"
    with open(err_path, "wb") as err:
        pid = os.fork()
        if pid == 0:
            os.dup2(out_w, 1)
            os.dup2(err.fileno(), 2)
            os.close(out_r)
            os.execv(argv[0], argv)
        os.close(out_w)
        chunks = []
        while True:
            b = os.read(out_r, 1 << 16)
            if not b:
                break
            chunks.append(b)
        os.close(out_r)
        _, status, usage = os.wait4(pid, 0)
    wall_s = time.monotonic() - started
    if os.waitstatus_to_exitcode(status) != 0:
        with open(err_path) as e:
            sys.exit(f"scale: {' '.join(argv)} failed:\n{e.read()}")
    os.unlink(err_path)
    return b"".join(chunks), wall_s, usage.ru_maxrss / 1024.0  # ru_maxrss is in KiB


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--uavca", default="build/app/uavca")
    ap.add_argument("--out", default="results/scale")
    ap.add_argument("--uavs", default="100,1000,10000")
    ap.add_argument("--planners", default="none,astar-conservative,orca,cooperative")
    ap.add_argument("--density", type=float, default=25.0,
                    help="UAVs per km2 (25: 10,000 UAVs in 20 km x 20 km)")
    ap.add_argument("--flight-s", type=float, default=600.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=1,
                    help="planning threads (uavca simulate --threads); 1 measures one core")
    ap.add_argument("--from-csv", nargs="+", metavar="CSV",
                    help="measure nothing: write the table and plot of these scale.csv files "
                         "together (e.g. one run on 1 thread, one on 2)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = read_rows(a.from_csv) if a.from_csv else measure(a)
    write_outputs(rows, a)


def read_rows(paths):
    rows = []
    for path in paths:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                r.setdefault("threads", "1")  # files from before the --threads option
                for k in ("uavs", "field_m", "threads", "crashes", "planner_calls", "fallbacks"):
                    r[k] = int(float(r[k]))
                for k in ("simulated_s", "wall_s", "ms_per_simulated_s", "speed_vs_real_time",
                          "peak_rss_mib"):
                    r[k] = float(r[k])
                rows.append(r)
    return rows


def label(r):
    return r["planner"] if r["threads"] == 1 else f"{r['planner']} ({r['threads']} threads)"


def measure(a):
    uavca = os.path.abspath(a.uavca)
    rows = []
    for n in [int(x) for x in a.uavs.split(",")]:
        scenario = os.path.join(a.out, f"scenario-{n}.json")
        run([uavca, "generate", "--preset", "airspace", "--uavs", str(n),
                      "--density", str(a.density), "--seed", str(a.seed), "-o", scenario])
        for planner in a.planners.split(","):
            out, wall_s, rss_mib = simulate_measured(
                [uavca, "simulate", scenario, "--preset", "airspace", "--planner", planner,
                 "--set", f"max_time_s={a.flight_s:g}", "--threads", str(a.threads), "--json"])
            m = json.loads(out)
            flown_s = m["duration_s"]
            row = {
                "uavs": n,
                "field_m": round(1000.0 * math.sqrt(n / a.density)),
                "planner": planner,
                "threads": a.threads,
                "simulated_s": flown_s,
                "wall_s": round(wall_s, 3),
                "ms_per_simulated_s": round(1e3 * wall_s / flown_s, 3),
                "speed_vs_real_time": round(flown_s / wall_s, 2),
                "peak_rss_mib": round(rss_mib, 1),
                "crashes": m["crashes"],
                "planner_calls": m["planner_calls"],
                "fallbacks": m["fallbacks"],
                "min_separation_m": m["min_separation_m"],
            }
            rows.append(row)
            print(f"scale: {n:>6} UAVs {planner:<20} {row['ms_per_simulated_s']:>10.2f} ms per "
                  f"simulated s ({row['speed_vs_real_time']:g}x real time), "
                  f"{row['peak_rss_mib']:.0f} MiB", flush=True)
    return rows


def write_outputs(rows, a):
    with open(os.path.join(a.out, "scale.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    with open(os.path.join(a.out, "scale.md"), "w") as f:
        f.write("| planner | UAVs | ms per simulated s | x real time | peak memory | "
                "crashes | planner calls |\n|---|---|---|---|---|---|---|\n")
        labels = list(dict.fromkeys(label(r) for r in rows))
        for r in sorted(rows, key=lambda r: (labels.index(label(r)), r["uavs"])):
            threads = "" if r["threads"] == 1 else f" ({r['threads']} threads)"
            f.write(f"| `{r['planner']}`{threads} | {r['uavs']:,} | {r['ms_per_simulated_s']:g} | "
                    f"{r['speed_vs_real_time']:g} | {r['peak_rss_mib']:.0f} MiB | "
                    f"{r['crashes']} | {r['planner_calls']:,} |\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ns = sorted({r["uavs"] for r in rows})
    for name in dict.fromkeys(label(r) for r in rows):
        pts = sorted((r["uavs"], r["ms_per_simulated_s"]) for r in rows if label(r) == name)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=name,
                ls="-" if "threads" not in name else "--")
    # Guides through the fastest point at the fewest UAVs: linear and N log N growth.
    base = min((r for r in rows if r["uavs"] == ns[0]), key=lambda r: r["ms_per_simulated_s"])
    n0, t0 = base["uavs"], base["ms_per_simulated_s"]
    ax.plot(ns, [t0 * n / n0 for n in ns], "k:", lw=1, label="∝ N")
    ax.plot(ns, [t0 * n * math.log(n) / (n0 * math.log(n0)) for n in ns], "k--", lw=1,
            label="∝ N log N")
    ax.axhline(1000.0, color="grey", lw=0.8)
    ax.text(ns[0], 1000.0 * 1.15, "real time", color="grey", fontsize=8)
    ax.axhline(100.0, color="grey", lw=0.8, ls="-.")
    ax.text(ns[0], 100.0 * 1.15, "10x real time", color="grey", fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("UAVs (field sized for %g per km², legs 0.5–2 km)" % a.density)
    ax.set_ylabel("wall time per simulated second (ms)")
    ax.set_title("A 10-minute flight: time per decision step and its ticks")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "scale.png"), dpi=120)


if __name__ == "__main__":
    main()
