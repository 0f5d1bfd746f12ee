"""Importing a network with its route files into a scenario folder (sumolib only, no SUMO run).

The network is the bundled worked example; the demand is written here, late in the day as RESCO's
is, with every kind of element the importer reads."""

import csv
import filecmp
import json
import math

import pytest

import sioux_marl
from sioux_marl import load_scenario
from sioux_marl.cli import main
from sioux_marl.envs.config import episode_horizon
from sioux_marl.errors import ConfigError, ScenarioError
from sioux_marl.scenario.identity import scenario_hash
from sioux_marl.scenario.importer import import_network
from sioux_marl.scenario.od_table import expected_vehicles
from sioux_marl.scenario.scenario_json import assets_root

NET = assets_root() / "paper_example" / "network.net.xml"
T0 = 25_200  # 7:00
DEMAND = f"""<routes>
    <vType id="pkw" vClass="passenger" length="4.3"/>
    <vType id="lkw" vClass="truck" length="12"/>
    <routeDistribution id="alts">
        <route edges="O1_1 1_2 2_3 3_6 6_D1" probability="3"/>
        <route edges="O1_1 1_4 4_5 5_6 6_D1" probability="1"/>
    </routeDistribution>
    <flow id="f0" begin="{T0}" end="{T0 + 600}" vehsPerHour="360" route="alts" type="pkw"/>
    <flow id="f1" begin="{T0 + 300}" end="{T0 + 900}" number="30" from="O2_2" to="6_D1" type="lkw"/>
    <trip id="t0" depart="{T0 + 10}" from="O2_2" to="6_D1" type="pkw"/>
    <vehicle id="v0" depart="{T0 + 20}"><route edges="O2_2 2_5 5_6 6_D1"/></vehicle>
    <vehicle id="late" depart="{T0 + 5000}"><route edges="O2_2 2_5 5_6 6_D1"/></vehicle>
    <vehicle id="loop" depart="{T0 + 30}"><route edges="O1_1 1_2 2_5 5_4 4_1 1_2 2_3 3_6 6_D1"/></vehicle>
    <trip id="back" depart="{T0 + 40}" from="6_D1" to="O1_1"/>
    <person id="p" depart="{T0}"><walk edges="O1_1 1_2"/></person>
</routes>
"""


@pytest.fixture
def demand(tmp_path):
    path = tmp_path / "day.rou.xml"
    path.write_text(DEMAND)
    return path


def imported(tmp_path, demand, **options):
    out = tmp_path / options.pop("folder", "imported")
    return out, import_network(NET, [demand], out, end=T0 + 3600, **options)


def test_the_folder_loads_as_it_is_and_keeps_the_demand(tmp_path, demand):
    out, report = imported(tmp_path, demand)
    s = load_scenario(out)
    assert s.signal_ids == tuple(f"signal_{j}" for j in range(1, 7)) and s.fixed_yellow_s == 5.0
    assert s.horizon_s == 3600 and s.period_s == 300
    assert json.loads((out / "import_report.json").read_text()) == report
    spec = json.loads((out / "scenario.json").read_text())
    assert spec["import"]["time_origin_s"] == T0 and report["window"]["begin_s"] == T0
    by_edges = {tuple(r["edges"].split()): r for r in csv.DictReader((out / "od.csv").open())}
    o1, o2 = s.od(1), s.od(2)
    assert (o1.origin, o1.destination, o2.origin) == ("O1", "D1", "O2")
    assert set(by_edges) == {("O1_1", "6_D1"), ("O2_2", "6_D1")}
    # every vehicle of the window is kept, per period: 60 of f0, 30 + 2 on O2
    assert expected_vehicles(o1, s.profiles, s.period_s) == pytest.approx(60)
    assert expected_vehicles(o2, s.profiles, s.period_s) == pytest.approx(32)
    assert s.profiles[o1.profile][:3] == (1.0, 1.0, 0.0) and o1.peak_flow == pytest.approx(360)
    assert report["demand"]["vehicles_imported"] == pytest.approx(92)


