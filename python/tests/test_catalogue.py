"""uavca.planners() and uavca.params() are `uavca planners --json` and `uavca params --json`."""

import json

import uavca


def test_planners_are_the_registry_as_the_command_line_lists_it(cli):
    ours = uavca.planners()
    assert ours == json.loads(cli("planners", "--json").stdout)
    orca = next(p for p in ours if p["name"] == "orca")
    radius = next(p for p in orca["params"] if p["name"] == "orca.radius_m")
    assert set(radius) == {"name", "unit", "range", "default", "doc"}
    assert {p["name"] for p in ours} >= {"none", "astar-conservative", "orca", "cooperative"}


def test_params_are_the_presets_as_the_command_line_lists_them(cli):
    assert uavca.params("compare", {"speed_mps": 7}) == json.loads(
        cli("params", "--preset", "compare", "--set", "speed_mps=7", "--json").stdout)
