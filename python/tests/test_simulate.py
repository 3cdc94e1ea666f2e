"""uavca.simulate flies as `uavca simulate` flies: the same metrics for the same scenario,
planner and parameters, and the trajectories the trace file holds."""

import json
import warnings

import numpy as np
import pytest

import uavca
from conftest import cli_metrics, same_metrics


@pytest.fixture(scope="module")
def scenario_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("s") / "s.json"
    uavca.generate(16, 500, 3).save(path)
    return path


@pytest.mark.parametrize("planner, params", [
    ("none", {}),
    ("astar-conservative", {}),
    ("astar-conservative", {"astar.alpha": 2}),
    ("astar-aggressive", {}),
    ("orca", {"orca.radius_m": 20}),
    ("cooperative", {}),
    ("apf", {"apf.influence_m": 80}),
    ("sipp", {"conflict_distance_m": 20}),
])
def test_the_modules_metrics_are_the_command_lines(cli, scenario_file, planner, params):
    sets = [a for k, v in params.items() for a in ("--set", f"{k}={v}")]
    theirs = cli_metrics(cli, scenario_file, "--planner", planner, *sets)
    ours = uavca.simulate(uavca.Scenario.load(scenario_file), planner, params=params)
    assert same_metrics(ours.metrics, theirs) == []
    # A file's path flies the same.
    assert same_metrics(uavca.simulate(scenario_file, planner, params=params).metrics, theirs) == []


def test_a_preset_and_a_world_value_over_the_scenarios_fly_as_the_command_line(cli, scenario_file):
    theirs = cli_metrics(cli, scenario_file, "--planner", "orca", "--preset", "compare",
                         "--set", "speed_mps=7")
    ours = uavca.simulate(uavca.Scenario.load(scenario_file), "orca", preset="compare",
                          params={"speed_mps": 7})
    assert same_metrics(ours.metrics, theirs) == []
    assert ours.metrics["duration_s"] < uavca.simulate(scenario_file, "orca").metrics["duration_s"]


def test_what_the_command_line_says_of_a_run_is_a_warning(cli, scenario_file):
    said_there = cli("simulate", scenario_file, "--planner", "none", "--preset", "auburn").stderr
    with warnings.catch_warnings(record=True) as said:
        warnings.simplefilter("always")
        uavca.simulate(scenario_file, "none", preset="auburn", trajectories=False)
    ours = [str(w.message) for w in said]
    assert len(ours) == 2
    assert ["uavca: " + m for m in ours] == said_there.strip().split("\n")


def test_the_trajectories_are_the_trace_files_samples(cli, scenario_file, tmp_path):
    cli("simulate", scenario_file, "--planner", "astar-conservative", "--trace", tmp_path / "t.json")
    trace = json.loads((tmp_path / "t.json").read_text())
    ours = uavca.simulate(scenario_file, "astar-conservative")
    assert len(ours.trajectories) == len(trace["uavs"]) == 16
    for track, phases, theirs in zip(ours.trajectories, ours.phases, trace["uavs"]):
        samples = theirs["samples"]
        assert track.dtype == np.float64 and track.shape[1] == 4
        assert np.all(np.diff(track[:, 0]) > 0)
        # Ours are every tick; the file's, every decision step, its positions to the millimetre.
        at = np.searchsorted(track[:, 0], np.array(samples["t"]) - 1e-9)
        np.testing.assert_allclose(track[at, 0], samples["t"], atol=1e-9)
        np.testing.assert_allclose(track[at, 1], samples["x"], atol=5e-4)
        np.testing.assert_allclose(track[at, 2], samples["y"], atol=5e-4)
        np.testing.assert_allclose(np.degrees(track[at, 3]), samples["heading_deg"], atol=5e-3)
        assert [uavca.runs.PHASES[p] for p in phases[at]] == samples["phase"]


def test_the_per_uav_rows_are_a_dataframe_of_the_metrics_uavs(scenario_file):
    r = uavca.simulate(scenario_file, "orca", trajectories=False)
    assert r.trajectories == []
    rows = r.uavs
    assert len(rows) == 16 and list(rows["id"]) == [f"u{i}" for i in range(16)]
    assert rows["distance_flown_m"].sum() == pytest.approx(
        sum(u["distance_flown_m"] for u in r.metrics["uavs"]))


def test_threads_change_nothing_but_timings(scenario_file):
    one = uavca.simulate(scenario_file, "astar-conservative", threads=1, trajectories=False)
    two = uavca.simulate(scenario_file, "astar-conservative", threads=2, trajectories=False)
    assert same_metrics(one.metrics, two.metrics) == []


def test_the_replay_page_and_the_trace_are_written(cli, scenario_file, tmp_path):
    uavca.simulate(scenario_file, "orca", html=tmp_path / "r.html", trace=tmp_path / "t.json")
    assert (tmp_path / "r.html").read_text().startswith("<!DOCTYPE html>")
    assert cli("check", tmp_path / "t.json").returncode == 0


def test_bad_names_and_values_are_refused_with_the_command_lines_messages(cli, scenario_file):
    for planner, params in [("no-such", {}), ("orca", {"orca.radius_m": -1}),
                            ("orca", {"nonsense": 1}), ("none", {"astar.alpha": 2})]:
        sets = [a for k, v in params.items() for a in ("--set", f"{k}={v}")]
        done = cli("simulate", scenario_file, "--planner", planner, *sets, check=False)
        assert done.returncode == 2
        with pytest.raises(uavca.InputError) as raised:
            uavca.simulate(scenario_file, planner, params=params)
        assert "uavca: " + str(raised.value) == done.stderr.strip()
    with pytest.raises(uavca.InputError, match="unknown preset"):
        uavca.simulate(scenario_file, "none", preset="nope")
    with pytest.raises(TypeError, match="params"):
        uavca.simulate(scenario_file, "none", params=["orca.radius_m=3"])
    with pytest.raises(TypeError, match="scenario"):
        uavca.simulate(42, "none")
    with pytest.raises(ValueError, match="threads"):
        uavca.simulate(scenario_file, "none", threads=0)
