"""Reading SUMO route files into demand items (no SUMO)."""

import pytest

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.route_files import DEFAULT_TYPE, read_route_files, seconds

ROUTES = """<routes>
    <vType id="pkw" vClass="passenger" length="4.3"/>
    <vTypeDistribution id="mix">
        <vType id="van" length="6" probability="1"/>
        <vType id="lkw" vClass="truck" probability="3"/>
    </vTypeDistribution>
    <route id="main" edges="a b c"/>
    <routeDistribution id="alts">
        <route edges="a b c" probability="3"/>
        <route edges="a d c" probability="1"/>
    </routeDistribution>
    <vehicle id="v0" depart="10" route="main" type="pkw"/>
    <vehicle id="v1" depart="0:01:00"><route edges="a d c"/></vehicle>
    <vehicle id="v2" depart="20" route="alts"/>
    <vehicle id="v3" depart="30">
        <routeDistribution last="0"><route cost="1" probability="1.0" edges="x y"/></routeDistribution>
    </vehicle>
    <trip id="t0" depart="40" from="a" to="c" type="mix"/>
    <flow id="f0" begin="0" end="100" vehsPerHour="360" from="a" to="c"/>
    <flow id="f1" begin="0" period="10" number="5" route="main"/>
    <flow id="f2" begin="0" end="50" probability="0.1" route="main"/>
    <flow id="f3" begin="0" end="50" period="exp(0.2)" route="main"/>
    <interval begin="100" end="200"><flow id="f4" number="10" from="a" to="c"/></interval>
    <person id="p0" depart="0"><walk edges="a b"/></person>
    <vehicle id="v4" depart="triggered" route="main"/>
    <trip id="t1" depart="5" fromJunction="J1" toJunction="J2"/>
    <vehicle id="v5" depart="5"><route edges="a b a" repeat="2"/></vehicle>
</routes>
"""


@pytest.fixture
def parsed(tmp_path):
    path = tmp_path / "demand.rou.xml"
    path.write_text(ROUTES)
    return read_route_files([path])


def test_vehicles_trips_and_flows(parsed):
    items = {i.element.split('"')[1]: i for i in parsed.items}
    assert sorted(items) == ["f0", "f1", "f2", "f3", "f4", "t0", "v0", "v1", "v2", "v3"]
    assert items["v0"].routes == ((("a", "b", "c"), 1.0),) and items["v0"].vtype == "pkw" and items["v0"].count == 1
    assert items["v1"].begin == items["v1"].end == 60.0 and items["v1"].vtype == DEFAULT_TYPE
    assert items["v2"].routes == ((("a", "b", "c"), 0.75), (("a", "d", "c"), 0.25))
    assert items["v3"].routes == ((("x", "y"), 1.0),)
    assert items["t0"].trip == ("a", "c") and items["t0"].routes == () and items["t0"].vtype == "mix"
    assert (items["f0"].begin, items["f0"].end, items["f0"].count) == (0.0, 100.0, pytest.approx(10.0))
    assert (items["f1"].end, items["f1"].count) == (50.0, 5.0)  # number at a period: the end follows
    assert items["f2"].count == pytest.approx(5.0) and items["f3"].count == pytest.approx(10.0)
    assert (items["f4"].begin, items["f4"].end, items["f4"].count) == (100.0, 200.0, 10.0)  # the interval's times


def test_types_and_distributions(parsed):
    assert parsed.vtypes["pkw"] == {"vClass": "passenger", "length": "4.3"}
    assert parsed.vtypes["lkw"] == {"vClass": "truck"}  # the member's probability is not an attribute
    assert parsed.vtype_distributions["mix"] == (("van", 0.25), ("lkw", 0.75))


def test_what_is_skipped_and_why(parsed):
    skipped = parsed.skipped.as_dict()
    assert skipped["<person> is not vehicle demand"]["elements"] == 1
    assert skipped["depart 'triggered' is not a time"]["example"] == '<vehicle id="v4">'
    assert skipped["trip given by junctions, TAZs or coordinates only, not by edges"]["vehicles"] == 1
    assert skipped["repeated route (a loop the env cannot reroute on)"]["elements"] == 1


