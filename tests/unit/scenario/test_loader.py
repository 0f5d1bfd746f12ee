import csv
import json

import pytest

from sioux_marl import available_scenarios, load_scenario
from sioux_marl.errors import ScenarioError, UnknownScenarioError


def rewrite(path, edit):
    rows = list(csv.DictReader(path.open()))
    fields = list(rows[0])
    edit(rows)
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fields, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def test_bundled_scenarios():
    assert available_scenarios() == ("paper_example", "sioux_falls")


def test_sioux_falls_loads_frozen_and_sorted():
    s = load_scenario("sioux_falls")
    assert s.horizon_s == 3600 and s.period_s == 360 and s.n_periods == 10
    assert len(s.ods) == 26 and [o.index for o in s.ods] == list(range(1, 27))
    assert sum(len(o.routes) for o in s.ods) == 38
    assert s.signal_ids == tuple(f"signal_{j}" for j in (4, 6, 8, 9, 10, 11, 12, 14, 15, 16, 17, 18, 19, 20, 21, 22, 24))
    assert s.profiles[1] == (0.3, 0.5, 0.4, 0.3, 0.8, 0.9, 1.0, 0.9, 0.7, 0.2)
    od3 = s.od(3)
    assert od3.origin == "e1" and od3.destination == "e7" and od3.peak_flow == 360 and od3.profile == 3
    assert od3.predefined.edges == ("e1_1", "1_3", "3_4", "4_5", "5_6", "6_8", "8_7", "7_e7")
    with pytest.raises(AttributeError):
        s.name = "x"


def test_phase_counts_by_intersection_type():
    s = load_scenario("sioux_falls")
    legs = {sig.junction: len({lane.rsplit("_", 1)[0] for lane in sig.approach_lanes}) for sig in s.signals}
    for sig in s.signals:
        assert len(sig.phases) == {3: 2, 4: 4, 5: 5}[legs[sig.junction]], sig.junction
    assert sorted((j for j, n in legs.items() if n == 4), key=int) == ["8", "11", "15", "16", "20", "22"]
    assert [j for j, n in legs.items() if n == 5] == ["10"]


def test_unknown_scenario_lists_choices():
    with pytest.raises(UnknownScenarioError, match="paper_example"):
        load_scenario("nope")


def test_scenario_from_folder(scenario_copy):
    assert load_scenario(scenario_copy()).name == "paper_example"


@pytest.mark.parametrize(
    ("file", "edit", "field", "message"),
    [
        ("od.csv", lambda rows: rows[0].update(routes="O1 1 2 9 6 D1"), "routes", "unknown node '9'"),
        ("od.csv", lambda rows: rows[0].update(routes="O1 1 3 6 D1"), "routes", "not a path on the network: no edge '1' -> '3'"),
        ("od.csv", lambda rows: rows[1].update(routes=""), "routes", "OD 2 has no route"),
        ("od.csv", lambda rows: rows[1].update(index="1"), "index", "duplicate OD index 1"),
        ("od.csv", lambda rows: rows[0].update(origin="X"), "origin", "unknown node 'X'"),
        ("od.csv", lambda rows: rows[0].update(profile="7"), "profile", "unknown profile 7"),
        ("od.csv", lambda rows: rows[0].update(peak_flow_veh_h="lots"), "peak_flow_veh_h", "not a number"),
        ("profiles.csv", lambda rows: rows[0].update(p10=""), "profile", "has 9 ratios, expected 10"),
        ("profiles.csv", lambda rows: rows[1].update(profile="1"), "profile", "duplicate profile 1"),
        ("signals.csv", lambda rows: rows[0].update(state="GGr"), "state", "has 3 signals but junction '1' controls 7 links"),
        ("signals.csv", lambda rows: rows[0].update(junction="Z"), "junction", "unknown traffic-light junction 'Z'"),
        ("signals.csv", lambda rows: rows[1].update(phase="0"), "phase", "duplicate phase 0 of junction '1'"),
        ("signals.csv", lambda rows: rows[0].update(state="ggrrGGx"), "state", "characters outside"),
    ],
)
def test_bad_file_names_file_row_field(scenario_copy, file, edit, field, message):
    root = scenario_copy()
    rewrite(root / file, edit)
    with pytest.raises(ScenarioError, match=message) as err:
        load_scenario(root)
    assert err.value.field == field
    assert err.value.file.endswith(file)
    assert f"field '{field}'" in str(err.value)


def test_error_row_is_the_data_row(scenario_copy):
    root = scenario_copy()
    rewrite(root / "od.csv", lambda rows: rows[1].update(routes="O2 2 4 D1"))
    with pytest.raises(ScenarioError, match=r"od.csv, row 2, field 'routes'"):
        load_scenario(root)


def test_missing_file_and_bad_json(scenario_copy):
    root = scenario_copy()
    (root / "profiles.csv").unlink()
    with pytest.raises(ScenarioError, match="profiles.csv: file not found"):
        load_scenario(root)
    (root / "scenario.json").write_text("{not json")
    with pytest.raises(ScenarioError, match="invalid JSON"):
        load_scenario(root)


def test_unreadable_network(scenario_copy):
    root = scenario_copy()
    (root / "network.net.xml").write_text("<net><edge")
    with pytest.raises(ScenarioError, match="not a readable SUMO network"):
        load_scenario(root)


def test_a_light_whose_links_skip_an_index_is_refused_unless_uncontrolled(scenario_copy):
    folder = scenario_copy("paper_example")
    net = folder / "network.net.xml"
    text = net.read_text()
    conn = 'via=":1_0_0" tl="1" linkIndex="0"'
    assert text.count(conn) == 1
    net.write_text(text.replace(conn, 'via=":1_0_0"'))  # SUMO numbers a light's links; here 0 is missing
    with pytest.raises(ScenarioError, match=r"traffic light '1' has no link numbered \[0\].*uncontrolled_signals") as err:
        load_scenario(folder)
    assert err.value.field == "junction"
    rows = (folder / "signals.csv").read_text().splitlines()
    (folder / "signals.csv").write_text("\n".join(r for r in rows if not r.startswith("1,")) + "\n")
    spec = json.loads((folder / "scenario.json").read_text())
    (folder / "scenario.json").write_text(json.dumps({**spec, "uncontrolled_signals": ["1"]}))
    assert "signal_1" not in load_scenario(folder).signal_ids


def test_halting_counts_in_scenario_json(scenario_copy):
    folder = scenario_copy("paper_example")
    spec = json.loads((folder / "scenario.json").read_text())
    assert load_scenario(folder).halting_counts == "per_second"  # absent: the per-second count
    (folder / "scenario.json").write_text(json.dumps({**spec, "halting_counts": "lane_data"}))
    assert load_scenario(folder).halting_counts == "lane_data"
    (folder / "scenario.json").write_text(json.dumps({**spec, "halting_counts": "e2"}))
    with pytest.raises(ScenarioError) as err:
        load_scenario(folder)
    assert err.value.field == "halting_counts" and "'per_second', 'lane_data'" in str(err.value)
