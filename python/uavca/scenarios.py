"""Scenarios: generated as the thesis draws them (4.1), read from files, or built from lists and
numpy arrays, every one read and checked as the command line reads a scenario file."""

import json
import os

from uavca import _uavca
from uavca._uavca import Scenario
from uavca.options import sets


def generate(uavs=16, field_m=None, seed=1, *, density_per_km2=None, preset="thesis", params=None):
    """A thesis scenario, as `uavca generate --uavs N --field F --seed S` writes it: each UAV a
    random start and waypoints one leg apart. The n-UAV scenario of a seed is the first n UAVs of
    any larger one. field_m defaults to 500; density_per_km2 sets it instead (UAVs per square
    kilometre)."""
    return _uavca._generate(int(uavs), None if field_m is None else float(field_m),
                            None if density_per_km2 is None else float(density_per_km2),
                            int(seed), preset, sets(params))


def _load(path, preset="thesis", params=None):
    """The scenario of a file: a scenario file (JSON) or a test bed's .course file, read as
    `uavca simulate FILE --preset P --set ...` reads it."""
    return _uavca.Scenario._load(os.fspath(path), preset, sets(params), False)


def _build(uavs, field_m=None, cell_m=None, speed_mps=None, max_turn_rate_dps=None, *,
           preset="thesis", params=None):
    """A scenario from a list of UAVs, each a dict with the keys of a scenario file's UAV: id,
    start [x, y], waypoints [[x, y], ...], and optionally heading_deg, speed_mps,
    max_turn_rate_dps and cooperative. Lists, tuples and numpy arrays are all taken. Checked as
    a file is: a bad value is an InputError naming the UAV and the field."""
    document = {"uavs": list(uavs)}
    field = {k: v for k, v in (("size_m", field_m), ("cell_m", cell_m)) if v is not None}
    uav = {k: v for k, v in (("speed_mps", speed_mps), ("max_turn_rate_dps", max_turn_rate_dps))
           if v is not None}
    if field:
        document["field"] = field
    if uav:
        document["uav"] = uav
    return _uavca.Scenario._from_document(document, "scenario", preset, sets(params))


def _from_arrays(starts, waypoints, field_m=None, *, ids=None, headings_deg=None,
                 cooperative=None, cell_m=None, speed_mps=None, max_turn_rate_dps=None,
                 preset="thesis", params=None):
    """A scenario from arrays: starts (n, 2); waypoints (n, k, 2), or a list of n (k_i, 2)
    arrays; ids (default u0, u1, ...); headings_deg (n,), NaN for "toward the first waypoint";
    cooperative (n,) of bools."""
    n = len(starts)
    if len(waypoints) != n:
        raise _uavca.InputError(f"waypoints: {len(waypoints)} missions for {n} starts")
    ids = [f"u{i}" for i in range(n)] if ids is None else list(ids)
    if len(ids) != n:
        raise _uavca.InputError(f"ids: {len(ids)} ids for {n} starts")
    uavs = []
    for i in range(n):
        uav = {"id": ids[i], "start": starts[i], "waypoints": waypoints[i]}
        if headings_deg is not None and headings_deg[i] == headings_deg[i]:  # NaN: left out
            uav["heading_deg"] = headings_deg[i]
        if cooperative is not None:
            uav["cooperative"] = bool(cooperative[i])
        uavs.append(uav)
    return _build(uavs, field_m, cell_m, speed_mps, max_turn_rate_dps, preset=preset,
                  params=params)


def _to_dict(self):
    """The scenario as the dict of its file."""
    return json.loads(self.to_json())


Scenario.load = staticmethod(_load)
Scenario.build = staticmethod(_build)
Scenario.from_arrays = staticmethod(_from_arrays)
Scenario.to_dict = _to_dict


def _save(self, path):
    """Writes the scenario file (JSON), as `uavca generate -o PATH` does."""
    self._save(os.fspath(path))


Scenario.save = _save
