"""The generated Sioux Falls network against the SPEC (reads SUMO's own network output)."""

import filecmp
import math

import pytest
import sumolib

from sioux_marl import load_scenario
from sioux_marl.scenario.build import build, foe_matrix, turn_of
from sioux_marl.scenario.loader import assets_root
from sioux_marl.scenario.sources import read_sioux_falls

SIGNALIZED = {"4", "6", "8", "9", "10", "11", "12", "14", "15", "16", "17", "18", "19", "20", "21", "22", "24"}
PRIORITY = {"1", "2", "3", "5", "7", "13", "23"}
EXTERNAL = {"e1", "e2", "e3", "e5", "e7", "e13", "e23"}


@pytest.fixture(scope="module")
def net():
    return sumolib.net.readNet(str(assets_root() / "sioux_falls" / "network.net.xml"))


@pytest.mark.parametrize("name", ["sioux_falls", "paper_example"])
def test_regenerating_gives_the_shipped_files(tmp_path, name):
    out = build(assets_root() / name, tmp_path)
    for f in ("network.net.xml", "signals.csv", "od.csv"):
        assert filecmp.cmp(out / f, assets_root() / name / f, shallow=False), f


def test_nodes_and_control_types(net):
    types = {n.getID(): n.getType() for n in net.getNodes()}
    assert set(types) == SIGNALIZED | PRIORITY | EXTERNAL
    assert {n for n, t in types.items() if t == "traffic_light"} == SIGNALIZED
    assert {n for n, t in types.items() if t == "priority"} == PRIORITY
    assert {n for n, t in types.items() if t == "dead_end"} == EXTERNAL
    assert {tls.getID() for tls in net.getTrafficLights()} == SIGNALIZED


def test_links_two_lanes_20_m_s_and_stub_lengths(net):
    edges = net.getEdges()
    assert len(edges) == 76 + 14
    for e in edges:
        assert e.getLaneNumber() == 2 and e.getSpeed() == pytest.approx(20.0)
        if e.getFromNode().getID() in EXTERNAL or e.getToNode().getID() in EXTERNAL:
            assert e.getLength() == pytest.approx(1000.0, abs=1.0)
        else:
            assert 119.0 <= e.getLength() <= 577.0


def test_lane_use_right_lane_through_and_right_left_lane_left(net):
    src = read_sioux_falls(assets_root() / "sioux_falls" / "sources")
    for e in net.getEdges():
        a, j = e.getFromNode().getID(), e.getToNode().getID()
        if j in EXTERNAL:
            continue
        moves = {turn_of(src, a, j, o.getToNode().getID()) for o in e.getToNode().getOutgoing() if o.getToNode().getID() != a}
        right, left = ({turn_of(src, a, j, c.getTo().getToNode().getID()) for c in lane.getOutgoing()} for lane in e.getLanes())
        assert right == (moves & {"s", "r"} or {"l"}), e.getID()
        # the left lane turns left; without a left turn it goes straight, without either it shares the right lane's
        assert left == ({"l"} & moves or {"s"} & moves or right), e.getID()
        assert all(c.getTo().getToNode().getID() != a for lane in e.getLanes() for c in lane.getOutgoing()), "U-turn"


@pytest.mark.parametrize("name", ["sioux_falls", "paper_example"])
def test_every_movement_green_and_no_protected_conflict(name):
    scenario = load_scenario(name)
    foes = foe_matrix(scenario.net_file)
    for sig in scenario.signals:
        n = len(sig.link_lanes)
        covered = {i for p in sig.phases for i, c in enumerate(p.state) if c in "Gg"}
        assert covered == set(range(n)), sig.junction
        for p in sig.phases:
            protected = [i for i, c in enumerate(p.state) if c == "G"]
            conflicts = [(a, b) for a in protected for b in protected if b in foes[sig.junction][a]]
            assert not conflicts, (sig.junction, p.name, conflicts)


def test_all_38_routes_are_edge_paths(net):
    scenario = load_scenario("sioux_falls")
    routes = [r for od in scenario.ods for r in od.routes]
    assert len(routes) == 38
    for r in routes:
        for a, b in zip(r.edges, r.edges[1:]):
            ea, eb = net.getEdge(a), net.getEdge(b)
            assert eb in ea.getOutgoing(), (a, b)


def test_coordinates_are_the_paper_layout(net):
    assert net.getNode("10").getCoord()[:2] == pytest.approx((440.0, 640.0))
    assert math.dist(net.getNode("e1").getCoord()[:2], net.getNode("1").getCoord()[:2]) == pytest.approx(1000.0)
