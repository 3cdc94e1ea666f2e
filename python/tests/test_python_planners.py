"""Planners written in Python fly like registered ones: asked as they are, flown under the same
guidance and kinematics, and checked, so that a bad answer is an error and never a crash."""

import math

import numpy as np
import pytest

import uavca
from conftest import same_metrics

TURN_LIMIT_RAD_S = math.radians(22.0)


@pytest.fixture(scope="module")
def crowded():
    return uavca.generate(16, 500, 3)


class PythonNone:
    """`none` again: asked when its UAV avoids, it keeps the mission."""

    name = "python-none"

    def plan(self, request):
        return None


def test_none_written_in_python_flies_as_the_built_in_none(crowded):
    ours = uavca.simulate(crowded, PythonNone())
    theirs = uavca.simulate(crowded, "none")
    assert ours.planner == "python-none"
    assert same_metrics(ours.metrics, theirs.metrics) == ["planner"]
    assert ours.metrics["planner_calls"] > 0  # it was asked, as none is
    for a, b in zip(ours.trajectories, theirs.trajectories):
        np.testing.assert_array_equal(a, b)


class Recorder:
    """Asks nothing of the flight: records what it is shown and flies straight at the goal."""

    def __init__(self):
        self.seen = []

    def decide(self, observation):
        self.seen.append(observation)
        return None


def own_frame(heading, v):
    """Metres ahead and to the right of a heading clockwise from north (x east, y north)."""
    ahead = v[..., 0] * math.sin(heading) + v[..., 1] * math.cos(heading)
    right = v[..., 0] * math.cos(heading) - v[..., 1] * math.sin(heading)
    return np.stack([ahead, right], axis=-1)


def test_the_observation_says_where_the_uav_and_its_intruders_are(crowded):
    recorder = Recorder()
    result = uavca.simulate(crowded, recorder)
    assert len(recorder.seen) == result.metrics["planner_calls"] > 0
    with_intruders = 0
    for o in recorder.seen:
        assert o["time_s"] == pytest.approx(round(o["time_s"] / o["step_s"]) * o["step_s"])
        # Where the trajectory has the UAV at that time, to the sample.
        track = result.trajectories[o["uav"]]
        i = int(np.argmin(abs(track[:, 0] - o["time_s"])))
        np.testing.assert_allclose(o["position_m"], track[i, 1:3], atol=1e-9)
        assert o["heading_rad"] == pytest.approx(track[i, 3], abs=1e-12)
        np.testing.assert_allclose(o["goal_own_m"],
                                   own_frame(o["heading_rad"], o["goal_m"] - o["position_m"]))
        n = len(o["intruder_ids"])
        assert o["intruders"].shape == o["intruders_world"].shape == (n, 4)
        assert o["uav"] not in o["intruder_ids"]
        if n == 0:
            continue
        with_intruders += 1
        world = o["intruders_world"]
        np.testing.assert_allclose(o["intruders"][:, :2],
                                   own_frame(o["heading_rad"], world[:, :2] - o["position_m"]),
                                   atol=1e-9)
        np.testing.assert_allclose(o["intruders"][:, 2:],
                                   own_frame(o["heading_rad"], world[:, 2:] - o["velocity_mps"]),
                                   atol=1e-9)
        # Intruders in the alert range only (the thesis's 175 m), each where its own track is.
        assert np.all(np.hypot(*o["intruders"][:, :2].T) <= 175.0 + 1e-9)
        for j, k in enumerate(o["intruder_ids"]):
            theirs = result.trajectories[k]
            at = int(np.argmin(abs(theirs[:, 0] - o["time_s"])))
            np.testing.assert_allclose(world[j, :2], theirs[at, 1:3], atol=1e-9)
    assert with_intruders > 0


class WildHeadings:
    """Commands a random heading every step: the UAVs may not fly what they cannot."""

    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)

    def decide(self, observation):
        return uavca.Command.heading(self.rng.uniform(-10, 10), hold_s=2)


def test_whatever_is_commanded_is_flown_within_the_turn_limit_at_the_uavs_speed(crowded):
    result = uavca.simulate(crowded, WildHeadings(1))
    assert result.metrics["policy_work"] == result.metrics["planner_calls"] > 0
    assert result.metrics["policy_work_unit"] == "decisions"
    for track in result.trajectories:
        dt = np.diff(track[:, 0])
        turned = np.abs((np.diff(track[:, 3]) + math.pi) % (2 * math.pi) - math.pi)
        assert np.all(turned <= TURN_LIMIT_RAD_S * dt + 1e-9)
        step = np.hypot(np.diff(track[:, 1]), np.diff(track[:, 2]))
        assert np.all(step <= 5.0 * dt + 1e-9)


