"""Alternative routes by deviation from the fastest path (sumolib's router, no SUMO run)."""

import pytest
import sumolib

from sioux_marl.scenario.paths import fastest_path, k_fastest, node_repeats, travel_time
from sioux_marl.scenario.scenario_json import assets_root


@pytest.fixture(scope="module")
def net():
    return sumolib.net.readNet(str(assets_root() / "paper_example" / "network.net.xml"))


def ids(path):
    return [e.getID() for e in path]


def test_k_fastest_are_distinct_loopless_and_in_order(net):
    first = fastest_path(net, net.getEdge("O1_1"), net.getEdge("6_D1"), "passenger")
    routes = k_fastest(net, first, 4, "passenger")
    assert len(routes) == 4 and routes[0] == first
    assert len({tuple(ids(r)) for r in routes}) == 4
    for r in routes:
        assert ids(r)[0] == "O1_1" and ids(r)[-1] == "6_D1" and node_repeats(r) == 0
        assert all(b in a.getOutgoing() for a, b in zip(r, r[1:]))  # connected
    times = [travel_time(r) for r in routes[1:]]
    assert times == sorted(times) and travel_time(routes[0]) <= times[0]
    # the paper's three routes of (O1, D1) are the three fastest
    paper = {"O1_1 1_2 2_3 3_6 6_D1", "O1_1 1_2 2_5 5_6 6_D1", "O1_1 1_4 4_5 5_6 6_D1"}
    assert {" ".join(ids(r)) for r in routes[:3]} == paper


def test_k_one_and_a_dead_end(net):
    first = fastest_path(net, net.getEdge("O2_2"), net.getEdge("6_D1"), "passenger")
    assert k_fastest(net, first, 1, "passenger") == [first]
    assert fastest_path(net, net.getEdge("6_D1"), net.getEdge("O1_1"), "passenger") is None