def test_routes_from_the_file_or_the_fastest_paths(tmp_path, demand):
    out, report = imported(tmp_path, demand)
    s = load_scenario(out)
    o1, o2 = s.od(1), s.od(2)
    # O1's distribution gives two routes, the more likely first; no fastest paths added
    assert [r.nodes for r in o1.routes] == [("O1", "1", "2", "3", "6", "D1"), ("O1", "1", "4", "5", "6", "D1")]
    # O2: the file's one route (v0), then the fastest alternatives up to k = 3
    assert len(o2.routes) == 3 and o2.routes[0].nodes == ("O2", "2", "5", "6", "D1")
    assert report["routes"] == {
        "k": 3,
        "routed_ods": 2,
        "routes": 5,
        "from_file": 3,
        "fastest_paths": 2,
        "vehicles_moved_to_first_route": 15.0,  # f0's quarter on its second route
    }
    assert len(s.route_agents) >= 2 and report["agents"]["route"] == len(s.route_agents)


def test_vehicle_types_in_their_shares(tmp_path, demand):
    out, _ = imported(tmp_path, demand)
    s = load_scenario(out)
    assert s.vehicle_types == {
        "DEFAULT_VEHTYPE": {},
        "lkw": {"vClass": "truck", "length": "12"},
        "pkw": {"vClass": "passenger", "length": "4.3"},
    }
    assert s.od(1).vehicle_types == (("pkw", 1.0),)
    shares = dict(s.od(2).vehicle_types)
    assert shares["lkw"] == pytest.approx(30 / 32) and shares["pkw"] == shares["DEFAULT_VEHTYPE"] == pytest.approx(1 / 32)


def test_what_is_skipped_is_reported_with_its_reason(tmp_path, demand):
    _, report = imported(tmp_path, demand)
    skipped = report["demand"]["skipped"]
    assert skipped[f"departs outside the window [{T0}, {T0 + 3600}) s"]["example"] == '<vehicle id="late">'
    assert skipped["route uses an edge twice"]["vehicles"] == 1
    assert skipped["no path from the trip's 'from' to its 'to' edge for vClass passenger"]["example"] == '<trip id="back">'
    assert skipped["<person> is not vehicle demand"]["elements"] == 1


def test_options_override_what_is_inferred(tmp_path, demand):
    out, report = imported(tmp_path, demand, k=1, period_s=600, exclude_signals=["3"], begin=T0 + 300)
    s = load_scenario(out)
    assert s.period_s == 600 and s.uncontrolled_signals == ("3",) and "signal_3" not in s.signal_ids
    assert report["signals"]["uncontrolled"] == {"3": "excluded by the user"}
    assert len(s.od(2).routes) == 1 and len(s.od(1).routes) == 1 and s.route_agents == ()
    assert expected_vehicles(s.od(1), s.profiles, s.period_s) == pytest.approx(30)  # f0 from 7:05 on
    out, report = imported(tmp_path, demand, folder="one", ods=[("O2_2", "6_D1")])
    assert [len(od.routes) for od in load_scenario(out).ods] == [1, 3] and report["routes"]["routed_ods"] == 1
    out, report = imported(tmp_path, demand, folder="none", routed_ods=0)
    assert report["routes"]["routed_ods"] == 0 and load_scenario(out).route_agents == ()


def test_the_window_starts_with_the_demand_by_default(tmp_path, demand):
    out = tmp_path / "auto"
    report = import_network(NET, demand, out)
    assert report["window"]["begin_s"] == T0 and report["window"]["end_s"] == T0 + 5001  # after "late"
    assert load_scenario(out).horizon_s == 5100  # whole periods
    # the episode the env runs, and the one an evaluation records, is scenario.json's
    assert sioux_marl.parallel_env(out).config.num_steps == 5100 // 5 and episode_horizon(out) == 5100


