"""The multi-agent environment: the simulator's World stepped by actions, with PettingZoo's
Parallel API shape. Checked against uavca.simulate, against its own spaces, and its rewards and
observations against sums and geometry worked out here from what it reports."""

import math

import numpy as np
import pytest

import uavca
from conftest import same_metrics

STEP_S, TICK_S = 1.0, 0.1
CONFLICT_M, LOOKAHEAD_S = 30.0, 35.0


def mission_episode(env, seed):
    observations, _ = env.reset(seed=seed)
    positions = [{a: o[3:5].copy() for a, o in observations.items()}]
    while env.agents:
        observations, *_ = env.step({a: None for a in env.agents})
        positions.append({a: o[3:5].copy() for a, o in observations.items() if o[7] > 0})
    return positions


@pytest.mark.parametrize("planner", ["none", "orca", "astar-conservative"])
def test_an_episode_flying_the_mission_is_simulates_run(planner):
    env = uavca.ParallelEnv(uavs=16, field_m=500, planner=planner)
    positions = mission_episode(env, seed=3)
    run = uavca.simulate(uavca.generate(16, 500, 3), planner)
    assert same_metrics(env.metrics(), run.metrics) == []
    # Every agent where simulate's trajectory has it at each decision step.
    ids = uavca.generate(16, 500, 3).ids
    for step, seen in enumerate(positions):
        for agent, at in seen.items():
            track = run.trajectories[ids.index(agent)]
            tick = int(round(step * STEP_S / TICK_S))
            np.testing.assert_array_equal(at, track[tick, 1:3])


def test_the_agents_are_the_cooperative_uavs_and_leave_when_they_end():
    s = uavca.Scenario.from_arrays(
        [[100, 250], [400, 250], [470, 50]], [[[400, 250]], [[100, 250]], [[470, 150]]],
        field_m=500, ids=["east", "west", "rogue"], cooperative=[True, True, False])
    env = uavca.ParallelEnv(s)
    observations, infos = env.reset()
    assert env.possible_agents == env.agents == ["east", "west"]
    assert set(observations) == set(infos) == {"east", "west"}
    # Held on their headings, east and west meet head on.
    ended = {}
    while env.agents:
        acting = list(env.agents)
        _, rewards, terminations, truncations, infos = env.step(
            {"east": math.pi / 2, "west": 3 * math.pi / 2})
        assert set(rewards) == set(terminations) == set(acting)
        for a in acting:
            if terminations[a]:
                ended[a] = infos[a]
                assert a not in env.agents
    assert ended["east"]["crashed"] and ended["west"]["crashed"]
    assert env.metrics()["crashes"] == 1
    with pytest.raises(ValueError, match="the episode is over"):
        env.step({})


class RandomActions:
    def __init__(self, env, seed):
        self.env, self.rng = env, np.random.default_rng(seed)

    def __call__(self):
        return {a: self.env.action_space(a).sample(self.rng) for a in self.env.agents}


@pytest.mark.parametrize("action", ["heading", "turn_rate"])
def test_observations_stay_in_their_space_and_actions_in_theirs(action):
    env = uavca.ParallelEnv(uavs=32, field_m=500, action=action, intruders=6)
    observations, _ = env.reset(seed=4)
    policy = RandomActions(env, 1)
    space = env.observation_space("u0")
    assert space.shape == (11 + 7 * 6,)
    limit = 2 * math.pi if action == "heading" else math.radians(22)
    assert env.action_space("u0").low[0] == pytest.approx(-limit)
    steps = 0
    while env.agents:
        for a, o in observations.items():
            assert space.contains(o), (a, o[~((o >= space.low) & (o <= space.high))])
        observations, *_ = env.step(policy())
        steps += 1
    assert steps > 10
    env.reset(seed=4)
    beyond = {"u3": env.action_space("u3").high[0] * 1.01}
    with pytest.raises(ValueError, match=r"actions\[3\] \(agent u3\): a "):
        env.step(beyond)
    with pytest.raises(KeyError, match="no agent 'u99'"):
        env.step({"u99": 0.0})


def test_a_turn_rate_is_flown_for_the_step():
    s = uavca.Scenario.from_arrays([[250, 250]], [[[250, 480]]], field_m=500)
    env = uavca.ParallelEnv(s, action="turn_rate")
    observations, _ = env.reset()
    heading = lambda o: math.atan2(o[5], o[6])  # noqa: E731 (sin, cos) of clockwise from north
    for rate in [0.2, -0.1, 0.3]:
        before = heading(observations["u0"])
        observations, *_ = env.step({"u0": rate})
        turned = (heading(observations["u0"]) - before + math.pi) % (2 * math.pi) - math.pi
        assert turned == pytest.approx(rate * STEP_S, abs=1e-9)


