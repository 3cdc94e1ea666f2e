"""uavca from Python: the engine, its planners and its studies, as the command line runs them.

    import uavca
    s = uavca.generate(uavs=16, field_m=500, seed=3)
    r = uavca.simulate(s, planner="orca", params={"orca.radius_m": 20})
    r.metrics["survival_rate"], r.uavs, r.trajectories[0]

A planner is a registered one's name (uavca.planners()) or an object of your own: one with
decide(observation) is a velocity policy, one with plan(request) a path planner
(uavca.planning explains both). uavca.ParallelEnv is a multi-agent environment for learning,
in the shape of PettingZoo's Parallel API (uavca.env explains it). Errors in what you give are
uavca.InputError, a ValueError whose message names the field, the UAV or the parameter as the
command line's does.
"""

from uavca._uavca import InputError, PlannerError, Scenario, WriteError
from uavca.env import ParallelEnv
from uavca.planning import Command, params, planners
from uavca.runs import Result, StudyResult, simulate, study
from uavca.scenarios import generate

# Named where they are used from: a traceback says uavca.InputError, not uavca._uavca.InputError.
for _public in (InputError, PlannerError, Scenario, WriteError):
    _public.__module__ = "uavca"
del _public

__all__ = [
    "Command",
    "InputError",
    "ParallelEnv",
    "PlannerError",
    "Result",
    "Scenario",
    "StudyResult",
    "WriteError",
    "generate",
    "params",
    "planners",
    "simulate",
    "study",
]
