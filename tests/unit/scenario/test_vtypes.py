"""The loader's extensions for imported networks: vehicle types, uncontrolled signals, routes that turn back."""

import csv
import json

import pytest

from sioux_marl import load_scenario
from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.identity import scenario_hash
from sioux_marl.scenario.scenario_json import assets_root


def edit_json(root, **changes):
    spec = json.loads((root / "scenario.json").read_text())
    spec.update(changes)
    (root / "scenario.json").write_text(json.dumps(spec))


def add_column(root, name, values):
    path = root / "od.csv"
    rows = list(csv.DictReader(path.open()))
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, [*rows[0], name], lineterminator="\n")
        w.writeheader()
        w.writerows({**r, name: v} for r, v in zip(rows, values))


def test_bundled_scenarios_have_no_types_and_every_signal_controlled():
    for name in ("sioux_falls", "paper_example"):
        s = load_scenario(name)
        assert s.vehicle_types == {} and s.uncontrolled_signals == ()
        assert all(od.vehicle_types == () for od in s.ods)
        assert s.content_hash == scenario_hash(assets_root() / name)


def test_vehicle_types_and_their_shares(scenario_copy):
    root = scenario_copy()
    edit_json(root, vehicle_types={"pkw": {"vClass": "passenger", "length": 4.3}, "lkw": {"vClass": "truck"}})
    add_column(root, "vehicle_types", ["pkw:3 lkw:1", ""])
    s = load_scenario(root)
    assert s.vehicle_types == {"pkw": {"vClass": "passenger", "length": "4.3"}, "lkw": {"vClass": "truck"}}
    assert s.od(1).vehicle_types == (("pkw", 0.75), ("lkw", 0.25)) and s.od(2).vehicle_types == ()


@pytest.mark.parametrize(
    ("types", "cell", "field", "message"),
    [
        ({"a b": {}}, "", "vehicle_types.a b", "not a usable vType id"),
        ({"pkw": {"id": "x"}}, "", "vehicle_types.pkw", "not a vType attribute name"),
        ({"pkw": {"length": [1]}}, "", "vehicle_types.pkw", "must be a string or a finite number"),
        ({"pkw": 3}, "", "vehicle_types.pkw", "must be a JSON object"),
        ({"pkw": {}}, "lkw", "vehicle_types", "unknown vehicle type 'lkw'"),
        ({"pkw": {}}, "pkw:x", "vehicle_types", "'x' is not a number"),
        ({"pkw": {}}, "pkw pkw", "vehicle_types", "listed twice"),
        ({"pkw": {}}, "pkw:0", "vehicle_types", "sum to 0"),
    ],
)
def test_bad_vehicle_types_name_the_field(scenario_copy, types, cell, field, message):
    root = scenario_copy()
    edit_json(root, vehicle_types=types)
    add_column(root, "vehicle_types", [cell, ""])
    with pytest.raises(ScenarioError, match=message) as err:
        load_scenario(root)
    assert err.value.field == field


def test_uncontrolled_signals_need_no_phases(scenario_copy):
    root = scenario_copy()
    rows = [r for r in csv.DictReader((root / "signals.csv").open()) if r["junction"] != "3"]
    with (root / "signals.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    with pytest.raises(ScenarioError, match=r"traffic lights without phases: \['3'\]"):
        load_scenario(root)
    edit_json(root, uncontrolled_signals=["3"])
    s = load_scenario(root)
    assert s.uncontrolled_signals == ("3",) and "signal_3" not in s.signal_ids
    for bad, why in ((["1"], "has phases in signals.csv"), (["Z"], "is not a traffic light"), ("3", "must be a list")):
        edit_json(root, uncontrolled_signals=bad)
        with pytest.raises(ScenarioError, match=why) as err:
            load_scenario(root)
        assert err.value.field == "uncontrolled_signals" and err.value.file.endswith("scenario.json")


def set_routes(root, routes):
    path = root / "od.csv"
    rows = list(csv.DictReader(path.open()))
    rows[0]["routes"] = routes
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def test_a_route_may_revisit_a_node_but_not_an_edge(scenario_copy):
    root = scenario_copy()
    set_routes(root, "O1 1 2 3 6 D1|O1 1 2 5 4 1 2 3 6 D1")  # along 1_2 twice
    with pytest.raises(ScenarioError, match="uses an edge twice") as err:
        load_scenario(root)
    assert err.value.field == "routes"
    set_routes(root, "O1 1 2 3 6 D1|O1 1 4 5 2 1 2 3 6 D1")  # through nodes 1 and 2 twice, each edge once
    assert len(load_scenario(root).od(1).routes) == 2
