"""The generated Sioux Falls network against the SPEC (reads SUMO's own network output)."""

import filecmp
import math

import pytest
import sumolib

from sioux_marl import load_scenario
from sioux_marl.scenario.build import build, foe_matrix
from sioux_marl.scenario.scenario_json import assets_root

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


def lanes_of(net, edge: str) -> list[set[str]]:
    """Per lane of ``edge`` (right lane first), the neighbour nodes its connections lead to."""
    return [{c.getTo().getToNode().getID() for c in lane.getOutgoing()} for lane in net.getEdge(edge).getLanes()]


FOUR_LEG = ("8", "11", "15", "16", "20", "22")
THREE_LEG = ("4", "6", "9", "12", "14", "17", "18", "19", "21", "24")


def test_four_leg_lane_use_right_lane_through_and_right_left_lane_left(net):
    # junction 8's legs: 7 east, 6 north, 9 west, 16 south
    assert lanes_of(net, "6_8") == [{"9", "16"}, {"7"}]
    assert lanes_of(net, "16_8") == [{"7", "6"}, {"9"}]
    for j in FOUR_LEG:
        for e in net.getNode(j).getIncoming():
            right, left = lanes_of(net, e.getID())
            assert len(right) == 2 and len(left) == 1 and not right & left, e.getID()


def test_three_leg_lane_use_by_road(net):
    # junction 4: main road 3 (west) - 5 (east), side road 11 (south)
    assert lanes_of(net, "3_4") == [{"5", "11"}, {"5"}]  # right lane through + right, left lane through
    assert lanes_of(net, "5_4") == [{"3"}, {"3", "11"}]  # right lane through, left lane through + left (shared)
    assert lanes_of(net, "11_4") == [{"5"}, {"5", "3"}]  # side road: right from both lanes, left from the left
    for j in THREE_LEG:
        for e in net.getNode(j).getIncoming():
            right, left = lanes_of(net, e.getID())
            assert right <= left or left <= right, e.getID()  # one movement shared by both lanes
            assert len(right | left) == 2, e.getID()


def test_no_u_turns(net):
    for e in net.getEdges():
        a = e.getFromNode().getID()
        assert all(c.getTo().getToNode().getID() != a for lane in e.getLanes() for c in lane.getOutgoing()), e.getID()


def green_movements(scenario, junction: str) -> list[set[tuple[str, str]]]:
    """Per phase of ``junction``, the (from node, to node) movements with any green."""
    net = sumolib.net.readNet(str(scenario.net_file))
    conns = {
        i: (a.getEdge().getFromNode().getID(), b.getEdge().getToNode().getID())
        for a, b, i in net.getTLS(junction).getConnections()
    }
    sig = next(s for s in scenario.signals if s.junction == junction)
    return [{conns[i] for i, c in enumerate(p.state) if c in "Gg"} for p in sig.phases]


def test_four_leg_right_turns_green_in_three_of_four_phases():
    scenario = load_scenario("sioux_falls")
    # junction 8, phases: 7-9 through + right, 7-9 left + all rights, 6-16 through + right, 6-16 left + all rights
    phases = green_movements(scenario, "8")
    rights = {("6", "9"), ("9", "16"), ("16", "7"), ("7", "6")}
    assert phases[0] == {("7", "9"), ("7", "6"), ("9", "7"), ("9", "16")}
    assert phases[1] == {("7", "16"), ("9", "6")} | rights
    assert phases[3] == {("6", "7"), ("16", "9")} | rights
    for j in FOUR_LEG:
        phases = green_movements(scenario, j)
        assert len(phases) == 4
        counts = [sum(m in p for p in phases) for m in set().union(*phases)]
        assert sorted(set(counts)) == [1, 3], j  # throughs and lefts in one phase, rights in three


def test_three_leg_main_right_turn_green_in_both_phases():
    scenario = load_scenario("sioux_falls")
    main, side = green_movements(scenario, "4")
    assert main == {("3", "5"), ("3", "11"), ("5", "3"), ("5", "11")}
    assert side == {("11", "5"), ("11", "3"), ("3", "11")}
    for j in THREE_LEG:
        main, side = green_movements(scenario, j)
        assert len(main & side) == 1, j


def test_junction_10_pairs_and_n17_phase():
    scenario = load_scenario("sioux_falls")
    phases = green_movements(scenario, "10")
    by_from = [{a for a, _ in p} for p in phases]
    assert sorted(map(sorted, by_from)) == [["11", "16"], ["11", "16"], ["15", "17"], ["15", "9"], ["15", "9"]]
    n17 = next(p for p, f in zip(phases, by_from) if "17" in f)
    assert n17 == {("17", "16"), ("17", "9"), ("17", "11"), ("17", "15"), ("15", "17")}
    lefts = next(p for p in phases if ("9", "16") in p)
    assert lefts == {("9", "16"), ("9", "17"), ("15", "11")}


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
