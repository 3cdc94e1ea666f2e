#!/usr/bin/python3
"""Learn a heading policy in uavca's multi-agent environment, then study it beside the thesis's
planners.

The policy is linear: while its UAV avoids, it scores seven candidate headings (the line to its
next waypoint, and 30, 60 and 90 degrees either side of it) and flies the best. A candidate's
score is w . features, and its features are worked from the UAV's k nearest intruders, each
held at its velocity:
  - how near the nearest of them would come if the UAV flew the candidate (within 20 s, clipped
    at 60 m, over 60 m);
  - how soon that would be;
  - how much of the candidate's speed goes toward the goal (the cosine of its angle off);
  - whether it turns right of the line (the rules of the air's side).
The weights w are trained by the cross-entropy method: each generation draws a population of
weight vectors from a Gaussian, scores each by its mean episode return on the training scenarios
(uavca.ParallelEnv's rewards, with a crash at -300 rather than -100: progress, deviation,
conflicts, completion), and refits
the Gaussian to the best. The environment runs under control="avoiding", where the agents are
their UAVs' planners, so the trained policy flies the same when handed to uavca.study as a
planner written in Python. The weights are saved (numpy's .npz), loaded again as that planner,
and flown in a study of the thesis grid at 16 UAVs in the 500 m field beside none,
astar-conservative, orca and cooperative, on scenarios drawn from another seed.

  PYTHONPATH=build/python /usr/bin/python3 examples/learn_heading_policy.py [--out results-learn]
  ... --quick     (a few generations and scenarios: checks the example runs, learns little)
"""
import argparse
import math
import os
import time

import numpy as np

import uavca

SLOTS = 4  # the nearest intruders the policy reads
OWN = 11  # the environment's own features before the intruder slots (uavca.env)
CANDIDATES = np.radians([-90.0, -60.0, -30.0, 0.0, 30.0, 60.0, 90.0])  # off the goal's line
HORIZON_S = 20.0
TRAINING_SEEDS = range(10_000, 10_012)  # the scenarios it learns on (uavca.generate's seeds)
STUDY_SEED = 2026  # the study's: its scenarios are drawn from this, not from the training seeds


def headings_off_goal(weights, at, closing, present, goal_off, speed):
    """The chosen candidate, radians off the UAV's heading, for n UAVs at once: at and closing
    (n, k, 2) are its intruders' positions and velocities relative to it in its own frame
    (ahead, right), present (n, k) which slots hold one, goal_off (n,) the goal's bearing off
    its heading, speed (n,) its speed."""
    scores = []
    own = np.stack([speed, np.zeros_like(speed)], axis=-1)  # its velocity now, in its frame
    for off in CANDIDATES:
        bearing = goal_off + off
        flown = speed[:, None] * np.stack([np.cos(bearing), np.sin(bearing)], axis=-1)
        v = closing + (own - flown)[:, None, :]  # each intruder's velocity relative to it then
        vv = np.einsum("nki,nki->nk", v, v)
        tau = np.where(vv > 0, -np.einsum("nki,nki->nk", at, v) / np.where(vv > 0, vv, 1), 0.0)
        tau = np.clip(tau, 0.0, HORIZON_S)
        miss = np.linalg.norm(at + v * tau[..., None], axis=-1)
        miss = np.where(present, miss, np.inf)
        nearest = np.argmin(miss, axis=-1)
        closest = np.minimum(np.take_along_axis(miss, nearest[:, None], -1)[:, 0], 60.0)
        soon = np.take_along_axis(np.where(present, tau, HORIZON_S), nearest[:, None], -1)[:, 0]
        features = np.stack([closest / 60.0, 1.0 - soon / HORIZON_S,
                             np.full_like(speed, math.cos(off)),
                             np.full_like(speed, 1.0 if off > 0 else 0.0)], axis=-1)
        scores.append(features @ weights)
    return goal_off + CANDIDATES[np.argmax(np.stack(scores, axis=-1), axis=-1)]


def env_headings(weights, obs):
    """Every agent's heading from the environment's observations (n, D)."""
    slots = obs[:, OWN:OWN + 7 * SLOTS].reshape(-1, SLOTS, 7)
    heading = np.arctan2(obs[:, 5], obs[:, 6])
    goal_off = np.arctan2(obs[:, 1], obs[:, 0])
    off = headings_off_goal(weights, slots[..., 1:3], slots[..., 3:5], slots[..., 0] > 0,
                            goal_off, obs[:, 10])
    return (heading + off) % (2 * math.pi)


# The environment's reward terms, but a crash costs three times its default: what the study
# judges first is survival.
REWARDS = {"crash": -300.0}


