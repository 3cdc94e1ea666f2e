"""A multi-agent environment for learning, in the shape of PettingZoo's Parallel API (without
depending on PettingZoo, which Debian does not package).

    env = uavca.ParallelEnv(uavs=16, field_m=500)
    observations, infos = env.reset(seed=3)
    while env.agents:
        actions = {agent: policy(observations[agent]) for agent in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)

Each agent is a cooperative UAV of the scenario, named by its id. A step is one decision step
(the preset's step_s, 1 s), flown with the same guidance and kinematics as uavca.simulate: the
World of the simulator, stepped. The engine steps every agent in one call; step_arrays() is the
same step on numpy arrays, with no dicts.

Actions (action_space): with action="heading", the heading to fly (radians clockwise from north,
within [-2 pi, 2 pi]), turned to at up to the UAV's turn rate; with action="turn_rate", the turn
rate to hold for the step (rad/s, clockwise positive, within the UAV's limit). An action of None
or NaN (uavca.ParallelEnv.MISSION) flies the mission for the step as uavca.simulate would: the
mission, or, while the UAV avoids, what `planner` answers (none by default: the mission).

When an action is flown (control): "always", at every step, steered exactly (turned to within
the turn limit, tick by tick); or "avoiding", only while the simulator would ask the UAV's planner
(its avoidance hold is on, thesis 3.3), and then as a velocity policy's command is flown, held
for three steps through the UAV's path pursuit, as orca and pca hold theirs (a NaN: straight at
the goal). Under "avoiding" the agents are their UAVs' planners, so a policy learned there flies
the same when it is handed to uavca.simulate or uavca.study as a planner written in Python.

Observations (observation_space), one flat float64 array per agent, in metres, seconds and
radians:
  0-1   the next waypoint in the agent's own frame: metres ahead, metres to the right
  2     its distance
  3-4   the agent's position, metres east and north of the field's south-west corner
  5-6   sin and cos of its heading
  7     waypoints left to reach
  8     1 if it is in a predicted conflict now (what the conflict reward counts)
  9     1 if its avoidance hold is on (under control="avoiding": its action will be flown,
        unless the hold ends at the next step)
  10    its speed, m/s
  then, for each of the k = `intruders` nearest intruders within the alert range (nearest
  first; a slot with none is all zeros), 7 numbers:
        present (1), ahead_m, right_m, their velocity relative to the agent ahead and right
        (m/s), time to closest approach (s, within [0, lookahead_s]) and the distance then (m)
Velocities are from the last movement, as the detector sees them.

Rewards: the sum of these terms for the agent's step, each weighted by `rewards[term]`
(defaults in REWARDS):
  progress    per metre its remaining mission (to the next waypoint, then its legs) shortened
  deviation   per metre flown that did not shorten it
  conflict    per step it ends in a predicted conflict: closest approach within the conflict
              distance inside the lookahead, with an intruder in the alert range (what sends a
              UAV into avoidance, thesis 3.3)
  crash       once, when it crashes
  completion  once, when it reaches its last waypoint

An agent that crashes or completes is terminated and leaves env.agents; when the run reaches
the preset's max_time_s (or max_steps), every agent left is truncated. The episode is
deterministic: the same seed, the same scenario, the same actions give the same episode.
"""

import math
import warnings

import numpy as np

from uavca import _uavca
from uavca._uavca import Scenario
from uavca.options import sets
from uavca.scenarios import generate

#: The reward terms' default weights.
REWARDS = {"progress": 0.1, "deviation": -0.05, "conflict": -1.0, "crash": -100.0,
           "completion": 10.0}


class Box:
    """A space of float64 arrays between low and high (Gymnasium's Box, described)."""

    def __init__(self, low, high):
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        self.shape = self.low.shape
        self.dtype = np.float64

    def contains(self, x):
        x = np.asarray(x, dtype=np.float64)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self, rng=None):
        rng = np.random.default_rng() if rng is None else rng
        return rng.uniform(self.low, self.high)

    def __repr__(self):
        return f"Box(shape={self.shape}, low={self.low.min():g}, high={self.high.max():g})"


