#!/usr/bin/python3
"""The Python module's benchmark: the multi-agent environment's steps per second, and what a
planner written in Python costs per decision.

Environment: uavca.ParallelEnv at N agents (2, 16, 128, 1024) at the thesis's traffic density
(16 UAVs in a 500 m field: 64 per km^2, the field growing with N), with 30 waypoints a UAV
(1.5 km of legs) so that an episode outlasts the measurement. A step is one simulated second (ten ticks).
Three policies: every agent flying its mission (step_arrays with NaN: the engine alone); a
heading policy in numpy (each agent toward its next waypoint, worked from its observation);
and the mission flown with orca resolving conflicts (planner="orca"). BlueSky's MVP resolution,
measured on this machine, took about 0.6 ms per 0.05 s step for 16 aircraft: 12 ms per
simulated second.

Python planner: a 16-UAV thesis scenario flown with `none` and with `none` written in Python
(plan() returning None); the difference over the planner calls is the cost of asking Python.

  PYTHONPATH=build/python /usr/bin/python3 bench/env_bench.py [--quick] [--out results/env_bench.md]
"""
import argparse
import math
import time

import numpy as np

import uavca

BLUESKY_MS_PER_SIMULATED_S = 0.6 / 0.05


def toward_goal(observations):
    """Each agent's heading to its next waypoint, from (ahead, right) in its own frame."""
    heading = np.arctan2(observations[:, 5], observations[:, 6])
    return (heading + np.arctan2(observations[:, 1], observations[:, 0])) % (2 * math.pi)


def time_episode(n, policy, steps, repeats):
    field = round(1000 * math.sqrt(n / 64))
    best = math.inf
    for _ in range(repeats):
        env = uavca.ParallelEnv(uavs=n, field_m=field, params={"waypoints_per_uav": 30},
                                planner="orca" if policy == "orca" else "none")
        observations, _ = env.reset(seed=1)
        obs = np.stack([observations[a] for a in env.possible_agents])
        nan = np.full(n, np.nan)
        done = 0
        started = time.perf_counter()
        while env.agents and done < steps:
            actions = toward_goal(obs) if policy == "heading" else nan
            obs, *_ = env.step_arrays(actions)
            done += 1
        best = min(best, (time.perf_counter() - started) / done)
    return best, done


def python_planner_overhead(repeats):
    class PythonNone:
        name = "python-none"

        def plan(self, request):
            return None

    s = uavca.generate(16, 500, 3)
    timings = {}
    for planner in ("none", PythonNone()):
        best = math.inf
        for _ in range(repeats):
            started = time.perf_counter()
            r = uavca.simulate(s, planner, trajectories=False)
            best = min(best, time.perf_counter() - started)
        timings[r.planner] = (best, r.metrics["planner_calls"])
    (builtin, calls), (python, _) = timings["none"], timings["python-none"]
    return (python - builtin) / calls, calls


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="a few steps, for a smoke test")
    parser.add_argument("--out", help="also write the table here (Markdown)")
    args = parser.parse_args()
    sizes = [2, 16] if args.quick else [2, 16, 128, 1024]
    steps, repeats = (5, 1) if args.quick else (60, 3)
    lines = ["| agents | policy | ms per step (1 simulated s) | steps/s | agent-steps/s | "
             "x BlueSky (16 aircraft) |", "|---:|---|---:|---:|---:|---:|"]
    for n in sizes:
        for policy in ("mission", "heading", "orca"):
            per_step, done = time_episode(n, policy, steps, repeats)
            faster = BLUESKY_MS_PER_SIMULATED_S / (per_step * 1e3) if n == 16 else None
            lines.append(f"| {n} | {policy} | {per_step * 1e3:.3f} | {1 / per_step:,.0f} | "
                         f"{n / per_step:,.0f} | {'' if faster is None else f'{faster:,.0f}'} |")
    overhead, calls = python_planner_overhead(repeats)
    lines.append("")
    lines.append(f"A planner written in Python: {overhead * 1e6:.1f} us a decision over the "
                 f"built-in's ({calls} planner calls of a 16-UAV thesis run).")
    text = "\n".join(lines)
    print(text)
    if args.out:
        with open(args.out, "w", encoding="utf-8") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
