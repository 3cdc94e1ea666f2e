"""uavca.study runs `uavca study`: the same store, the same runs, DataFrames of its CSVs, and
planners written in Python flown beside the registry's."""

import pandas
import pytest

import uavca

GRID = dict(uavs=[2, 4], fields=[500], scenarios=3, seed=5, jobs=2)


class Straight:
    """Flies straight at its goal while it avoids."""

    name = "straight"

    def decide(self, observation):
        return None


@pytest.fixture(scope="module")
def studied(tmp_path_factory):
    out = tmp_path_factory.mktemp("study") / "ours"
    return uavca.study(planners=["none", "orca", Straight()], out=out, **GRID)


def test_the_runs_are_the_command_lines(cli, studied, tmp_path):
    cli("study", "--planners", "none,orca", "--uavs", "2,4", "--fields", 500, "--scenarios", 3,
        "--seed", 5, "--jobs", 2, "--out", tmp_path / "theirs", "--no-report")
    theirs = pandas.read_csv(tmp_path / "theirs" / "runs.csv")
    ours = studied.runs[studied.runs["planner"] != "straight"].reset_index(drop=True)
    timing = [c for c in theirs.columns if "time_ms" in c or c.endswith("_wall_s")]
    assert list(ours.columns) == list(theirs.columns)
    pandas.testing.assert_frame_equal(ours.drop(columns=timing), theirs.drop(columns=timing))


def test_the_python_planner_has_its_runs_and_rows(studied):
    runs, uavs = studied.runs, studied.uavs
    assert len(runs) == 3 * 2 * 3  # planners x UAV counts x scenarios
    straight = runs[runs["planner"] == "straight"]
    assert len(straight) == 6 and straight["planner_calls"].sum() > 0
    assert set(straight["policy_work_unit"].dropna()) <= {"decisions"}
    assert len(uavs) == 3 * 3 * (2 + 4)
    about = studied.settings["planner_info"]
    assert about["straight"] == {"colour": "", "family": "velocity policy",
                                 "source": "written in Python"}
    assert studied.settings["planners"] == ["none", "orca", "straight"]


def test_a_python_planner_flies_in_a_study_as_it_flies_alone(studied):
    run = studied.runs[(studied.runs["planner"] == "straight") & (studied.runs["uavs"] == 4)].iloc[0]
    seed = int(run["scenario_seed"])
    alone = uavca.simulate(uavca.generate(4, 500, seed), Straight(), trajectories=False)
    assert alone.metrics["crashes"] == run["crashes"]
    assert alone.metrics["conflicts"] == run["conflicts"]
    assert alone.metrics["deviation_ratio_mean"] == pytest.approx(run["deviation_ratio_mean"])


def test_the_same_call_again_runs_nothing_and_returns_the_same(studied, capfd):
    again = uavca.study(planners=["none", "orca", Straight()], out=studied.folder, **GRID)
    assert "0 to do" in capfd.readouterr().err
    pandas.testing.assert_frame_equal(again.runs, studied.runs)


def test_bad_studies_are_refused_as_the_command_line_refuses_them(cli, tmp_path):
    class Clash:
        name = "orca"

        def decide(self, observation):
            return None

    with pytest.raises(uavca.InputError, match="'orca' is a registered planner's"):
        uavca.study(planners=[Clash()], out=tmp_path / "x", **GRID)
    Clash.name = "Not A Name"
    with pytest.raises(uavca.InputError, match="lower-case letters, digits and '-'"):
        uavca.study(planners=[Clash()], out=tmp_path / "x", **GRID)
    done = cli("study", "--planners", "nope", "--out", tmp_path / "y", check=False)
    with pytest.raises(uavca.InputError) as raised:
        uavca.study(planners=["nope"], out=tmp_path / "y")
    assert "uavca: " + str(raised.value) == done.stderr.strip()
    assert not (tmp_path / "y").exists()


def test_an_exception_in_a_python_planner_stops_the_study_and_reaches_the_caller(tmp_path):
    class Failing:
        name = "failing"

        def decide(self, observation):
            raise RuntimeError("the policy gave up at " + str(observation["time_s"]))

    with pytest.raises(RuntimeError, match="the policy gave up at") as raised:
        uavca.study(planners=["none", Failing()], out=tmp_path / "f", **GRID)
    assert "decide" in [entry.name for entry in raised.traceback]


def test_a_python_planners_study_is_checked_and_reported_as_the_command_line_reports_one(tmp_path):
    done = uavca.study(planners=["none", Straight()], uavs=[4], fields=[500], scenarios=2,
                       jobs=2, out=tmp_path / "r", report=True, check=True)
    folder = tmp_path / "r"
    assert (folder / "report.md").is_file() and (folder / "index.html").is_file()
    # The worst runs are flown again for their replays, the Python planner's among them.
    replays = sorted(p.name for p in (folder / "replays").iterdir())
    assert any(name.endswith("-straight.html") for name in replays), replays
    assert len(done.runs) == 4
