"""The trajectories of one run (thesis Fig. 4.10), from a trace in docs/trace-format.md's format:
paths, starts, numbered waypoints, mission ends, crashes and the closest approach, which the
trace itself says (`closest_approach`, written by uavca since version 2 of the format)."""
import glob
import json
import math
import os

import numpy as np

from .formatting import ffield
from matplotlib.lines import Line2D

from .plotting import plt, save_figure


def choose_trace(study):
    """(path or None, note)."""
    d = study.dir
    tdir = os.path.join(d, "traces")
    found = sorted(glob.glob(os.path.join(tdir, "*.json")))
    want = study.settings.get("trajectory_trace")
    note = ""
    if isinstance(want, str) and want:
        for cand in (want, os.path.join(d, want), os.path.join(tdir, want)):
            if os.path.isfile(cand):
                return cand, ""
        note = f"study.json names the trace `{want}`, which does not exist; "
    if found:
        return found[0], note + ("using the first trace found instead." if note else "")
    return None, note + (f"no trace JSON in `{os.path.relpath(tdir, d)}/` (`uavca study --no-report` "
                         "flies none; the same study command without `--no-report` does)")


def load_trace(path):
    with open(path, encoding="utf-8") as f:
        t = json.load(f)
    if not isinstance(t, dict) or t.get("format") != "uavca-trace":
        raise ValueError("not a uavca trace (key `format` is not `uavca-trace`)")
    if not isinstance(t.get("version"), int) or t["version"] < 1:
        raise ValueError("unknown trace version")
    if not isinstance(t.get("uavs"), list) or not t["uavs"]:
        raise ValueError("the trace has no UAVs")
    return t


def closest_approach(trace):
    """(distance, time, id_a, id_b, point) of the trace's `closest_approach`: the least distance
    between two UAVs at the samples, as uavca computed it from the positions it wrote (see
    docs/trace-format.md). None when no two UAVs share a tick, or for a trace of version 1,
    which does not say it (`says_closest_approach` tells the two apart)."""
    ca = trace.get("closest_approach")
    if ca is None:
        return None
    if not isinstance(ca, dict):
        raise ValueError("`closest_approach` is neither an object nor null")
    x, y = ca["position_m"]
    return (float(ca["distance_m"]), float(ca["time_s"]), ca["uav_a"], ca["uav_b"], (float(x), float(y)))


def says_closest_approach(trace):
    """Whether the trace says its closest approach (version 2 and later)."""
    return "closest_approach" in trace


def fig_trajectories(trace, figdir, source_name):
    size = float(trace.get("field", {}).get("size_m") or 0)
    uavs = trace["uavs"]
    n = len(uavs)
    cmap = plt.get_cmap("tab20" if n > 10 else "tab10")
    fig, ax = plt.subplots(figsize=(8.8, 7.0))
    if size > 0:
        ax.plot([0, size, size, 0, 0], [0, 0, size, size, 0], color="black", lw=1)
    for i, u in enumerate(uavs):
        c = cmap(i % cmap.N)
        s = u["samples"]
        x, y = np.asarray(s["x"], float), np.asarray(s["y"], float)
        ax.plot(x, y, color=c, lw=1.3, label=str(u["id"]))
        st = u.get("start") or ([x[0], y[0]] if len(x) else None)
        if st is not None:
            ax.plot(st[0], st[1], marker="o", ms=7, color=c, mec="black", mew=0.6, ls="none")
        wps = np.asarray(u.get("waypoints") or [], float).reshape(-1, 2)
        if len(wps):
            ax.plot(wps[:, 0], wps[:, 1], marker="s", ms=5, mfc="none", mec=c, mew=1.2, ls="none")
            for w, (wx, wy) in enumerate(wps, start=1):
                ax.annotate(str(w), (wx, wy), xytext=(3, 3), textcoords="offset points",
                            fontsize=6, color=c)
        ph = s.get("phase") or []
        if ph and ph[-1] == "done" and len(x):
            ax.plot(x[-1], y[-1], marker="^", ms=6, color=c, mec="black", mew=0.5, ls="none")
    m = trace.get("metrics") or {}
    events = m.get("crash_events") or []
    ca = closest_approach(trace)
    box = dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.8)
    ca_at_crash = False
    for e in events:
        p = e.get("position_m")
        if not p:
            continue
        label = f"crash {e.get('uav_a', '?')}–{e.get('uav_b', '?')}, t = {float(e.get('time_s', math.nan)):.1f} s"
        if ca is not None and {ca[2], ca[3]} == {e.get("uav_a"), e.get("uav_b")} \
                and abs(ca[1] - float(e.get("time_s", math.inf))) <= 1.0:
            label += f"\n= closest approach ({ca[0]:.1f} m)"
            ca_at_crash = True
        ax.plot(p[0], p[1], marker="X", ms=15, color="red", mec="black", mew=1.0, ls="none", zorder=5)
        ax.annotate(label, (p[0], p[1]), xytext=(9, -16), textcoords="offset points", fontsize=7,
                    color="darkred", zorder=6, bbox=box)
    if ca is not None:
        dist, t, a, b, pt = ca
        ax.plot(pt[0], pt[1], marker="o", ms=18, mfc="none", mec="magenta", mew=2.0, ls="none", zorder=4)
        if not ca_at_crash:
            ax.annotate(f"closest approach {a}–{b}\n{dist:.1f} m at t = {t:.1f} s", pt,
                        xytext=(10, 10), textcoords="offset points", fontsize=7, color="purple",
                        zorder=6, bbox=box)
    ax.set_aspect("equal")
    if size > 0:
        pad = 0.02 * size
        ax.set_xlim(-pad, size + pad)
        ax.set_ylim(-pad, size + pad)
    ax.set_xlabel("x (m, east)")
    ax.set_ylabel("y (m, north)")
    ax.grid(True, alpha=0.25)
    planner = trace.get("planner", "?")
    ncr = m.get("crashed_uavs", len(events) * 2 if events else 0)
    ax.set_title(f"Trajectories of one run: {planner}, {n} UAVs, {ffield(size) if size else '?'} m field, "
                 f"{len(events)} crash(es), {ncr} UAV(s) lost\n({source_name})", fontsize=10)
    handles, labels = ax.get_legend_handles_labels()
    keys = [Line2D([], [], marker="o", color="gray", mec="black", ls="none", label="start"),
            Line2D([], [], marker="s", mfc="none", mec="gray", ls="none", label="waypoint (order)"),
            Line2D([], [], marker="^", color="gray", mec="black", ls="none", label="mission done"),
            Line2D([], [], marker="X", color="red", mec="black", ls="none", ms=10, label="crash")]
    if says_closest_approach(trace):
        keys.append(Line2D([], [], marker="o", mfc="none", mec="magenta", mew=2, ls="none", ms=10,
                           label="closest approach"))
    if isinstance(m.get("min_separation_m"), (int, float)):
        keys.append(Line2D([], [], ls="none", label=f"min separation {m['min_separation_m']:.2f} m"))
    ax.legend(handles=handles + keys, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0),
              ncol=1 if n <= 20 else 2, title="UAV", title_fontsize=8)
    fig.tight_layout()
    save_figure(fig, figdir, "trajectories")
    return "trajectories"
