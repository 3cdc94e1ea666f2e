"""Scenarios from Python are the command line's: generated, read, written and checked alike."""

import json
import math

import numpy as np
import pytest

import uavca


def test_generate_writes_what_the_command_line_generates(cli, tmp_path):
    cli("generate", "--uavs", 16, "--field", 500, "--seed", 3, "-o", tmp_path / "g.json")
    ours = uavca.generate(uavs=16, field_m=500, seed=3)
    assert ours.to_json().strip() == (tmp_path / "g.json").read_text().strip()
    ours.save(tmp_path / "ours.json")
    assert (tmp_path / "ours.json").read_text() == (tmp_path / "g.json").read_text()


def test_generate_by_density_is_the_command_lines(cli, tmp_path):
    cli("generate", "--uavs", 8, "--density", 32, "--seed", 5, "-o", tmp_path / "d.json")
    ours = uavca.generate(8, density_per_km2=32, seed=5)
    assert ours.field_m == 500  # sqrt(8 / 32) km
    assert ours == uavca.Scenario.load(tmp_path / "d.json")


def test_a_smaller_scenario_of_a_seed_is_the_first_uavs_of_a_larger_one():
    big, small = uavca.generate(16, 500, 7), uavca.generate(4, 500, 7)
    assert small == big.first(4)
    np.testing.assert_array_equal(small.starts, big.starts[:4])


def test_load_and_save_round_trip(tmp_path):
    s = uavca.generate(5, 1000, 2)
    s.save(tmp_path / "s.json")
    back = uavca.Scenario.load(str(tmp_path / "s.json"))
    assert back == s and len(back) == 5 and back.field_m == 1000
    assert back.ids == [f"u{i}" for i in range(5)]
    assert back.to_dict()["field"] == {"size_m": 1000.0, "cell_m": 5.0}


def test_a_scenario_from_lists_and_one_from_arrays_are_the_same_file():
    starts = np.array([[50.0, 50.0], [450.0, 450.0]])
    waypoints = np.array([[[450.0, 450.0]], [[50.0, 50.0]]])
    a = uavca.Scenario.from_arrays(starts, waypoints, field_m=500)
    b = uavca.Scenario.build([
        {"id": "u0", "start": [50, 50], "waypoints": [[450, 450]]},
        {"id": "u1", "start": (450, 450), "waypoints": [(50, 50)]},
    ], field_m=500)
    assert a == b
    assert a.starts.tolist() == [[50, 50], [450, 450]]
    assert [w.tolist() for w in a.waypoints] == [[[450, 450]], [[50, 50]]]
    assert math.isnan(a.headings_deg[0])
    assert a.speeds_mps.tolist() == [5.0, 5.0]  # the thesis's Easy Star
    assert a.max_turn_rates_dps.tolist() == pytest.approx([22.0, 22.0])


def test_arrays_with_their_own_headings_ids_and_cooperation():
    s = uavca.Scenario.from_arrays([[10, 10], [20, 20], [30, 30]],
                                   [[[100, 100]], [[200, 200], [250, 250]], [[300, 300]]],
                                   field_m=500, ids=["a", "b", "c"],
                                   headings_deg=[90, np.nan, 180], cooperative=[True, False, True])
    assert s.ids == ["a", "b", "c"]
    assert s.headings_deg[0] == pytest.approx(90) and math.isnan(s.headings_deg[1])
    assert s.cooperative == [True, False, True]
    assert s.waypoints[1].shape == (2, 2)


def _cli_message(cli, tmp_path, document):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(document))
    done = cli("simulate", path, "--planner", "none", check=False)
    assert done.returncode == 2
    # "uavca: <file>: <where>: <what>"
    return done.stderr.strip().split(": ", 2)[2]


@pytest.mark.parametrize("uav, where", [
    ({"id": "b", "start": [600, 10], "waypoints": [[10, 10]]}, 'uavs[1] (id "b").start'),
    ({"id": "b", "start": [10, 10], "waypoints": []}, 'uavs[1] (id "b").waypoints'),
    ({"id": "u0", "start": [10, 10], "waypoints": [[20, 20]]}, 'uavs[1] (id "u0").id'),
    ({"id": "b", "start": [10, 10], "waypoints": [[20, 20]], "speed_mps": -1},
     'uavs[1] (id "b").speed_mps'),
    ({"id": "b", "start": [10, 10], "waypoints": [[20, 20]], "colour": "red"}, "uavs[1]"),
])
def test_bad_input_is_refused_as_the_command_line_refuses_it(cli, tmp_path, uav, where):
    document = {"field": {"size_m": 500}, "uavs": [
        {"id": "u0", "start": [10, 10], "waypoints": [[20, 20]]}, uav]}
    with pytest.raises(uavca.InputError) as raised:
        uavca.Scenario.build(document["uavs"], field_m=500)
    assert isinstance(raised.value, ValueError)
    ours = str(raised.value).split(": ", 1)[1]
    assert ours == _cli_message(cli, tmp_path, document)
    assert ours.startswith(where)


def test_a_nan_is_named_where_it_is():
    with pytest.raises(ValueError, match=r'uavs\[1\] \(id "u1"\)\.start\[0\]: not a finite number'):
        uavca.Scenario.from_arrays(np.array([[10.0, 10.0], [np.nan, 5.0]]),
                                   [[[20, 20]], [[30, 30]]], field_m=500)


def test_a_value_of_no_json_type_is_a_type_error():
    with pytest.raises(TypeError, match=r"uavs\[0\]\.start\[0\]"):
        uavca.Scenario.build([{"id": "a", "start": [object(), 1], "waypoints": [[2, 2]]}])


def test_the_generator_refuses_what_it_cannot_keep_as_the_command_line_does(cli, tmp_path):
    done = cli("generate", "--uavs", 300, "--field", 500, "-o", tmp_path / "x.json", check=False)
    assert done.returncode == 2
    with pytest.raises(uavca.InputError) as raised:
        uavca.generate(300, 500)
    assert "uavca: " + str(raised.value) == done.stderr.strip()
    with pytest.raises(ValueError, match="uavs must be at least 1"):
        uavca.generate(0)
    with pytest.raises(ValueError, match="not both"):
        uavca.generate(4, field_m=500, density_per_km2=10)


def test_a_missing_file_and_an_unwritable_one_are_named(tmp_path):
    with pytest.raises(uavca.InputError, match="no-such.json"):
        uavca.Scenario.load(tmp_path / "no-such.json")
    with pytest.raises(uavca.InputError, match="/proc"):
        uavca.generate(2).save("/proc/x.json")