def test_the_observed_intruders_are_the_other_agents_where_they_are():
    env = uavca.ParallelEnv(uavs=16, field_m=500, intruders=64)
    observations, _ = env.reset(seed=3)
    previous = None
    checked = 0
    for _ in range(30):
        at = {a: o[3:5] for a, o in observations.items()}
        for a, o in observations.items():
            h = math.atan2(o[5], o[6])
            ahead, right = np.array([math.sin(h), math.cos(h)]), np.array([math.cos(h), -math.sin(h)])
            slots = o[11:].reshape(-1, 7)
            present = slots[slots[:, 0] == 1]
            distances = np.hypot(present[:, 1], present[:, 2])
            assert np.all(np.diff(distances) >= 0)  # nearest first
            for slot in present:
                where = o[3:5] + slot[1] * ahead + slot[2] * right
                assert min(np.hypot(*(where - p)) for b, p in at.items() if b != a) < 1e-6
                # Closest approach, from the relative position and velocity.
                r = slot[1:3]
                v = slot[3:5]
                tau = -(r @ v) / (v @ v) if v @ v > 0 else 0.0
                t = min(max(tau, 0.0), LOOKAHEAD_S)
                assert slot[5] == pytest.approx(t, abs=1e-9)
                assert slot[6] == pytest.approx(np.hypot(*(r + v * t)), abs=1e-9)
                checked += 1
        if not env.agents:
            break
        previous = at
        observations, *_ = env.step({})
        # An intruder's velocity is its last movement: the change in its position over the step.
        for a, o in observations.items():
            if a in previous and o[7] > 0:
                moved = (o[3:5] - previous[a]) / STEP_S
                assert np.hypot(*moved) <= 5.0 + 1e-9
    assert checked > 50


def episode_rewards(weights, seed=3, uavs=16):
    env = uavca.ParallelEnv(uavs=uavs, field_m=500, planner="orca", intruders=64,
                            rewards={k: weights.get(k, 0.0) for k in uavca.env.REWARDS})
    observations, _ = env.reset(seed=seed)
    totals = dict.fromkeys(env.possible_agents, 0.0)
    conflicted = dict.fromkeys(env.possible_agents, 0)
    while env.agents:
        observations, rewards, *_ = env.step({})
        for a, r in rewards.items():
            totals[a] += r
        for a, o in observations.items():
            conflicted[a] += in_conflict(o)
    return totals, env.metrics(), conflicted


def in_conflict(o):
    """The detector's rule (thesis 3.2), worked from the observed intruders: closer than the
    conflict distance now, or a closest approach within it inside the lookahead."""
    for slot in o[11:].reshape(-1, 7):
        if slot[0] != 1:
            continue
        r, v = slot[1:3], slot[3:5]
        if np.hypot(*r) < CONFLICT_M:
            return 1
        if v @ v > 0:
            tau = -(r @ v) / (v @ v)
            if 0 <= tau <= LOOKAHEAD_S and np.hypot(*(r + v * tau)) < CONFLICT_M:
                return 1
    return 0


def test_each_reward_term_sums_to_what_it_counts():
    totals, metrics, _ = episode_rewards({"crash": -1.0})
    assert sum(totals.values()) == -metrics["crashed_uavs"]
    totals, metrics, _ = episode_rewards({"completion": 1.0})
    assert sum(totals.values()) == metrics["missions_completed"]
    # Progress telescopes: a completed mission's is its whole length from the start.
    totals, metrics, _ = episode_rewards({"progress": 1.0})
    for u in metrics["uavs"]:
        if u["completed"]:
            assert totals[u["id"]] == pytest.approx(u["straight_length_m"], abs=1e-6)
    # Flown but not progress: at least the distance flown beyond the straight legs.
    totals, metrics, _ = episode_rewards({"deviation": 1.0})
    for u in metrics["uavs"]:
        if u["completed"]:
            assert totals[u["id"]] >= u["distance_flown_m"] - u["straight_length_m"] - 1e-6
    totals, metrics, conflicted = episode_rewards({"conflict": 1.0})
    assert totals == pytest.approx({a: float(n) for a, n in conflicted.items()})
    assert sum(conflicted.values()) > 0


