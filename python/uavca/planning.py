"""The planners: the registry's, and how to write one in Python.

A velocity policy is an object with ``decide(observation)``, asked at every decision step while
its UAV avoids (as the registry's velocity policies are). A path planner is an object with
``plan(request)``, asked when its UAV avoids and at each re-plan. Either is passed where a
planner's name goes: ``uavca.simulate(s, planner=MyPolicy())``,
``uavca.study(planners=["orca", MyPolicy()])``. The one object decides for every UAV of a run
(``observation["uav"]`` says which); it is named by its ``name`` attribute, or its class's name
in lower case. The UAV flies the answer under its own guidance and kinematics, as it flies a
registered planner's.

The observation (and the request, which adds ``field_m``, ``cell_m``, ``acceptance_radius_m``
and ``traffic_density_per_km2``) is a dict:

- ``uav`` (int, the scenario's index), ``time_s``, ``step_s`` (the decision step);
- ``position_m`` (2,), metres east and north of the field's south-west corner;
  ``heading_rad``, clockwise from north; ``velocity_mps`` (2,); ``speed_mps``;
  ``max_turn_rate_rad_s``;
- ``goal_m`` (2,), the next waypoint; ``goal_own_m`` (2,), the same in the UAV's own frame
  (metres ahead, metres to the right); ``later_waypoints_m`` (k, 2), the mission after it;
- ``intruders`` (n, 4), the intruders in conflict range in the own frame: ahead_m, right_m, and
  their velocity relative to the UAV's, ahead and right; ``intruders_world`` (n, 4): x_m, y_m,
  vx_mps, vy_mps; ``intruder_ids`` (n,), their scenario indices; ``intruder_cooperative`` (n,).

``decide`` answers with None (fly straight at the goal), a heading in radians (held one decision
step), a :class:`Command`, or a dict with ``heading_rad`` or ``turn_rate_rad_s`` and optionally
``hold_s``. A command is flown as a path the UAV's pure pursuit follows 10 m ahead (path_lookahead_m), as
the registered policies' are: a turn held for one step (5 m of arc) is mostly cut; hold a turn
two steps or more. ``plan`` answers with an (m, 2) array of points to fly through to the goal, or None
(fly the mission). Anything else, a NaN or a turn beyond the UAV's limit, raises
uavca.PlannerError naming the planner, the UAV and the time; an exception raised by your code
reaches the caller as it was raised.
"""

from dataclasses import dataclass

from uavca import _uavca
from uavca.options import sets


@dataclass(frozen=True)
class Command:
    """What a velocity policy commands for the next decision step (plan/velocity_policy.hpp).

    kind is "to_goal" (straight at the next waypoint), "heading" (turn to heading_rad within
    the turn rate and hold it) or "turn" (a constant-rate turn at turn_rate_rad_s, clockwise
    positive). hold_s: for how long, in seconds (None: one decision step).
    """

    kind: str = "to_goal"
    heading_rad: float = 0.0
    turn_rate_rad_s: float = 0.0
    hold_s: float = None

    @classmethod
    def to_goal(cls):
        return cls("to_goal")

    @classmethod
    def heading(cls, heading_rad, hold_s=None):
        return cls("heading", heading_rad=heading_rad, hold_s=hold_s)

    @classmethod
    def turn(cls, turn_rate_rad_s, hold_s=None):
        return cls("turn", turn_rate_rad_s=turn_rate_rad_s, hold_s=hold_s)


def planners():
    """Every registered planner: a list of dicts with its name, summary, source, family,
    work_unit, plans_independently, colour, and params (each with name, unit, range, default and
    doc), as `uavca planners --json` prints them."""
    return _uavca._planners()


def params(preset="thesis", params=None):
    """The preset's simulation parameters with their values (what params= can set besides a
    planner's own), as `uavca params --json` prints them."""
    return _uavca._params(preset, sets(params))
