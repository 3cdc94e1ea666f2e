#!/usr/bin/python3
"""The soak: a long study with its resident memory sampled as it goes.

Runs `uavca study` (20,000 runs by default: five planners, the thesis grid of fields and UAV
counts, 500 scenarios each), reads the process's resident set (VmRSS) and the runs stored so
far every second, and writes OUT/soak.csv and OUT/soak.png. It then compares the resident
memory after warm-up (the first fifth of the runs) with that at the end: a study that leaks
grows with the runs it has done, one that does not stays flat. Exits 1 if it grew by more than
--max-growth-mib while the runs were being flown.

  /usr/bin/python3 bench/soak.py --uavca build/app/uavca --out /tmp/soak
"""
import argparse
import csv
import os
import sqlite3
import subprocess
import sys
import time


def rss_mib(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except FileNotFoundError:
        pass
    return None


def runs_stored(db):
    if not os.path.exists(db):
        return 0
    try:
        con = sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=0.2)
        try:
            return con.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
        finally:
            con.close()
    except sqlite3.Error:
        return None  # the store is being written, or not yet made


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--uavca", default="build/app/uavca")
    ap.add_argument("--out", default="results/soak")
    ap.add_argument("--planners", default="none,astar-conservative,astar-aggressive,orca,cooperative")
    ap.add_argument("--scenarios", type=int, default=500)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--period-s", type=float, default=1.0)
    ap.add_argument("--max-growth-mib", type=float, default=8.0)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    study = os.path.join(a.out, "study")
    db = os.path.join(study, "results.sqlite")
    argv = [os.path.abspath(a.uavca), "study", "--planners", a.planners, "--scenarios",
            str(a.scenarios), "--jobs", str(a.jobs), "--out", study, "--no-report"]
    started = time.monotonic()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    samples = []
    while proc.poll() is None:
        rss = rss_mib(proc.pid)
        runs = runs_stored(db)
        if rss is not None:
            if runs is None:
                runs = samples[-1][1] if samples else 0
            samples.append((round(time.monotonic() - started, 2), runs, round(rss, 2)))
        time.sleep(a.period_s)
    err = proc.stderr.read().decode()
    if proc.returncode != 0:
        sys.exit(f"soak: the study failed ({proc.returncode}):\n{err}")
    total = runs_stored(db)

    with open(os.path.join(a.out, "soak.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["elapsed_s", "runs_stored", "rss_mib"])
        w.writerows(samples)

    # After warm-up (the first fifth of the runs) and while runs are still being flown: the
    # study's end (its last batch, the store's checkpoint) is a moment, not growth. The peak
    # over that window against its start, so a slow leak shows however noisy the samples are.
    warm = [s for s in samples if total / 5 <= s[1] < total]
    if len(warm) < 2:
        sys.exit("soak: too few samples after warm-up; raise --scenarios")
    first = warm[0][2]
    peak = max(s[2] for s in warm)
    print(f"soak: {total} runs in {samples[-1][0]:.0f} s; resident memory after warm-up "
          f"{first:.1f} MiB, its peak while flying {peak:.1f} MiB (growth {peak - first:+.1f} "
          f"MiB), the study's peak {max(s[2] for s in samples):.1f} MiB")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot([s[1] for s in samples], [s[2] for s in samples], lw=1)
    ax.axvline(total / 5, color="grey", lw=0.8, ls=":")
    ax.text(total / 5, ax.get_ylim()[0], " warm-up", color="grey", fontsize=8, va="bottom")
    ax.set_xlabel("runs stored")
    ax.set_ylabel("resident memory (MiB)")
    ax.set_title(f"Soak: a {total:,}-run study ({a.jobs} workers)")
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "soak.png"), dpi=120)
    sys.exit(1 if peak - first > a.max_growth_mib else 0)


if __name__ == "__main__":
    main()