def test_an_episode_is_the_same_for_a_seed():
    def run(seed):
        env = uavca.ParallelEnv(uavs=16, field_m=500, action="turn_rate")
        observations, _ = env.reset(seed=seed)
        policy = RandomActions(env, 7)
        seen = []
        while env.agents:
            observations, rewards, *_ = env.step(policy())
            seen.append((sorted(observations), np.array([observations[a] for a in sorted(observations)]),
                         [rewards[a] for a in sorted(rewards)]))
        return seen

    a, b, c = run(5), run(5), run(6)
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert x[0] == y[0]
        np.testing.assert_array_equal(x[1], y[1])
        assert x[2] == y[2]
    assert len(a) != len(c) or any(not np.array_equal(x[1], y[1]) for x, y in zip(a, c))


def test_step_arrays_is_step_on_arrays():
    one, two = uavca.ParallelEnv(uavs=8), uavca.ParallelEnv(uavs=8)
    one.reset(seed=2)
    two.reset(seed=2)
    rng = np.random.default_rng(3)
    while one.agents:
        headings = rng.uniform(0, 2 * math.pi, len(one.possible_agents))
        headings[rng.uniform(size=headings.size) < 0.3] = np.nan
        o1, r1, t1, u1, _ = one.step({a: (None if np.isnan(h) else h)
                                      for a, h in zip(one.possible_agents, headings)
                                      if a in one.agents})
        o2, r2, t2, u2 = two.step_arrays(headings)
        for i, a in enumerate(two.possible_agents):
            if a in o1:
                np.testing.assert_array_equal(o1[a], o2[i])
                assert (r1[a], t1[a], u1[a]) == (r2[i], t2[i], u2[i])
        assert one.agents == two.agents


def test_bad_settings_are_refused():
    with pytest.raises(ValueError, match="action 'steer': heading or turn_rate"):
        uavca.ParallelEnv(action="steer")
    with pytest.raises(ValueError, match="rewards: no term 'speed'"):
        uavca.ParallelEnv(rewards={"speed": 1.0})
    with pytest.raises(ValueError, match="intruders must be from 0 to 64"):
        uavca.ParallelEnv(intruders=100)
    with pytest.raises(ValueError, match="unknown planner 'nope'"):
        uavca.ParallelEnv(planner="nope")
    env = uavca.ParallelEnv(uavs=4)
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"expected an array of 4"):
        env.step_arrays(np.zeros(3))
    with pytest.raises(TypeError, match="scenario"):
        uavca.ParallelEnv("s.json")


def test_max_steps_truncates_every_agent_left():
    env = uavca.ParallelEnv(uavs=16, max_steps=5)
    env.reset(seed=3)
    for _ in range(4):
        env.step({})
    left = list(env.agents)
    _, _, terminations, truncations, _ = env.step({})
    assert env.agents == [] and all(truncations[a] for a in left if not terminations[a])


class QuarterRight:
    """A planner written in Python: while avoiding, a heading 45 degrees right of its own."""

    def decide(self, o):
        return uavca.Command.heading(o["heading_rad"] + math.pi / 4, hold_s=3 * o["step_s"])


def test_under_control_avoiding_the_agents_fly_as_a_python_planner_flies():
    env = uavca.ParallelEnv(uavs=16, field_m=500, control="avoiding")
    observations, _ = env.reset(seed=3)
    obs = np.stack([observations[a] for a in env.possible_agents])
    asked_steps = 0
    while env.agents:
        asked_steps += int(obs[:, 9].sum())
        headings = np.arctan2(obs[:, 5], obs[:, 6]) + math.pi / 4
        obs, *_ = env.step_arrays(headings)
    assert asked_steps > 0
    ours = env.metrics()
    theirs = uavca.simulate(uavca.generate(16, 500, 3), QuarterRight(), trajectories=False).metrics
    assert ours["planner_calls"] == theirs["planner_calls"] > 0
    assert ours["policy_work_unit"] == "actions"
    for key in ("crashes", "conflicts", "missions_completed", "crashed_uavs"):
        assert ours[key] == theirs[key], key
    for key in ("deviation_ratio_mean", "min_separation_m", "duration_s"):
        assert ours[key] == pytest.approx(theirs[key], rel=1e-9), key
    # It differs from flying the mission: the actions were flown.
    mission = uavca.simulate(uavca.generate(16, 500, 3), "none", trajectories=False).metrics
    assert ours["deviation_ratio_mean"] != pytest.approx(mission["deviation_ratio_mean"])
    with pytest.raises(ValueError, match="planner= does not apply"):
        uavca.ParallelEnv(control="avoiding", planner="orca")
    with pytest.raises(ValueError, match="control 'sometimes': always or avoiding"):
        uavca.ParallelEnv(control="sometimes")