class Quarter:
    """Commands a right angle to the right of where the UAV points."""

    def decide(self, observation):
        return uavca.Command.heading(observation["heading_rad"] + math.pi / 2, hold_s=5)


def test_a_heading_command_turns_the_uav_toward_it_at_the_turn_limit(crowded):
    recorder = Recorder()
    uavca.simulate(crowded, recorder)
    result = uavca.simulate(crowded, Quarter())
    first = recorder.seen[0]
    track = result.trajectories[first["uav"]]
    at = int(np.argmin(abs(track[:, 0] - first["time_s"])))
    # One second after the first decision (ten ticks), clockwise by the limit's 22 degrees.
    turned = (track[at + 10, 3] - track[at, 3]) % (2 * math.pi)
    assert turned == pytest.approx(TURN_LIMIT_RAD_S * 1.0, abs=1e-9)


class Answering:
    def __init__(self, answer, after=0):
        self.answer, self.after, self.calls = answer, after, 0

    def decide(self, observation):
        self.calls += 1
        return self.answer if self.calls > self.after else None


@pytest.mark.parametrize("answer, said", [
    (float("nan"), "a heading of nan"),
    (math.inf, "a heading of inf"),
    ("left", "'left'; a decision is None"),
    ([1.0, 2.0], r"\[1.0, 2.0\]; a decision is None"),
    (uavca.Command.turn(1.0), "a turn rate of 1 rad/s, beyond the UAV's 0.3839724354 rad/s"),
    (uavca.Command.heading(0.0, hold_s=1e9), "a hold_s of 1000000000 s"),
    (uavca.Command.heading(0.0, hold_s=-1), "a hold_s of -1 s"),
    ({"heading_rad": 1, "turn_rate_rad_s": 0}, "a dict with both of heading_rad and turn_rate_rad_s"),
    ({"heading_rad": "north"}, "a heading that is not a number"),
    (uavca.Command("sideways"), "a command of kind 'sideways'"),
])
def test_a_decision_no_uav_can_fly_is_an_error_naming_the_uav_and_the_time(crowded, answer, said):
    with pytest.raises(uavca.PlannerError,
                       match=r"^planner 'answering' \(Python\), UAV \d+ at [0-9.]+ s: "
                             r"decide\(\) returned " + said):
        uavca.simulate(crowded, Answering(answer, after=3))


class Pathing:
    def __init__(self, path):
        self.path = path

    def plan(self, request):
        return self.path


@pytest.mark.parametrize("path, said", [
    (np.zeros((2, 3)), r"an array of shape \(2, 3\)"),
    (np.zeros((0, 2)), r"an array of shape \(0, 2\)"),
    (np.zeros(4), r"an array of shape \(4\)"),
    ([[1.0, 2.0], [np.nan, 3.0]], "a path whose point 1 is \\(nan, 3\\)"),
    ("a path", "'a path'"),
    ({"x": 1}, "{'x': 1}"),
])
def test_a_path_no_uav_can_fly_is_an_error_naming_the_uav_and_the_time(crowded, path, said):
    with pytest.raises(uavca.PlannerError,
                       match=r"^planner 'pathing' \(Python\), UAV \d+ at [0-9.]+ s: plan\(\) "
                             r"returned (" + said + ")"):
        uavca.simulate(crowded, Pathing(path))


class Toward:
    """A path planner that flies through the field's centre to the goal."""

    def plan(self, request):
        return np.array([[request["field_m"] / 2] * 2, request["goal_m"]])


def test_a_python_path_is_flown(crowded):
    result = uavca.simulate(crowded, Toward())
    assert result.metrics["nodes_expanded"] == 0 and result.metrics["planner_calls"] > 0
    assert result.metrics["policy_work"] is None  # a path planner's work is its nodes


def broken_policy(observation):
    return 1 / 0


class Raising:
    def decide(self, observation):
        return broken_policy(observation)


def test_an_exception_raised_by_the_planner_reaches_the_caller_with_its_traceback(crowded):
    with pytest.raises(ZeroDivisionError) as raised:
        uavca.simulate(crowded, Raising())
    assert "broken_policy" in [entry.name for entry in raised.traceback]


def test_an_object_that_is_no_planner_is_a_type_error(crowded):
    class Neither:
        pass

    class Both:
        def decide(self, o):
            return None

        def plan(self, r):
            return None

    with pytest.raises(TypeError, match="this Neither has neither"):
        uavca.simulate(crowded, Neither())
    with pytest.raises(TypeError, match="this Both has both"):
        uavca.simulate(crowded, Both())
    with pytest.raises(uavca.InputError, match="takes its parameters itself"):
        uavca.simulate(crowded, Recorder(), params={"orca.radius_m": 20})