def test_import_is_deterministic(tmp_path, demand):
    a, _ = imported(tmp_path, demand, folder="a", name="same")
    b, _ = imported(tmp_path, demand, folder="b", name="same")
    for f in ("scenario.json", "network.net.xml", "signals.csv", "od.csv", "profiles.csv"):
        assert filecmp.cmp(a / f, b / f, shallow=False), f
    assert scenario_hash(a) == scenario_hash(b) and filecmp.cmp(NET, a / "network.net.xml", shallow=False)


@pytest.mark.parametrize(
    ("element", "message"),
    [
        (
            '<vehicle id="v9" depart="1"><route edges="O1_1 nope"/></vehicle>',
            "<vehicle id=\"v9\">: edge 'nope' is not in the network",
        ),
        ('<vehicle id="v9" depart="1"><route edges="O1_1 2_3"/></vehicle>', "no connection from edge 'O1_1' to '2_3'"),
        ('<trip id="t9" depart="1" from="O1_1" to="Z"/>', "<trip id=\"t9\">: edge 'Z' is not in the network"),
    ],
)
def test_bad_demand_names_file_and_element(tmp_path, element, message):
    path = tmp_path / "bad.rou.xml"
    path.write_text(f"<routes>{element}</routes>")
    with pytest.raises(ScenarioError, match=message) as err:
        import_network(NET, [path], tmp_path / "out")
    assert err.value.file == str(path)


def test_bad_options(tmp_path, demand):
    with pytest.raises(ScenarioError, match="no demand in the window runs from and to the edges"):
        imported(tmp_path, demand, ods=[("O1_1", "1_2")])
    with pytest.raises(ScenarioError, match=r"excluded signals \['Q'\]") as err:
        imported(tmp_path, demand, exclude_signals=["Q"])
    assert err.value.file == str(NET)
    for kw in ({"k": 0}, {"period_s": 2.5}, {"routed_ods": -1}):
        with pytest.raises(ConfigError):
            imported(tmp_path, demand, **kw)
    with pytest.raises(ScenarioError, match="window .* is longer than a day"):
        import_network(NET, [demand], tmp_path / "x", begin=0, end=2 * 86_400)
    with pytest.raises(ScenarioError, match="not a readable SUMO network"):
        import_network(demand, [demand], tmp_path / "x")


def test_the_command_line_prints_and_writes_the_report(tmp_path, demand, capsys):
    out = tmp_path / "cli"
    argv = ["scenario", "import", str(NET), str(demand), "--out", str(out), "--end", str(T0 + 3600), "--k", "2"]
    assert main([*argv, "--od", "O2_2", "6_D1", "--exclude-signal", "4"]) == 0
    text = capsys.readouterr().out
    assert "5 controlled" in text and "4: excluded by the user" in text and "import_report.json" in text
    report = json.loads((out / "import_report.json").read_text())
    assert report["routes"]["k"] == 2 and math.isclose(report["demand"]["vehicles_imported"], 92)
    assert main(["scenario", "import", str(NET), "--out", str(out)]) == 2  # a network alone


def leftovers(folder):
    return sorted(p.name for p in folder.iterdir() if ".importing-" in p.name)


@pytest.mark.parametrize(
    "element, message",
    [
        (
            '<flow id="huge" begin="0" end="3600" number="1000000" from="O1_1" to="6_D1"/>',
            r"from edge 'O1_1' to '6_D1' \(<flow id=\"huge\"> and 0 more\) peaks at 1e\+06 veh/h in a 300 s period, "
            r"above the 100,000",
        ),
        (  # two ODs, each under the cap of one OD, together above it: that is allowed
            '<flow id="a" begin="0" end="3600" vehsPerHour="90000" from="O1_1" to="6_D1"/>'
            '<flow id="b" begin="0" end="3600" vehsPerHour="90000" from="O2_2" to="6_D1"/>',
            None,
        ),
    ],
)
def test_the_loaders_caps_are_checked_on_the_source_and_nothing_is_written(tmp_path, element, message):
    path = tmp_path / "big.rou.xml"
    path.write_text(f"<routes>{element}</routes>")
    out = tmp_path / "out"
    if message is None:  # under the caps: it imports
        import_network(NET, [path], out)
        assert load_scenario(out).horizon_s == 3600 and leftovers(tmp_path) == []
        return
    with pytest.raises(ScenarioError, match=message) as err:
        import_network(NET, [path], out)
    assert err.value.file == str(path) and "od.csv" not in str(err.value)
    assert not out.exists() and leftovers(tmp_path) == []