class ParallelEnv:
    """See the module's documentation. scenario: a uavca.Scenario flown every episode; without
    one, each reset(seed) flies uavca.generate(uavs, field_m, seed)."""

    metadata = {"name": "uavca_parallel_v0", "render_modes": []}
    MISSION = math.nan

    def __init__(self, scenario=None, *, uavs=16, field_m=500, planner="none", preset="thesis",
                 params=None, action="heading", control="always", intruders=4, rewards=None,
                 max_steps=0):
        if scenario is not None and not isinstance(scenario, Scenario):
            raise TypeError(f"scenario: expected a uavca.Scenario, got {type(scenario).__name__}")
        self._scenario = scenario
        self._uavs, self._field_m = uavs, field_m
        self._preset, self._params = preset, params
        weights = dict(REWARDS)
        weights.update(rewards or {})
        self._engine = _uavca._Environment(preset, sets(params), planner, action, control,
                                           int(intruders), weights, int(max_steps))
        self.action, self.control = action, control
        self.rewards = weights
        self.possible_agents = []
        self.agents = []
        self._index = {}

    def _episode_scenario(self, seed):
        if self._scenario is not None:
            return self._scenario
        return generate(self._uavs, self._field_m, 1 if seed is None else seed,
                        preset=self._preset, params=self._params)

    def reset(self, seed=None, options=None):
        """A new episode: returns (observations, infos), dicts by agent."""
        observations, self.notes = self._engine.reset(self._episode_scenario(seed))
        for note in self.notes:  # what `uavca simulate` would say of the scenario
            warnings.warn(note, stacklevel=2)
        self.possible_agents = self._engine.agent_ids()
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self.agents = list(self.possible_agents)
        low, high = self._engine.observation_bounds()
        self._observation_space = Box(low, high)
        low, high = self._engine.action_bounds()
        self._action_spaces = {a: Box(low[i:i + 1], high[i:i + 1])
                               for i, a in enumerate(self.possible_agents)}
        return self._by_agent(observations, self.agents), self._infos(self.agents)

    def observation_space(self, agent):
        """The agent's observations' Box (after reset(), which makes the agents)."""
        self._check_agent(agent)
        return self._observation_space

    def action_space(self, agent):
        self._check_agent(agent)
        return self._action_spaces[agent]

    def step(self, actions):
        """One decision step for every agent: actions is a dict by agent (an agent left out, or
        given None, flies its mission). Returns (observations, rewards, terminations,
        truncations, infos), dicts by the agents that were in env.agents before the step."""
        vector = np.full(len(self.possible_agents), np.nan)
        for agent, a in actions.items():
            self._check_agent(agent)
            if a is not None:
                vector[self._index[agent]] = np.asarray(a, dtype=np.float64).reshape(-1)[0]
        acting = self.agents
        observations, rewards, terminations, truncations = self.step_arrays(vector)
        return (self._by_agent(observations, acting), self._by_agent(rewards, acting),
                self._by_agent(terminations, acting, bool), self._by_agent(truncations, acting, bool),
                self._infos(acting))

    def step_arrays(self, actions):
        """The same step on arrays over possible_agents: actions (n,) with NaN to fly the
        mission; returns observations (n, D), rewards (n,), terminations (n,) and truncations
        (n,); an agent gone before the step has zeros and False."""
        observations, rewards, terminations, truncations = self._engine.step(actions)
        alive = self._engine.alive()
        self.agents = [a for a, live in zip(self.possible_agents, alive) if live]
        return observations, rewards, terminations, truncations

    def metrics(self):
        """The run's metrics with the keys of `uavca simulate --json`: the whole run's once the
        episode is over, the counts so far before."""
        return self._engine.metrics()

    def close(self):
        pass

    def _check_agent(self, agent):
        if agent not in self._index:
            raise KeyError(f"no agent {agent!r} (agents: {', '.join(self.possible_agents)})")

    def _by_agent(self, values, agents, kind=None):
        if kind is bool:
            return {a: bool(values[self._index[a]]) for a in agents}
        if values.ndim == 1:
            return {a: float(values[self._index[a]]) for a in agents}
        return {a: values[self._index[a]] for a in agents}

    def _infos(self, agents):
        i = self._engine.infos()
        return {a: {"time_s": i["time_s"],
                    "waypoints_reached": int(i["waypoints_reached"][self._index[a]]),
                    "waypoints_total": int(i["waypoints_total"][self._index[a]]),
                    "crashed": bool(i["crashed"][self._index[a]]),
                    "completed": bool(i["completed"][self._index[a]]),
                    "distance_flown_m": float(i["distance_flown_m"][self._index[a]])}
                for a in agents}