@pytest.mark.parametrize(
    ("element", "message"),
    [
        ('<vehicle id="x" depart="1" route="nope"/>', "<vehicle id=\"x\">: unknown route 'nope'"),
        ('<vehicle id="x" depart="1" type="nope" route="main"/>', "unknown vType 'nope'"),
        ('<vehicle id="x" route="main"/>', "no depart time"),
        ('<vehicle id="x" depart="1"/>', "no route, route id or from/to edges"),
        ('<flow id="x" begin="0" end="9" route="main"/>', "needs vehsPerHour, period, probability or number"),
        ('<flow id="x" begin="0" end="9" vehsPerHour="-3" route="main"/>', "vehsPerHour='-3' is not a number >= 0"),
        ('<flow id="x" begin="soon" end="9" number="3" route="main"/>', "begin='soon' is not a time"),
        ('<flow id="x" begin="-50" end="9" number="3" route="main"/>', "begin='-50' is negative; SUMO's times start at 0"),
        ('<flow id="x" begin="nan" end="9" number="3" route="main"/>', "begin='nan' is not a time"),
        ('<flow id="x" begin="0" end="inf" number="3" route="main"/>', "end='inf' is not a time"),
        ('<vehicle id="x" depart="1"><route edges=""/></vehicle>', "a route without edges"),
        ('<routeDistribution id="d"><route edges="a" probability="often"/></routeDistribution>', "probability='often'"),
        ('<vTypeDistribution id="d" vTypes="a b" probabilities="1 x"/>', "probabilities='x' is not a number"),
    ],
)
def test_bad_elements_name_file_and_element(tmp_path, element, message):
    path = tmp_path / "bad.rou.xml"
    path.write_text(f'<routes><route id="main" edges="a b"/>{element}</routes>')
    with pytest.raises(ScenarioError, match=message) as err:
        read_route_files([path])
    assert err.value.file == str(path)


def test_unreadable_and_missing_files(tmp_path):
    (tmp_path / "broken.rou.xml").write_text("<routes><vehicle")
    with pytest.raises(ScenarioError, match="not readable XML"):
        read_route_files([tmp_path / "broken.rou.xml"])
    with pytest.raises(ScenarioError, match="file not found"):
        read_route_files([tmp_path / "missing.rou.xml"])


def test_definitions_may_come_from_another_file(tmp_path):
    (tmp_path / "types.xml").write_text('<routes><vType id="pkw"/><route id="r" edges="a b"/></routes>')
    (tmp_path / "cars.xml").write_text('<routes><vehicle id="v" depart="0" route="r" type="pkw"/></routes>')
    (item,) = read_route_files([tmp_path / "cars.xml", tmp_path / "types.xml"]).items
    assert item.vtype == "pkw" and item.routes == ((("a", "b"), 1.0),)


def test_sumo_times():
    assert seconds("f", "e", "depart", "25200") == 25200.0
    assert seconds("f", "e", "depart", "7:00:00") == 25200.0 and seconds("f", "e", "depart", "1:0:0:0") == 86400.0
    with pytest.raises(ScenarioError, match="is not a time"):
        seconds("f", "e", "depart", "now")


@pytest.mark.parametrize("depart, reason", [("-50", "is negative"), ("nan", "is not a time"), ("inf", "is not a time")])
def test_a_vehicle_departing_before_0_or_at_no_finite_time_is_counted_among_the_skipped(tmp_path, depart, reason):
    path = tmp_path / "d.rou.xml"
    vehicles = f'<vehicle id="ok" depart="0" route="r"/><vehicle id="v" depart="{depart}" route="r"/>'
    path.write_text(f'<routes><route id="r" edges="a b"/>{vehicles}</routes>')
    parsed = read_route_files([path])
    assert [i.element for i in parsed.items] == ['<vehicle id="ok">']
    assert parsed.skipped.as_dict()[f"depart {depart!r} {reason}"] == {
        "elements": 1,
        "vehicles": 1.0,
        "example": '<vehicle id="v">',
    }