def test_the_total_cap_is_checked_on_the_source(tmp_path, monkeypatch):
    from sioux_marl.scenario import importer

    monkeypatch.setattr(importer, "MAX_EPISODE_VEHICLES", 50)
    path = tmp_path / "d.rou.xml"
    path.write_text('<routes><flow id="f" begin="0" end="3600" number="60" from="O1_1" to="6_D1"/></routes>')
    with pytest.raises(ScenarioError, match=r"the demand in the window, 60 vehicles, is above the 50 an episode allows"):
        import_network(NET, [path], tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_a_failure_while_writing_leaves_no_folder_behind(tmp_path, demand, monkeypatch):
    from sioux_marl.scenario import importer

    def broken(folder):
        raise ScenarioError(folder, "refused on purpose")

    monkeypatch.setattr(importer, "load_scenario", broken)
    with pytest.raises(ScenarioError, match="refused on purpose"):
        imported(tmp_path, demand, folder="out")
    assert not (tmp_path / "out").exists() and leftovers(tmp_path) == []


def test_a_folder_that_is_not_empty_is_replaced_only_with_overwrite_and_only_if_it_is_a_scenario(tmp_path, demand, capsys):
    out, _ = imported(tmp_path, demand, folder="out")
    before = (out / "od.csv").read_text()
    with pytest.raises(ConfigError, match=r"a new or empty folder, or overwrite=True \(--overwrite\)"):
        imported(tmp_path, demand, folder="out", k=2)
    assert (out / "od.csv").read_text() == before
    (out / "mine.txt").write_text("replaced with the folder")
    imported(tmp_path, demand, folder="out", k=2, overwrite=True)
    assert json.loads((out / "import_report.json").read_text())["routes"]["k"] == 2 and not (out / "mine.txt").exists()
    notes = tmp_path / "notes"
    notes.mkdir()
    (notes / "thesis.tex").write_text("not a scenario")
    with pytest.raises(ConfigError, match="holds none"):
        imported(tmp_path, demand, folder="notes", overwrite=True)
    assert (notes / "thesis.tex").is_file()
    (tmp_path / "empty").mkdir()
    imported(tmp_path, demand, folder="empty")  # an empty folder is fine
    argv = ["scenario", "import", str(NET), str(demand), "--out", str(out), "--end", str(T0 + 3600)]
    assert main(argv) == 2 and "--overwrite" in capsys.readouterr().err
    assert main([*argv, "--overwrite"]) == 0


def test_a_network_without_controllable_lights_runs_routing_only(tmp_path, demand):
    import sioux_marl

    out, report = imported(tmp_path, demand, folder="dark", exclude_signals=["1", "2", "3", "4", "5", "6"])
    assert report["agents"]["signal"] == 0 and report["agents"]["route"] > 0
    for mode in ("signal", "joint"):
        with pytest.raises(
            ConfigError, match=r"has no traffic light a signal agent can control; modes it can run: \['routing'\]"
        ):
            sioux_marl.parallel_env(out, mode=mode)
    assert sioux_marl.parallel_env(out, mode="routing").possible_agents == [
        f"route_{i}" for i in range(1, report["agents"]["route"] + 1)
    ]
    cli = ["train", "--scenario", str(out), "--mode", "signal", "--out", str(tmp_path / "run"), "--no-progress"]
    assert main(cli) == 2 and not (tmp_path / "run").exists()