def episode_return(weights, seed):
    env = uavca.ParallelEnv(uavs=16, field_m=500, intruders=SLOTS, control="avoiding",
                            rewards=REWARDS)
    observations, _ = env.reset(seed=seed)
    obs = np.stack([observations[a] for a in env.possible_agents])
    total = 0.0
    while env.agents:
        obs, rewards, *_ = env.step_arrays(env_headings(weights, obs))
        total += rewards.sum()
    return total


def train(generations, population, elite, seeds, rng):
    mean, std = np.zeros(4), np.ones(4)
    best = (-math.inf, mean)
    for g in range(generations):
        draws = mean + std * rng.standard_normal((population, mean.size))
        scores = np.array([np.mean([episode_return(w, s) for s in seeds]) for w in draws])
        order = np.argsort(scores)[::-1]
        top = draws[order[:elite]]
        mean, std = top.mean(axis=0), top.std(axis=0) + 0.05
        if scores[order[0]] > best[0]:
            best = (scores[order[0]], draws[order[0]])
        print(f"generation {g + 1}/{generations}: best return {scores[order[0]]:.0f}, "
              f"mean {scores.mean():.0f}", flush=True)
    # The refitted mean is scored too: it is usually the steadier choice.
    mean_score = np.mean([episode_return(mean, s) for s in seeds])
    return (mean, mean_score) if mean_score >= best[0] else (best[1], best[0])


class LearnedHeading:
    """The trained weights as a velocity policy written in Python: asked while its UAV avoids,
    it flies the candidate heading the weights score best, held as the environment's
    control="avoiding" holds an agent's action (three steps)."""

    name = "learned-heading"

    def __init__(self, path):
        self.weights = np.load(path)["weights"]

    def decide(self, o):
        intruders = o["intruders"][np.argsort(np.hypot(*o["intruders"][:, :2].T))[:SLOTS]]
        at, closing = np.zeros((1, SLOTS, 2)), np.zeros((1, SLOTS, 2))
        present = np.zeros((1, SLOTS), dtype=bool)
        at[0, :len(intruders)] = intruders[:, :2]
        closing[0, :len(intruders)] = intruders[:, 2:]
        present[0, :len(intruders)] = True
        goal_off = math.atan2(o["goal_own_m"][1], o["goal_own_m"][0])
        off = headings_off_goal(self.weights, at, closing, present, np.array([goal_off]),
                                np.array([o["speed_mps"]]))[0]
        return uavca.Command.heading(o["heading_rad"] + off, hold_s=3 * o["step_s"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="results-learn")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--jobs", type=int, default=os.cpu_count())
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    generations, population, elite, scenarios = (2, 6, 2, 4) if args.quick else (10, 20, 5, 100)
    seeds = list(TRAINING_SEEDS)[:2] if args.quick else list(TRAINING_SEEDS)

    started = time.perf_counter()
    weights, score = train(generations, population, elite, seeds, np.random.default_rng(1))
    trained_s = time.perf_counter() - started
    path = os.path.join(args.out, "heading_policy.npz")
    np.savez(path, weights=weights)
    print(f"trained in {trained_s:.0f} s (mean return {score:.0f} on {len(seeds)} scenarios); "
          f"weights {np.round(weights, 3).tolist()} saved to {path}")

    study = uavca.study(planners=["none", "astar-conservative", "orca", "cooperative",
                                  LearnedHeading(path)],
                        uavs=[16], fields=[500], scenarios=scenarios, seed=STUDY_SEED,
                        jobs=args.jobs, out=os.path.join(args.out, "study"))
    runs = study.runs
    unseen = set(runs["scenario_seed"]).isdisjoint(seeds)
    table = runs.groupby("planner").agg(
        survival=("survival_rate", "mean"), crashes=("crashes", "mean"),
        conflicts=("conflicts", "mean"), deviation_pooled=("deviation_ratio_pooled", "mean"),
        completed=("missions_completed", "mean"), runs=("run_id", "count"))
    print(f"\n16 UAVs in the 500 m field, {scenarios} scenarios not trained on "
          f"({'none of the training seeds' if unseen else 'SOME TRAINING SEEDS AMONG THEM'}):")
    print(table.to_string(float_format=lambda x: f"{x:.3f}"))
    with open(os.path.join(args.out, "learned.md"), "w", encoding="utf-8") as f:
        f.write("| planner | " + " | ".join(table.columns) + " |\n")
        f.write("|---|" + "---:|" * len(table.columns) + "\n")
        for planner, row in table.iterrows():
            f.write(f"| {planner} | " + " | ".join(
                str(int(v)) if c == "runs" else f"{v:.3f}" for c, v in row.items()) + " |\n")
    learned, baseline = table.loc["learned-heading", "survival"], table.loc["none", "survival"]
    print(f"\nlearned-heading survival {learned:.3f} against none's {baseline:.3f}: "
          f"{'beats none' if learned > baseline else 'does not beat none'}")


if __name__ == "__main__":
    main()
