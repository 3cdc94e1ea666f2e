"""Runs and studies: `uavca simulate` and `uavca study`, from Python."""

import json
import os
import warnings
from dataclasses import dataclass, field

from uavca import _uavca
from uavca._uavca import Scenario
from uavca.options import sets

#: The columns of each array of Result.trajectories.
TRAJECTORY_COLUMNS = ("time_s", "x_m", "y_m", "heading_rad")
#: What Result.phases' numbers mean.
PHASES = ("cruise", "avoiding", "crashed", "done")


@dataclass
class Result:
    """One run: metrics, a dict with the keys of `uavca simulate --json` (docs/metrics.md);
    uavs, its per-UAV rows as a pandas DataFrame; trajectories, one (T, 4) numpy array per UAV
    (TRAJECTORY_COLUMNS), and phases, one array of PHASES indices per UAV, sample by sample."""

    planner: str
    metrics: dict
    trajectories: list = field(default_factory=list, repr=False)
    phases: list = field(default_factory=list, repr=False)
    notes: list = field(default_factory=list, repr=False)

    @property
    def uavs(self):
        import pandas

        return pandas.DataFrame(self.metrics["uavs"])

    def __repr__(self):
        m = self.metrics
        return (f"<uavca.Result {self.planner}: {m['crashes']} crashes, {m['conflicts']} "
                f"conflicts, survival {m['survival_rate']:.3f}, {m['missions_completed']} missions "
                f"completed>")


def _scenario(scenario, preset, params):
    if isinstance(scenario, Scenario):
        return scenario, "scenario"
    if isinstance(scenario, (str, os.PathLike)):
        path = os.fspath(scenario)
        # The planner's parameters are the run's, not the file's concern.
        return _uavca.Scenario._load(path, preset, sets(params), True), path
    raise TypeError(f"scenario: expected a uavca.Scenario or a file's path, got "
                    f"{type(scenario).__name__}")


def simulate(scenario, planner="astar-conservative", preset="thesis", params=None, *,
             threads=1, trajectories=True, trace=None, html=None):
    """Flies a scenario (a uavca.Scenario or a file's path) with one planner, as
    `uavca simulate FILE --planner P --preset PRESET --set k=v ...` does, and returns its
    Result. planner: a registered name or a planner written in Python (uavca.planning).
    params: {"key": value} for the preset's and the planner's parameters. threads: as
    --threads. trajectories=False records none (a little faster). trace, html: write the trace
    file or the replay page, as --trace and --html do."""
    scenario, source = _scenario(scenario, preset, params)
    out = _uavca._simulate(scenario, planner, preset, sets(params), int(threads),
                           bool(trajectories), "" if trace is None else os.fspath(trace),
                           "" if html is None else os.fspath(html), source)
    for note in out["notes"]:
        warnings.warn(note, stacklevel=2)
    return Result(out["metrics"]["planner"], out["metrics"], out.get("trajectories", []),
                  out.get("phases", []), out["notes"])


@dataclass
class StudyResult:
    """A study's folder and its results as pandas DataFrames: runs (runs.csv, one row a run) and
    uavs (uavs.csv, one row a UAV of a run), with the columns of columns.json."""

    folder: str
    runs: object = field(repr=False)
    uavs: object = field(repr=False)

    @property
    def settings(self):
        """study.json: the seed, preset, grid and planners."""
        with open(os.path.join(self.folder, "study.json"), encoding="utf-8") as f:
            return json.load(f)


def study(planners=None, uavs=None, fields=None, scenarios=None, seed=None, *, jobs=None,
          out=None, preset="thesis", params=None, courses=None, shard=None, report=False,
          check=False):
    """Runs a study as `uavca study` does, into `out` (resuming what is stored there), and
    returns its results. Every argument is the command's option of the same name; left out, the
    command's default (with preset="compare", the comparison study's). planners may hold
    planners written in Python beside registered names: their runs are stored under their
    names. report=True also writes the figures and report.md (the command's default; here off).
    A KeyboardInterrupt stops the study between batches; what is stored stays, and the same
    call resumes."""
    planners = [] if planners is None else list(planners)
    status, folder = _uavca._study(
        planners, None if uavs is None else [int(n) for n in uavs],
        None if fields is None else [float(f) for f in fields],
        None if scenarios is None else int(scenarios), None if seed is None else int(seed),
        None if jobs is None else int(jobs), None if out is None else os.fspath(out),
        "" if shard is None else str(shard), "" if courses is None else os.fspath(courses),
        bool(report), bool(check), preset, sets(params))
    if status != 0:
        raise RuntimeError(f"the study in {folder} ended with exit status {status} (its messages "
                           f"are above)")
    import pandas

    return StudyResult(folder, pandas.read_csv(os.path.join(folder, "runs.csv")),
                       pandas.read_csv(os.path.join(folder, "uavs.csv")))
